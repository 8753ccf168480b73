// Every loop of the sampler that a recipe value drives ends, with a
// message, even on parameters the recipe loader would refuse.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "stages/physics/lognormal.h"
#include "stages/physics/particle_sampling.h"

namespace ppipe::physics {
namespace {

using Clock = std::chrono::steady_clock;

SamplingRequest one_component(double mean, double std_dev) {
  SamplingRequest request;
  ComponentDistribution c;
  c.diameter = lognormal_from_mean_and_std(mean, std_dev);
  c.target_fraction = 1.0;
  request.components = {c};
  request.target_count = 100;
  return request;
}

std::string message_of(const SamplingRequest& request) {
  RandomStream stream(1);
  try {
    sample_particles(request, stream);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "sampled";
  return "";
}

TEST(SamplingBounds, HugeMeanAndSpreadFailAtOnce) {
  const auto start = Clock::now();
  const std::string message = message_of(one_component(1e308, 1e308));
  EXPECT_EQ(message.rfind("component 0: the mean and standard deviation give no finite lognormal", 0),
            0u) << message;
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(2));
}

TEST(SamplingBounds, TooManyParticlesFailBeforeTheFirstDraw) {
  SamplingRequest request = one_component(10, 1);
  request.target_count = request.max_count + 1;
  const auto start = Clock::now();
  EXPECT_EQ(message_of(request), "the sample would hold more than 50000000 particles");
  request.target_count = 0;
  request.components[0].fixed_count = request.max_count + 1;
  EXPECT_EQ(message_of(request), "the sample would hold more than 50000000 particles");
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(2));
}

TEST(SamplingBounds, ADrawThatCanNeverSucceedEnds) {
  RandomStream stream(3);
  const LognormalParameters p = lognormal_from_mean_and_std(10, 1);
  const auto start = Clock::now();
  try {
    draw_lognormal(stream, p, 1e6, 2e6);  // far beyond the distribution: probability 0
    ADD_FAILURE() << "drew a diameter";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("in 100000000 draws of the lognormal"), std::string::npos)
        << e.what();
  }
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(30));
}

}  // namespace
}  // namespace ppipe::physics
