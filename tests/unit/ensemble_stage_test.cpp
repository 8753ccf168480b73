// Stage `ensemble` over replicates prepared by hand: means, standard
// deviations and chi-square intervals worked out by hand, failed and
// invalid replicates excluded and counted, and a quantity one replicate
// lacks counted for that quantity alone.
#include "stages/ensemble_stage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/analysis_stage_support.h"
#include "tests/unit/group_stage_support.h"

namespace ppipe::stages {
namespace {

using nlohmann::json;
using testing::GroupRun;
using testing::scalar;

const json kPoint = {{"sampling.target_n", 2000}};
const json kParams = {{"sampling", {{"target_n", 2000}}},
                      {"components", json::array({{{"name", "small"}}, {{"name", "large"}}})}};

void add_replicate(GroupRun& run, int replicate, double phi, double z, bool with_z_nr) {
  const std::size_t m = run.add_member(kPoint, replicate, kParams, true);
  StageResult packing;
  packing.add("phi", phi);
  packing.add("Z", z, "contacts/particle");
  if (with_z_nr) packing.add("Z_nr", 6.0 + phi, "contacts/particle");
  packing.add_component(1, "phi", phi / 2);
  testing::write_result(run.input(m, "packing"), packing);
  StageResult lmpm;
  lmpm.add("phi_lmpm_components", 0.65);
  testing::write_result(run.input(m, "lmpm"), lmpm);
  StageResult sample;
  sample.add("n_total", 2000, "particles");
  testing::write_result(run.input(m, "sample"), sample);
}

const std::map<std::string, json>* find_row(const std::vector<std::map<std::string, json>>& rows,
                                            const std::string& quantity, const json& component) {
  for (const auto& row : rows) {
    if (row.at("quantity") == quantity && row.at("component") == component) return &row;
  }
  return nullptr;
}

TEST(EnsembleStage, StatisticsOverTheRemainingReplicates) {
  const EnsembleStage stage;
  GroupRun run(stage);
  add_replicate(run, 1, 0.60, 5.0, true);
  run.add_member(kPoint, 2, kParams, false);  // failed
  add_replicate(run, 3, 0.62, 5.5, false);    // no z_nr
  run.add_member(kPoint, 4, kParams, false);  // physically invalid
  add_replicate(run, 5, 0.64, 6.0, true);
  const StageResult result = run.run();

  EXPECT_EQ(scalar(result, "members"), 5);
  EXPECT_EQ(scalar(result, "replicates"), 3);
  EXPECT_EQ(scalar(result, "excluded"), 2);
  // phi = 0.60, 0.62, 0.64: mean 0.62, s = 0.02; with 2 degrees of freedom
  // the chi-square quantiles are -2 ln(1 - p).
  EXPECT_NEAR(scalar(result, "phi_mean"), 0.62, 1e-15);
  EXPECT_NEAR(scalar(result, "phi_std"), 0.02, 1e-15);
  EXPECT_NEAR(scalar(result, "phi_std_ci_low"), 0.02 * std::sqrt(2.0 / (-2 * std::log(0.025))),
              1e-12);
  EXPECT_NEAR(scalar(result, "phi_std_ci_high"), 0.02 * std::sqrt(2.0 / (-2 * std::log(0.975))),
              1e-12);
  // t_{0.975,2} = 4.30265272975: mean +- 4.3027 * 0.02 / sqrt(3).
  EXPECT_NEAR(scalar(result, "phi_mean_ci_high"), 0.62 + 4.30265272974946 * 0.02 / std::sqrt(3.0),
              1e-11);

  const auto rows = testing::table(stage, result, "ensemble_stats");
  const auto* phi = find_row(rows, "phi", json());
  ASSERT_NE(phi, nullptr);
  EXPECT_EQ(phi->at("source"), "packing");
  EXPECT_EQ(phi->at("point"), R"({"sampling.target_n":2000})");
  EXPECT_EQ(phi->at("n_particles"), 2000);
  EXPECT_EQ(phi->at("replicates"), 3);
  EXPECT_EQ(phi->at("excluded"), 2);
  EXPECT_NEAR(phi->at("cov").get<double>(), 0.02 / 0.62, 1e-14);
  EXPECT_EQ(phi->at("min"), 0.60);
  EXPECT_EQ(phi->at("max"), 0.64);
  // z_nr: replicates 1 and 5 only.
  const auto* z_nr = find_row(rows, "Z_nr", json());
  ASSERT_NE(z_nr, nullptr);
  EXPECT_EQ(z_nr->at("replicates"), 2);
  EXPECT_EQ(z_nr->at("excluded"), 3);
  EXPECT_NEAR(z_nr->at("std").get<double>(), std::sqrt(0.0008), 1e-14);
  // A per-component quantity, by component name.
  const auto* large = find_row(rows, "phi", "large");
  ASSERT_NE(large, nullptr);
  EXPECT_NEAR(large->at("mean").get<double>(), 0.31, 1e-15);
  // The LMPM prediction has no spread here.
  const auto* lmpm = find_row(rows, "phi_lmpm_components", json());
  ASSERT_NE(lmpm, nullptr);
  EXPECT_EQ(lmpm->at("source"), "lmpm");
  EXPECT_EQ(lmpm->at("std"), 0.0);
}

TEST(EnsembleStage, OneReplicateHasNoSpread) {
  const EnsembleStage stage;
  GroupRun run(stage);
  add_replicate(run, 1, 0.6, 5.0, true);
  run.add_member(kPoint, 2, kParams, false);
  const StageResult result = run.run();
  EXPECT_EQ(scalar(result, "phi_mean"), 0.6);
  for (const auto& s : result.scalars) EXPECT_NE(s.name, "phi_std");
  const auto rows = testing::table(stage, result, "ensemble_stats");
  EXPECT_TRUE(find_row(rows, "phi", json())->at("std").is_null());
}

TEST(EnsembleStage, SaysSoWhenNoReplicateRemains) {
  const EnsembleStage stage;
  GroupRun run(stage);
  run.add_member(kPoint, 1, kParams, false);
  run.add_member(kPoint, 2, kParams, false);
  const StageResult result = run.run();
  EXPECT_EQ(scalar(result, "replicates"), 0);
  EXPECT_EQ(scalar(result, "excluded"), 2);
  EXPECT_TRUE(testing::table(stage, result, "ensemble_stats").empty());
}

}  // namespace
}  // namespace ppipe::stages
