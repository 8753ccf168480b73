// The fast compression protocol (stages/lammps_protocols.h) on the
// 200-particle bidisperse scene of tests/lammps/driver_run_test, against the
// thesis protocol on the same placement: both resolved from the compress
// stage's own parameter table, as a recipe with `protocol: fast` or
// `protocol: thesis` resolves them. The fast one must reach its exit rule
// jammed (every final overlap below 1e-2 of the smaller radius, Z_nr within
// 0.4 of the isostatic 6 of frictionless spheres, Sec. 2.1.3) in fewer steps.
#include <gtest/gtest.h>

#include "stages/compress_stage.h"
#include "stages/lammps/driver_outcome.h"
#include "stages/lammps/lammps_stage_runner.h"
#include "stages/lammps_protocols.h"
#include "tests/lammps/lammps_scene_support.h"
#include "tests/support/temp_dir.h"

namespace ppipe::stages {
namespace {

using nlohmann::json;

// The compression section a recipe with only `protocol: NAME` resolves to.
json section_of(const std::string& protocol) {
  const CompressStage stage;
  json section = json::object();
  for (const auto& p : stage.spec().params) section[p.name] = p.default_value;
  for (const auto& preset : stage.spec().presets) {
    if (preset.name != protocol) continue;
    for (const auto& item : preset.values.items()) section[item.key()] = item.value();
  }
  section[kProtocolParam] = protocol;
  return section;
}

json compress(const std::string& protocol, const testing::TempDir& dir) {
  std::vector<double> upper;
  lammps::write_lammps_data_file(dir / "start.data", lammps::scenes::bidisperse_scene(200, 5, upper),
                                 "protocol test");
  lammps::DriverControl control = lammps::scenes::compression_control(dir.path(), upper);
  apply_compression_section(section_of(protocol), control);
  return lammps::run_lammps_driver(control, 1, [](const std::string&) {});
}

TEST(FastProtocol, JamsInFewerStepsThanTheThesisProtocol) {
  lammps::scenes::point_at_the_driver();
  testing::TempDir fast_dir, thesis_dir;
  const json fast = compress("fast", fast_dir);
  const json thesis = compress("thesis", thesis_dir);
  const lammps::TimeSeriesRow last = lammps::time_series_row_from_json(fast.at("final"));
  RecordProperty("fast_steps", std::to_string(fast.at("steps").get<long>()));
  RecordProperty("thesis_steps", std::to_string(thesis.at("steps").get<long>()));
  // The exit rule held at P (after the precompression at 10 P).
  EXPECT_LT(last.cundall, 0.01);
  EXPECT_LT(last.pressure_ratio, 1e-3);
  EXPECT_NEAR(last.pressure, 1e-6, 0.05e-6);
  EXPECT_GT(fast.at("precompression_end_step").get<long>(), 0);
  EXPECT_LT(last.max_relative_overlap, 1e-2);
  EXPECT_NEAR(last.nonrattler_coordination, 6.0, 0.4);
  EXPECT_LT(fast.at("steps").get<long>(), thesis.at("steps").get<long>());
  // The thesis protocol runs unstaged.
  EXPECT_EQ(thesis.at("precompression_end_step").get<long>(), -1);
}

}  // namespace
}  // namespace ppipe::stages
