// Progress of a run: the ETA from recorded costs, the status line on a
// terminal, and the heartbeat of a log, on a fake clock (no test sleeps).
#include <gtest/gtest.h>

#include <cstdio>

#include "pipeline/stage_cost.h"
#include "pipeline/status_printer.h"

namespace ppipe::pipeline {
namespace {

using namespace std::chrono_literals;

TEST(StageCost, SameKindAndSizeFirstThenScaledFromTheNearestSize) {
  CostEstimator costs;
  costs.add({"place", 1000, 2.0});
  costs.add({"place", 1000, 4.0});
  costs.add({"place", 8000, 40.0});
  costs.add({"compress", 1000, 0.0});  // unmeasured: ignored
  EXPECT_DOUBLE_EQ(*costs.estimate("place", 1000), 3.0);   // (2 + 4) / 2
  EXPECT_DOUBLE_EQ(*costs.estimate("place", 2000), 6.0);   // nearest 1000: 3 x 2000/1000
  EXPECT_DOUBLE_EQ(*costs.estimate("place", 6000), 30.0);  // nearest 8000: 40 x 6000/8000
  EXPECT_FALSE(costs.estimate("compress", 1000));
  EXPECT_FALSE(costs.estimate("tessellate", 1000));
}

TEST(StageCost, EtaIsTheRemainingWorkOverTheSlots) {
  // Three waiting at 3 s, one running at 3 s for 1 s already, 2 slots:
  // (3 + 3 + 3 + (3 - 1)) / 2 = 5.5 s.
  std::vector<RemainingStage> remaining = {{3.0, 0.0}, {3.0, 0.0}, {3.0, 0.0}, {3.0, 1.0}};
  EXPECT_DOUBLE_EQ(*eta_seconds(remaining, 2), 5.5);
  // A stage running longer than its estimate counts as 0, not negative.
  EXPECT_DOUBLE_EQ(*eta_seconds({{3.0, 10.0}}, 1), 0.0);
  remaining.push_back({std::nullopt, 0.0});
  EXPECT_FALSE(eta_seconds(remaining, 2));
}

TEST(StatusPrinter, Durations) {
  EXPECT_EQ(format_duration(0.42), "0.4 s");
  EXPECT_EQ(format_duration(42), "42 s");
  EXPECT_EQ(format_duration(302), "5m02s");
  EXPECT_EQ(format_duration(3 * 3600 + 7 * 60 + 5), "3h07m");
}

class PrinterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = std::tmpfile();
    err_ = std::tmpfile();
  }
  void TearDown() override {
    std::fclose(out_);
    std::fclose(err_);
  }
  static std::string text(std::FILE* file) {
    std::fflush(file);
    std::rewind(file);
    std::string all;
    char buffer[512];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, file)) all.append(buffer, n);
    return all;
  }
  StatusPrinter printer(bool smart) {
    return StatusPrinter(out_, smart, false, err_, [this] { return now_; }, 60s);
  }
  ProgressView view() {
    ProgressView v;
    v.finished = 3;
    v.total = 9;
    v.running = {"compress scene 2 (N=2000, rep 1) step 120000", "place scene 5 (N=2000, rep 2)"};
    v.elapsed_seconds = 65;
    v.eta_seconds = 130;
    return v;
  }
  std::FILE* out_ = nullptr;
  std::FILE* err_ = nullptr;
  std::chrono::steady_clock::time_point now_{};
};

TEST_F(PrinterTest, ALogGetsAHeartbeatAfterAMinuteOfSilenceOnly) {
  StatusPrinter p = printer(false);
  now_ += 30s;
  p.progress(view());  // 30 s of silence: nothing yet
  EXPECT_EQ(text(out_), "");
  now_ += 31s;
  EXPECT_TRUE(p.wants_progress());
  p.progress(view());  // 61 s: the heartbeat, with every running stage and its step
  const std::string beat =
      "[3/9] 1m05s, ETA 2m10s; running: compress scene 2 (N=2000, rep 1) step 120000 | "
      "place scene 5 (N=2000, rep 2)\n";
  EXPECT_EQ(text(out_), beat);
  now_ += 59s;
  p.progress(view());  // 59 s after the heartbeat: silent again
  EXPECT_EQ(text(out_), beat);
  p.finished(4, 9, "place scene 5 (N=2000, rep 2)", 12.5);  // a finished line is a sign of life
  now_ += 59s;
  p.progress(view());
  const std::string finished = "[4/9] place scene 5 (N=2000, rep 2) (12.5 s)\n";
  EXPECT_EQ(text(out_), beat + finished);
  now_ += 1s;
  p.progress(view());  // a minute after the finished line
  EXPECT_EQ(text(out_), beat + finished + beat);
}

TEST_F(PrinterTest, FailuresGoToStderr) {
  StatusPrinter p = printer(false);
  p.failure("place scene 7 (N=2000, rep 3)", "physically invalid: could not place particle 3");
  EXPECT_EQ(text(out_), "");
  EXPECT_EQ(text(err_),
            "FAILED: place scene 7 (N=2000, rep 3): physically invalid: could not place particle 3\n");
}

TEST_F(PrinterTest, ATerminalGetsOneLineWithEveryRunningStage) {
  StatusPrinter p = printer(true);
  EXPECT_TRUE(p.wants_progress());  // redrawn whenever asked
  ProgressView v = view();
  v.running = {"compress scene 2 step 1e5", "place scene 5"};
  v.eta_seconds.reset();
  p.progress(v);
  p.done();
  // No ETA while a kind of stage has no recorded cost.
  EXPECT_EQ(text(out_), "\r[3/9] 1m05s: compress scene 2 step 1e5 | place scene 5\x1b[K\n");
}

}  // namespace
}  // namespace ppipe::pipeline
