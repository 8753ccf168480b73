// Stage `variability` over an N-sweep prepared by hand: replicate packing
// fractions drawn with a known spread sigma(N) = c / sqrt(N), a master
// curve per packing, and the recipe's bimodal blend for the resamplings.
// The stage must report the drawn spreads exactly, recover c and the
// exponent -1/2 within its intervals, and count the excluded replicates.
#include "stages/variability_stage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stages/lmpm_stage.h"
#include "stages/physics/ensemble_statistics.h"
#include "stages/physics/random_stream.h"
#include "tests/unit/analysis_stage_support.h"
#include "tests/unit/group_stage_support.h"

namespace ppipe::stages {
namespace {

using nlohmann::json;
using testing::GroupRun;
using testing::scalar;

constexpr double kSpreadConstant = 0.3;  // sigma(N) = c / sqrt(N)
constexpr int kReplicates = 12;

// Two lognormal modes of equal particle numbers (Sec. 4.2).
json blend_params(long long n, double large_mean_um = 15, double std_um = 1) {
  return {{"components", json::array({{{"name", "small"},
                                       {"density_kg_m3", 1000},
                                       {"number_fraction", 0.5},
                                       {"mean_um", 5},
                                       {"std_um", std_um}},
                                      {{"name", "large"},
                                       {"density_kg_m3", 1000},
                                       {"number_fraction", 0.5},
                                       {"mean_um", large_mean_um},
                                       {"std_um", std_um}}})},
          {"sampling", {{"tolerance", 1e-3}, {"target_n", n}}}};
}

// A master curve falling from e = 2.2 for the smallest to 1.3 for the
// largest particles, as simulated curves do.
void write_master_curve(const std::filesystem::path& folder) {
  store::Hdf5Writer out(folder / "master_curve.h5", {"master_curve", 1, "k"});
  const std::vector<double> a3 = {0.05, 0.2, 0.5, 1.0, 2.0, 3.0};
  const std::vector<double> e = {2.2, 1.9, 1.6, 1.45, 1.35, 1.3};
  out.write("bins/normalised_volume", a3, {a3.size()});
  out.write("bins/specific_volume", e, {e.size()});
  out.write("bins/volume_weighted_specific_volume", e, {e.size()});
  out.close();
}

struct Sweep {
  std::map<long long, std::vector<double>> phi;  // the usable replicates' phi per N
};

Sweep prepare(GroupRun& run, const std::vector<long long>& counts, int failed_at_first_n,
              double large_mean_um = 15, double std_um = 1) {
  const LmpmStage lmpm;
  run.context().params["lmpm"] = testing::section_defaults(lmpm.spec());
  run.context().params["lmpm"]["bins"] = 20;
  run.param("resamplings") = 100;
  run.param("realisations") = 100;
  physics::RandomStream stream(31);
  Sweep sweep;
  for (long long n : counts) {
    const json point = {{"components.large.mean_um", 15}, {"sampling.target_n", n}};
    for (int r = 1; r <= kReplicates; ++r) {
      const bool ok = !(n == counts.front() && r <= failed_at_first_n);
      const std::size_t m =
          run.add_member(point, r, blend_params(n, large_mean_um, std_um), ok);
      if (!ok) continue;
      const double phi = 0.65 + kSpreadConstant / std::sqrt(double(n)) * stream.standard_normal();
      StageResult packing;
      packing.add("phi", phi);
      testing::write_result(run.input(m, "packing"), packing);
      write_master_curve(run.input(m, "master_curve"));
      sweep.phi[n].push_back(phi);
    }
  }
  return sweep;
}

TEST(VariabilityStage, RecoversTheSpreadLawAndCountsTheExcluded) {
  const VariabilityStage stage;
  GroupRun run(stage);
  const std::vector<long long> counts = {500, 1000, 2000, 4000, 8000};
  const Sweep sweep = prepare(run, counts, 2);
  const StageResult result = run.run();

  EXPECT_EQ(scalar(result, "points"), 5);
  EXPECT_EQ(scalar(result, "members"), 5 * kReplicates);
  EXPECT_EQ(scalar(result, "excluded"), 2);
  const auto rows = testing::table(stage, result, "variability");
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const long long n = counts[i];
    EXPECT_EQ(row.at("n_particles"), n);
    EXPECT_EQ(row.at("point"), R"({"components.large.mean_um":15})");
    EXPECT_EQ(row.at("replicates"), i == 0 ? kReplicates - 2 : kReplicates);
    EXPECT_EQ(row.at("excluded"), i == 0 ? 2 : 0);
    const auto s = physics::sample_statistics(sweep.phi.at(n));
    EXPECT_NEAR(row.at("sigma_sim").get<double>(), s.standard_deviation, 1e-15);
    EXPECT_NEAR(row.at("phi_mean").get<double>(), s.mean, 1e-15);
    EXPECT_LT(row.at("sigma_sim_ci_low").get<double>(), s.standard_deviation);
    EXPECT_GT(row.at("sigma_sim_ci_high").get<double>(), s.standard_deviation);
    EXPECT_GT(row.at("sigma_lmpm").get<double>(), 0.0);
    EXPECT_GT(row.at("sigma_lmpm_bins").get<double>(), 0.0);
    EXPECT_GT(row.at("sigma_mc").get<double>(), 0.0);
    EXPECT_NEAR(row.at("dn_over_sqrt_n").get<double>(),
                scalar(result, "d_n") / std::sqrt(double(n)), 1e-15);
  }
  // The model spreads fall with N like the sample means: 16 times the
  // particles, a quarter of the spread (R = 100: to about 15 %).
  EXPECT_NEAR(rows[4].at("sigma_lmpm").get<double>() / rows[0].at("sigma_lmpm").get<double>(), 0.25,
              0.06);

