// The closed-form JKR contact of the ppipe/jkr pair style against the
// Newton solution of contact_mechanics.cpp and against the landmarks of the
// force curve (thesis Sec. 2.2.1.2, Fig. 2.1), over the loading and the
// unloading branch.
#include "stages/physics/jkr_closed_form.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "stages/physics/contact_mechanics.h"

namespace ppipe::physics {
namespace {

constexpr double kEStar = 2.5;  // E = 5, nu = 0: the thesis material

struct ClosedForm {
  double contact_radius, force;
};

ClosedForm closed_form(const JkrContact& c, double overlap) {
  const double g = jkr_adhesion_root(c.surface_energy, c.effective_modulus);
  const double b = jkr_root_contact_radius(g, c.effective_radius, overlap);
  return {b * b,
          jkr_force_from_root_contact_radius(g, c.effective_radius, c.effective_modulus, b)};
}

// Unit spheres, a small and a large sphere, two large ones; the adhere
// stage's gamma (relative overlap 1e-2) and a stickier one.
std::vector<JkrContact> contacts() {
  std::vector<JkrContact> all;
  for (double gamma : {4.594407461848268e-4, 0.01})
    for (double r_eff : {0.25, effective_radius(0.5, 1.7), effective_radius(5.0, 5.0)})
      all.push_back({gamma, r_eff, kEStar});
  return all;
}

// delta/delta_c from just inside the tear-off point, through the tensile
// branch (unloading), zero overlap, equilibrium (1.211), to far into
// compression (loading).
std::vector<double> overlap_ratios() {
  std::vector<double> ratios;
  for (double tau : {1e-8, 1e-6, 1e-4, 1e-2}) ratios.push_back(-1.0 + tau);
  for (double t = -0.99; t < 40.0; t += 0.0137) ratios.push_back(t);
  for (double t : {0.0, 100.0, 1e3, 1e4}) ratios.push_back(t);
  return ratios;
}

// The Newton solution stops once its step falls below 1e-13 of y = sqrt(a/a0)
// and does not take that last step, so it is off by up to 2e-13 in a and,
// as F/F_c = 4 (y^6 - y^3), by up to ~1.5e-12 of F_c in the force; the
// closed form is within a few 1e-15 of a 40-digit root on this sweep. The
// tolerances are the Newton solution's.
TEST(JkrClosedForm, MatchesTheNewtonSolutionAcrossBothBranches) {
  double worst_radius = 0.0, worst_force = 0.0;
  for (const JkrContact& c : contacts()) {
    const double dc = jkr_critical_overlap(c);
    const double fc = jkr_pull_off_force(c);
    for (double t : overlap_ratios()) {
      const double overlap = t * dc;
      const double a = jkr_contact_radius(c, overlap);
      const double f = jkr_normal_force(c, overlap);
      const ClosedForm got = closed_form(c, overlap);
      // Within tau = 1e-6 delta_c of tear-off the root is nearly double and
      // both solutions carry a few eps / sqrt(tau): up to 5e-12 at tau = 1e-8.
      const double near_tear_off = t + 1.0 < 1e-6 ? 10.0 : 1.0;
      EXPECT_NEAR(got.contact_radius, a, near_tear_off * 1e-12 * a) << "delta/delta_c = " << t;
      // Relative to |F|, or to F_c where F passes through zero.
      const double scale = std::max(std::abs(f), fc);
      EXPECT_NEAR(got.force, f, near_tear_off * 3e-12 * scale) << "delta/delta_c = " << t;
      worst_radius = std::max(worst_radius, std::abs(got.contact_radius - a) / a);
      worst_force = std::max(worst_force, std::abs(got.force - f) / scale);
    }
  }
  char worst[64];
  std::snprintf(worst, sizeof worst, "%.2e %.2e", worst_radius, worst_force);
  RecordProperty("worst_relative_radius_and_force_difference", worst);
}

// Independent of the Newton solution: the closed-form radius put back into
// the overlap relation (jkr_overlap_from_contact_radius) returns the overlap.
TEST(JkrClosedForm, RadiusInvertsTheOverlapRelation) {
  for (const JkrContact& c : contacts()) {
    const double dc = jkr_critical_overlap(c);
    for (double t : overlap_ratios()) {
      const double a = closed_form(c, t * dc).contact_radius;
      EXPECT_NEAR(jkr_overlap_from_contact_radius(c, a) / dc, t, 1e-14 * std::max(1.0, t))
          << "delta/delta_c = " << t;
    }
  }
}

TEST(JkrClosedForm, LandmarksOfTheForceCurve) {
  for (const JkrContact& c : contacts()) {
    const double fc = jkr_pull_off_force(c);
    const double dc = jkr_critical_overlap(c);
    const double a0 = jkr_zero_load_contact_radius(c);
    // Fig. 2.1 (3): F = -8/9 F_c at delta = 0, a = (2/3)^(2/3) a0.
    EXPECT_NEAR(closed_form(c, 0.0).force / fc, -8.0 / 9.0, 1e-13);
    EXPECT_NEAR(closed_form(c, 0.0).contact_radius / a0, std::cbrt(4.0 / 9.0), 1e-13);
    // (4): F = 0 at the equilibrium overlap, a = a0.
    EXPECT_NEAR(closed_form(c, jkr_equilibrium_overlap(c)).force / fc, 0.0, 1e-13);
    EXPECT_NEAR(closed_form(c, jkr_equilibrium_overlap(c)).contact_radius / a0, 1.0, 1e-13);
    // (2): the pull-off force -F_c = -3 pi gamma R* at a = a0 / 4^(1/3).
    const double d_max_tension = jkr_overlap_from_contact_radius(c, a0 / std::cbrt(4.0));
    EXPECT_NEAR(closed_form(c, d_max_tension).force / fc, -1.0, 1e-13);
    // (1): tear-off at -delta_c, a = a0 / 6^(2/3), F = -5/9 F_c. The double
    // root: round-off in delta_c alone moves a by ~sqrt(eps).
    EXPECT_NEAR(closed_form(c, -dc).force / fc, -5.0 / 9.0, 1e-7);
    EXPECT_NEAR(closed_form(c, -dc).contact_radius / a0, std::cbrt(1.0 / 36.0), 1e-7);
    // Slightly beyond it (the step that tears the contact off): still the
    // tear-off root, not a NaN.
    EXPECT_NEAR(closed_form(c, -dc * (1.0 + 1e-9)).force / fc, -5.0 / 9.0, 1e-4);
  }
}

TEST(JkrClosedForm, TearOffTestIsTheCriticalOverlap) {
  for (const JkrContact& c : contacts()) {
    const double g = jkr_adhesion_root(c.surface_energy, c.effective_modulus);
    const double dc = jkr_critical_overlap(c);
    for (double t : {-1.0 - 1e-9, -1.5, -10.0})
      EXPECT_FALSE(jkr_contact_holds(g, c.effective_radius, t * dc)) << t;
    for (double t : {-1.0 + 1e-9, -0.5, 0.0, 1.0})
      EXPECT_TRUE(jkr_contact_holds(g, c.effective_radius, t * dc)) << t;
  }
}

TEST(JkrClosedForm, WithoutAdhesionIsHertz) {
  const double r_eff = 0.25;
  EXPECT_EQ(jkr_root_contact_radius(0.0, r_eff, -0.01), 0.0);
  EXPECT_FALSE(jkr_contact_holds(0.0, r_eff, -1e-12));
  for (double overlap : {1e-6, 0.01, 0.1}) {
    const double b = jkr_root_contact_radius(0.0, r_eff, overlap);
    EXPECT_NEAR(b * b, hertz_contact_radius(r_eff, overlap), 1e-15);
    EXPECT_NEAR(jkr_force_from_root_contact_radius(0.0, r_eff, kEStar, b),
                hertz_normal_force(kEStar, r_eff, overlap),
                1e-14 * hertz_normal_force(kEStar, r_eff, overlap));
  }
}

}  // namespace
}  // namespace ppipe::physics
