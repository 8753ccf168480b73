#include "stages/physics/contact_mechanics.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include <boost/math/tools/roots.hpp>

namespace ppipe::physics {

namespace {

constexpr double kPi = 3.14159265358979323846;

// 6^(1/3), which the dimensionless JKR relations (Eqs. 2.11-2.12) carry. A
// constant, not a call: the pair style evaluates these per contact per step.
constexpr double kCubeRootOfSix = 1.8171205928321397;
constexpr double cube_root_of_six() { return kCubeRootOfSix; }

// Eq. 2.12 in y = sqrt(a / a0): delta/delta_c = 6^(1/3) (2 y^4 - 4/3 y).
double normalised_overlap(double y) {
  const double y2 = y * y;
  return cube_root_of_six() * (2.0 * y2 * y2 - 4.0 / 3.0 * y);
}

// Antiderivative, in x = a/a0, of F(x) d(delta)/dx / (4 F_c delta_c 6^(1/3)),
// from Eqs. 2.11-2.12: (x^3 - x^(3/2)) (4x - 2/3 x^(-1/2)) integrates to
// 4/5 x^5 - 4/3 x^(7/2) + 1/3 x^2.
double unloading_work_antiderivative(double x) {
  return 0.8 * std::pow(x, 5) - 4.0 / 3.0 * std::pow(x, 3.5) + std::pow(x, 2) / 3.0;
}

}  // namespace

double effective_radius(double radius_i, double radius_j) {
  if (std::isinf(radius_j)) return radius_i;
  if (std::isinf(radius_i)) return radius_j;
  return radius_i * radius_j / (radius_i + radius_j);
}

double effective_mass(double mass_i, double mass_j) {
  if (std::isinf(mass_j)) return mass_i;
  if (std::isinf(mass_i)) return mass_j;
  return mass_i * mass_j / (mass_i + mass_j);
}

double effective_modulus(double youngs_modulus_i, double poisson_ratio_i, double youngs_modulus_j,
                         double poisson_ratio_j) {
  const double compliance = (1.0 - poisson_ratio_i * poisson_ratio_i) / youngs_modulus_i +
                            (1.0 - poisson_ratio_j * poisson_ratio_j) / youngs_modulus_j;
  return 1.0 / compliance;
}

double effective_modulus_of_like_pair(double youngs_modulus, double poisson_ratio) {
  return effective_modulus(youngs_modulus, poisson_ratio, youngs_modulus, poisson_ratio);
}

double sphere_mass(double diameter, double density) {
  return kPi / 6.0 * density * diameter * diameter * diameter;
}

double hertz_normal_force(double effective_modulus, double effective_radius, double overlap) {
  if (overlap <= 0.0) return 0.0;
  return 4.0 / 3.0 * effective_modulus * std::sqrt(effective_radius) * std::pow(overlap, 1.5);
}

double hertz_contact_radius(double effective_radius, double overlap) {
  return overlap > 0.0 ? std::sqrt(effective_radius * overlap) : 0.0;
}

double hertz_collision_time(double effective_mass, double effective_radius,
                            double effective_modulus, double impact_speed) {
  // Eq. 2.10.
  const double m2 = effective_mass * effective_mass;
  const double e2 = effective_modulus * effective_modulus;
  return 2.865 * std::pow(m2 / (effective_radius * e2 * impact_speed), 0.2);
}

double hertz_timestep(double effective_modulus, double max_speed, double fraction_T,
                      double smallest_diameter, double density) {
  // Eq. 3.1: two of the smallest spheres colliding at v_max.
  const double m = sphere_mass(smallest_diameter, density);
  const double r = 0.5 * smallest_diameter;
  return hertz_collision_time(effective_mass(m, m), effective_radius(r, r), effective_modulus,
                              max_speed) /
         fraction_T;
}

double tsuji_damping_factor(double restitution) {
  if (restitution >= 1.0) return 0.0;
  // Eq. 2.9, Horner form of
  // 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6.
  const double e = restitution;
  return 1.2728 +
         e * (-4.2783 + e * (11.087 + e * (-22.348 + e * (27.467 + e * (-18.022 + e * 4.8218)))));
}

double tsuji_damping_factor_exact(double restitution) {
  if (restitution >= 1.0) return 0.0;
  if (restitution <= 0.0) return std::numeric_limits<double>::infinity();
  const double log_e = std::log(restitution);
  return std::sqrt(5.0) * -log_e / std::sqrt(kPi * kPi + log_e * log_e);
}

double tsuji_realised_restitution(double alpha) {
  const double b = alpha / std::sqrt(5.0);
  if (b >= 1.0) return 0.0;
  return std::exp(-kPi * b / std::sqrt(1.0 - b * b));
}

double tsuji_damping_coefficient(double alpha, double effective_mass, double effective_modulus,
                                 double contact_radius) {
  // Eq. 2.8.
  return alpha * std::sqrt(4.0 / 3.0 * effective_mass * effective_modulus * contact_radius);
}

double jkr_pull_off_force(const JkrContact& c) {
  return 3.0 * kPi * c.surface_energy * c.effective_radius;
}

double jkr_zero_load_contact_radius(const JkrContact& c) {
  const double r = c.effective_radius;
  return std::cbrt(9.0 * kPi * c.surface_energy * r * r / c.effective_modulus);
}

double jkr_critical_overlap(const JkrContact& c) {
  const double a0 = jkr_zero_load_contact_radius(c);
  return a0 * a0 / (2.0 * cube_root_of_six() * c.effective_radius);
}

double jkr_equilibrium_overlap(const JkrContact& c) {
  return std::pow(4.0 / 3.0, 2.0 / 3.0) * jkr_critical_overlap(c);
}

double jkr_overlap_from_contact_radius(const JkrContact& c, double contact_radius) {
  const double a = contact_radius;
  return a * a / c.effective_radius -
         2.0 * std::sqrt(kPi * c.surface_energy * a / c.effective_modulus);
}

double jkr_force_from_contact_radius(const JkrContact& c, double contact_radius) {
  const double a3 = contact_radius * contact_radius * contact_radius;
  return 4.0 * c.effective_modulus * a3 / (3.0 * c.effective_radius) -
         4.0 * std::sqrt(kPi * c.surface_energy * c.effective_modulus * a3);
}

double jkr_contact_radius(const JkrContact& c, double overlap) {
  // Without adhesion JKR is Hertz (a^2 = R* delta), and delta_c = 0.
  if (c.surface_energy <= 0.0) return hertz_contact_radius(c.effective_radius, overlap);
  const double a0 = jkr_zero_load_contact_radius(c);
  const double target = overlap / jkr_critical_overlap(c);  // delta / delta_c
  // Tear-off point: d(delta)/dy = 0 at y^3 = 1/6, where delta = -delta_c.
  const double y_tear = 1.0 / cube_root_of_six();
  if (target <= -1.0) return a0 * y_tear * y_tear;
  // The root lies in [y_tear, y_high]: for y >= 1 the quartic term
  // dominates, so y^4 >= 3/2 max(target, 0) / 6^(1/3) guarantees a
  // non-negative residual there. Boost's Newton-Raphson on that bracket
  // (it bisects where a step would leave it, or where the slope vanishes at
  // the tear-off point's double root, near which it converges only
  // linearly). This stays an iteration on purpose: it is the independent
  // reference that jkr_closed_form.h's Ferrari root is tested against.
  const double y_high =
      std::max(1.0, std::sqrt(std::sqrt(1.5 * std::max(target, 0.0) / cube_root_of_six())));
  const auto residual_and_slope = [target](double y) {
    return std::make_pair(normalised_overlap(y) - target,
                          cube_root_of_six() * (8.0 * y * y * y - 4.0 / 3.0));
  };
  std::uintmax_t iterations = 200;
  const double y = boost::math::tools::newton_raphson_iterate(
      residual_and_slope, y_high, y_tear, y_high, std::numeric_limits<double>::digits - 4,
      iterations);
  return a0 * y * y;
}

double jkr_normal_force(const JkrContact& c, double overlap) {
  return jkr_force_from_contact_radius(c, jkr_contact_radius(c, overlap));
}

double jkr_first_contact_energy_loss(const JkrContact& c) {
  // Eqs. 2.11-2.12: W = -int_{-delta_c}^{0} F d(delta)
  //                   = -4 F_c delta_c 6^(1/3) [G(x_0) - G(x_tear)],
  // with x = a/a0, x_0 = (2/3)^(2/3) (delta = 0), x_tear = 6^(-2/3).
  const double x_zero_overlap = std::pow(2.0 / 3.0, 2.0 / 3.0);
  const double x_tear = std::pow(6.0, -2.0 / 3.0);
  const double bracket =
      unloading_work_antiderivative(x_zero_overlap) - unloading_work_antiderivative(x_tear);
  return -4.0 * jkr_pull_off_force(c) * jkr_critical_overlap(c) * cube_root_of_six() * bracket;
}

double jkr_sticking_velocity(const JkrContact& c, double effective_mass) {
  return std::sqrt(2.0 * jkr_first_contact_energy_loss(c) / effective_mass);
}

double sticking_velocity_lower_bound(double surface_energy, double max_radius,
                                     double effective_modulus) {
  const double w_over_r = 2.0 * surface_energy / max_radius;
  return 1.483 *
         std::pow(std::pow(w_over_r, 5) / (effective_modulus * effective_modulus), 1.0 / 6.0);
}

double jkr_equilibrium_overlap_constant() {
  return std::pow(12.0 * kPi, 2.0 / 3.0) / (2.0 * cube_root_of_six());
}

double surface_energy_for_relative_overlap(double modulus, double max_relative_overlap) {
  // Eq. A.1.
  return 0.5 * modulus * std::pow(max_relative_overlap / jkr_equilibrium_overlap_constant(), 1.5);
}

}  // namespace ppipe::physics
