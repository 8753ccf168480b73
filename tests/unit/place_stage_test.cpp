// Stage `place`: a sample that cannot be placed at phi0 is a physically
// invalid run (status 'invalid', with the reason), not a crash.
#include "stages/place_stage.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "stages/sample_stage.h"
#include "store/hdf5_artifact.h"
#include "tests/unit/analysis_stage_support.h"

namespace ppipe::stages {
namespace {

using testing::StageRun;

void write_sample(StageRun& run, const std::vector<double>& diameters) {
  store::Hdf5Writer out(run.input("sample") / kSampleFileName, {"sample", 1, "sample-key"});
  out.write("diameters", diameters, {diameters.size()});
  out.write("components", std::vector<std::int32_t>(diameters.size(), 0), {diameters.size()});
  out.write("component_names", std::vector<std::string>{"one"});
  out.write_attribute("d_min_um", 10.0);
  out.close();
}

StageFailure failure_of(StageRun& run) {
  try {
    run.run();
  } catch (const StageFailure& e) {
    return e;
  }
  ADD_FAILURE() << "the placement succeeded";
  return StageFailure("");
}

TEST(PlaceStage, PhiTooHighForRandomPlacementIsPhysicallyInvalid) {
  // Equal spheres at 0.6: random sequential placement stops near 0.38.
  const PlaceStage stage;
  StageRun run(stage);
  write_sample(run, std::vector<double>(200, 1.0));
  run.param("phi0") = 0.6;
  run.param("max_attempts") = 200;
  const StageFailure f = failure_of(run);
  EXPECT_TRUE(f.physically_invalid()) << f.what();
  EXPECT_NE(std::string(f.what()).find("too high"), std::string::npos) << f.what();
}

TEST(PlaceStage, ParticleWiderThanTheBoxIsPhysicallyInvalid) {
  const PlaceStage stage;
  StageRun run(stage);
  write_sample(run, {10.0, 1.0});
  run.param("phi0") = 0.6;
  const StageFailure f = failure_of(run);
  EXPECT_TRUE(f.physically_invalid()) << f.what();
}

}  // namespace
}  // namespace ppipe::stages