  EXPECT_LE(scalar(result, "d_n_ci_low"), kSpreadConstant);
  EXPECT_GE(scalar(result, "d_n_ci_high"), kSpreadConstant);
  EXPECT_LE(scalar(result, "exponent_ci_low"), -0.5);
  EXPECT_GE(scalar(result, "exponent_ci_high"), -0.5);
  EXPECT_GT(scalar(result, "exponent_p_value_vs_half"), 0.05);
  const double d_n = scalar(result, "d_n");
  EXPECT_NEAR(scalar(result, "n_for_target_sigma"), (d_n / 1e-3) * (d_n / 1e-3), 1e-6);
  EXPECT_LT(scalar(result, "n_for_target_sigma_ci_low"), scalar(result, "n_for_target_sigma"));
  // The scale factors are weighted least squares through the origin,
  // d = sum w o m / sum w m^2 with w = (M - 1) / m^2 (fit_weighting
  // "relative"), that is the (M - 1)-weighted mean of observed / model.
  // Recomputed here from the table's own columns: guards which spread is
  // fitted to which model, and the weights.
  auto weighted_ratio = [&](const char* model) {
    double numerator = 0, denominator = 0;
    for (const auto& row : rows) {
      const double w = row.at("replicates").get<double>() - 1;
      numerator += w * row.at("sigma_sim").get<double>() / row.at(model).get<double>();
      denominator += w;
    }
    return numerator / denominator;
  };
  const double d_star = scalar(result, "d_star");
  EXPECT_NEAR(d_star, weighted_ratio("sigma_lmpm"), 1e-12 * d_star);
  EXPECT_NEAR(scalar(result, "d_star_bins"), weighted_ratio("sigma_lmpm_bins"), 1e-12 * d_star);
  EXPECT_NEAR(scalar(result, "d_star_mc"), weighted_ratio("sigma_mc"), 1e-12 * d_star);
  double d_n_numerator = 0, d_n_denominator = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double w = rows[i].at("replicates").get<double>() - 1;
    d_n_numerator += w * rows[i].at("sigma_sim").get<double>() * std::sqrt(double(counts[i]));
    d_n_denominator += w;
    // The model spread scaled by d*: the column the thesis plots against
    // sigma_sim (Fig. 4.14).
    EXPECT_NEAR(rows[i].at("dstar_sigma_lmpm").get<double>(),
                d_star * rows[i].at("sigma_lmpm").get<double>(), 1e-15);
  }
  EXPECT_NEAR(d_n, d_n_numerator / d_n_denominator, 1e-12 * d_n);
  EXPECT_GT(scalar(result, "d_star_cov"), 0.0);
  EXPECT_LT(scalar(result, "d_star_p2_5"), scalar(result, "d_star_p97_5"));
  EXPECT_EQ(testing::table(stage, result, "variability_dstar").size(), 200u);

  store::Hdf5Reader out(run.output("variability.h5"));
  EXPECT_EQ(out.shape("resampled/lmpm_bins"), (std::vector<std::uint64_t>{5, 100}));
  EXPECT_EQ(out.read_doubles("d_star/components").size(), 100u);
}

