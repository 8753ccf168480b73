// The JKR contact of contact_mechanics.h in closed form, for the per-pair,
// per-step force of the ppipe/jkr pair style.
//
// physics::jkr_contact_radius finds the contact radius from the overlap by
// Newton's method, after three cube roots for a0 and delta_c: about five
// iterations per contact, and many more near the tear-off point, where the
// root is double and Newton converges only linearly. That made the pair
// style's force four fifths of an adhesion run's time. Here the same root
// comes from Ferrari's solution of the quartic, with one cube root and three
// square roots, and the tear-off test needs no root at all. Both solve the
// same equation; the closed form is within a few 1e-15 of the exact root
// away from the tear-off point and within a few 1e-12 at 1e-8 delta_c from
// it, where the root is nearly double and ill-conditioned for any method
// (tests/physics/jkr_closed_form_test.cpp).
//
// The functions are inline because the pair style calls them for every
// pair on every step.
#pragma once

#include <algorithm>
#include <cmath>

namespace ppipe::physics {

// Written with b = sqrt(a), the JKR overlap-radius relation (thesis
// Sec. 2.2.1.2; Johnson, Contact Mechanics, 1985, Eq. 5.143)
//   delta = a^2/R* - 2 sqrt(pi gamma a / E*)
// reads delta = b^4/R* - 2 g b with g = sqrt(pi gamma / E*), a constant of
// the pair's materials. Returns g.
inline double jkr_adhesion_root(double surface_energy, double effective_modulus) {
  constexpr double kPi = 3.14159265358979323846;
  return std::sqrt(kPi * surface_energy / effective_modulus);
}

// Whether an established contact at overlap delta still holds, i.e.
// delta > -delta_c (thesis Sec. 2.2.1.2), tested without a cube root:
// a0^3 = 9 pi gamma R*^2 / E* = 9 g^2 R*^2 and delta_c = a0^2 / (2 6^(1/3) R*)
// give delta_c^3 = a0^6 / (48 R*^3) = 27/16 g^4 R*.
inline bool jkr_contact_holds(double g, double effective_radius, double overlap) {
  if (overlap >= 0.0) return true;
  const double g2 = g * g;
  return -overlap * overlap * overlap < 27.0 / 16.0 * g2 * g2 * effective_radius;
}

// b = sqrt(a), a the contact radius on the stable branch (the largest root)
// at overlap delta >= -delta_c; the tear-off root for an overlap slightly
// beyond -delta_c. Without adhesion (g = 0) JKR is Hertz, a = sqrt(R* delta),
// and b = 0 for delta <= 0.
//
// R* times the relation above is the depressed quartic
//   b^4 + P b + Q = 0,  P = -2 g R*,  Q = -R* delta.
// Ferrari (Cardano's Ars Magna, 1545): adding 2 m b^2 + m^2 to both sides,
// (b^2 + m)^2 = 2 m b^2 - P b + m^2 - Q, whose right side is the square
// 2 m (b - P/(4m))^2 when m solves the resolvent cubic
//   m^3 + p m + q = 0,  p = R* delta,  q = -P^2/8 = -g^2 R*^2 / 2.
// Its discriminant q^2/4 + p^3/27 = R*^3 (delta^3 + delta_c^3) / 27 is >= 0 on
// the whole branch, so Cardano's single real root m > 0 applies:
//   m = C + D,  C = cbrt(-q/2 + sqrt(q^2/4 + p^3/27)),  D = -p / (3 C).
// C + D cancels under compression (C ~ sqrt(R* delta / 3) >> m); written as
// (C^3 + D^3) / (C^2 - C D + D^2) = (-q) / S,  S = C^2 - C D + D^2,
// it does not. With u = sqrt(2 m) = g R* / sqrt(S) (as -2 q = g^2 R*^2), the
// factor b^2 + m = u (b + g R*/u^2) carries the largest root:
//   b = (u + sqrt(4 g R*/u - u^2)) / 2 = (u + sqrt(4 sqrt(S) - u^2)) / 2.
// This form takes one division after the cube root where u = sqrt(2 m) and
// 4 g R*/u took two: per pair on every step the dependent chain of roots
// and divisions is what costs. (Forming D as -p C^2 / (3 C^3), to move that
// division off the chain too, costs up to 1e-12 in b near tear-off, where
// D ~ -C makes S cancel.)
// The two radicands vanish at the tear-off point (the double root); they are
// clamped at 0 so that round-off there cannot give a NaN.
inline double jkr_root_contact_radius(double g, double effective_radius, double overlap) {
  const double r = effective_radius;
  if (g <= 0.0) return overlap > 0.0 ? std::sqrt(std::sqrt(r * overlap)) : 0.0;
  const double gr = g * r;
  const double p = r * overlap;
  const double minus_q = 0.5 * gr * gr;
  const double radicand = 0.25 * minus_q * minus_q + p * p * p / 27.0;
  const double c = std::cbrt(0.5 * minus_q + std::sqrt(std::max(radicand, 0.0)));
  const double minus_d = p / (3.0 * c);
  const double root_s = std::sqrt(c * c + c * minus_d + minus_d * minus_d);
  const double u = gr / root_s;
  return 0.5 * (u + std::sqrt(std::max(4.0 * root_s - u * u, 0.0)));
}

// JKR normal force from b = sqrt(a) (thesis Sec. 2.2.1.2):
//   F = 4 E* a^3 / (3 R*) - 4 sqrt(pi gamma E* a^3)
//     = 4 E* b^3 (b^3 / (3 R*) - g),  as sqrt(pi gamma E*) = E* g.
// Positive = repulsive.
inline double jkr_force_from_root_contact_radius(double g, double effective_radius,
                                                 double effective_modulus, double b) {
  const double b3 = b * b * b;
  return 4.0 * effective_modulus * b3 * (b3 / (3.0 * effective_radius) - g);
}

}  // namespace ppipe::physics