// Fig. 4.15: beyond the simulated N the stage resamples the models only.
// With the largest simulated N = 8000, factor 4 and 2 points: N = 16 000
// and 32 000; the LMPM's spread keeps falling like N^-1/2 (four times the
// particles, half the spread; R = 100 resamplings: to about 20 %), and the
// fits are evaluated there.
TEST(VariabilityStage, ResamplesTheModelsBeyondTheSimulatedN) {
  const VariabilityStage stage;
  GroupRun run(stage);
  prepare(run, {1000, 2000, 4000, 8000}, 0);
  run.param("extrapolation_factor") = 4.0;
  run.param("extrapolation_points") = 2;
  const StageResult result = run.run();
  const auto simulated = testing::table(stage, result, "variability");
  const auto beyond = testing::table(stage, result, "variability_extrapolation");
  ASSERT_EQ(beyond.size(), 2u);
  EXPECT_EQ(beyond[0].at("n_particles"), 16000);
  EXPECT_EQ(beyond[1].at("n_particles"), 32000);
  const double at_8000 = simulated.back().at("sigma_lmpm").get<double>();
  EXPECT_NEAR(beyond[1].at("sigma_lmpm").get<double>() / at_8000, 0.5, 0.1);
  for (const auto& row : beyond) {
    const double n = row.at("n_particles").get<double>();
    const double spread = row.at("sigma_lmpm").get<double>();
    EXPECT_EQ(row.at("point"), R"({"components.large.mean_um":15})");
    EXPECT_NEAR(row.at("sqrt_n_sigma_lmpm").get<double>(), std::sqrt(n) * spread, 1e-15);
    EXPECT_NEAR(row.at("dn_over_sqrt_n").get<double>(), scalar(result, "d_n") / std::sqrt(n), 1e-15);
    EXPECT_NEAR(row.at("power_law_sigma").get<double>(),
                scalar(result, "prefactor") * std::pow(n, scalar(result, "exponent")), 1e-12);
    EXPECT_NEAR(row.at("dstar_sigma_lmpm").get<double>(), scalar(result, "d_star") * spread, 1e-15);
    EXPECT_GT(row.at("sigma_lmpm_bins").get<double>(), 0.0);
    EXPECT_GT(row.at("sigma_mc").get<double>(), 0.0);
  }
  store::Hdf5Reader out(run.output("variability.h5"));
  EXPECT_EQ(out.shape("extrapolation/lmpm_components"), (std::vector<std::uint64_t>{2, 100}));
  // With the same seed, the resamplings at the simulated N do not depend on
  // the extrapolation (in a campaign a group's seed follows its section's
  // parameters, so changing the extrapolation draws those anew too).
  GroupRun without(stage);
  prepare(without, {1000, 2000, 4000, 8000}, 0);
  without.param("extrapolation_factor") = 1.0;
  const StageResult plain = without.run();
  EXPECT_TRUE(testing::table(stage, plain, "variability_extrapolation").empty());
  EXPECT_EQ(testing::table(stage, plain, "variability").back().at("sigma_lmpm"),
            simulated.back().at("sigma_lmpm"));
}

// Diameters 4.6 to 6 um, all within the LMPM's interaction cut-off (size
// ratio > 0.741): the model reduces to linear mixing of equal specific
// volumes, phi = 1 - n0 for every sample, and its spread is rounding. No
// scale factor or exponent may be fitted to it; the master curve, which
// does vary, keeps its own.
TEST(VariabilityStage, LeavesOutAModelWithoutSpread) {
  const VariabilityStage stage;
  GroupRun run(stage);
  prepare(run, {500, 1000, 2000}, 0, 5.5, 0.1);
  const StageResult result = run.run();
  const auto has = [&](const std::string& name) {
    for (const auto& s : result.scalars) {
      if (s.name == name) return true;
    }
    return false;
  };
  EXPECT_FALSE(has("d_star"));
  EXPECT_FALSE(has("d_star_mean"));
  EXPECT_FALSE(has("d_star_bins"));
  EXPECT_FALSE(has("exponent_lmpm"));
  EXPECT_FALSE(has("exponent_lmpm_bins"));
  EXPECT_TRUE(has("d_star_mc"));
  EXPECT_TRUE(has("exponent"));
  EXPECT_TRUE(testing::table(stage, result, "variability_dstar").empty());
  for (const auto& row : testing::table(stage, result, "variability")) {
    EXPECT_EQ(row.at("sigma_lmpm").get<double>(), 0.0);
    EXPECT_EQ(row.at("sigma_lmpm_bins").get<double>(), 0.0);
    EXPECT_GT(row.at("sigma_mc").get<double>(), 0.0);
    EXPECT_TRUE(row.at("dstar_sigma_lmpm").is_null());
  }
}

// An N with one usable replicate has no spread: it is no point of the
// fits, and its scenes count as excluded.
TEST(VariabilityStage, CountsTheScenesOfAnNWithOneReplicateAsExcluded) {
  const VariabilityStage stage;
  GroupRun run(stage);
  prepare(run, {500, 1000, 2000}, kReplicates - 1);
  const StageResult result = run.run();
  EXPECT_EQ(scalar(result, "points"), 2);
  EXPECT_EQ(scalar(result, "members"), 3 * kReplicates);
  EXPECT_EQ(scalar(result, "excluded"), kReplicates);
}

TEST(VariabilityStage, IsReproducibleFromItsSeed) {
  const VariabilityStage stage;
  GroupRun a(stage), b(stage);
  prepare(a, {500, 1000, 2000}, 0);
  prepare(b, {500, 1000, 2000}, 0);
  EXPECT_EQ(scalar(a.run(), "d_star_mean"), scalar(b.run(), "d_star_mean"));
}

TEST(VariabilityStage, NeedsTwoCountsAndEnoughResamplings) {
  const VariabilityStage stage;
  {
    GroupRun run(stage);
    prepare(run, {1000}, 0);
    EXPECT_THROW(run.run(), StageFailure);
  }
  {
    GroupRun run(stage);
    prepare(run, {500, 1000}, 0);
    run.param("resamplings") = 5;  // fewer than the 12 replicates per N
    EXPECT_THROW(run.run(), StageFailure);
  }
  {
    GroupRun run(stage);
    prepare(run, {500, 1000}, 0);
    for (auto& member : run.context().members) member.params["sampling"]["target_n"] = nullptr;
    EXPECT_THROW(run.run(), StageFailure);
  }
}

}  // namespace
}  // namespace ppipe::stages
