// The nearest name for "did you mean ...?": distances by hand, and where a
// suggestion stops being one.
#include "pipeline/cli/closest_name.h"

#include <gtest/gtest.h>

namespace ppipe::cli {
namespace {

TEST(ClosestName, EditDistanceCountsASwapOfNeighboursAsOne) {
  EXPECT_EQ(edit_distance("status", "status"), 0u);
  EXPECT_EQ(edit_distance("stauts", "status"), 1u);   // "ut" <-> "tu"
  EXPECT_EQ(edit_distance("qurey", "query"), 1u);
  EXPECT_EQ(edit_distance("gc", "gcc"), 1u);          // one insertion
  EXPECT_EQ(edit_distance("place", "placement"), 4u); // four insertions
  EXPECT_EQ(edit_distance("", "run"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // the textbook case
}

TEST(ClosestName, SuggestsOnlyWhatIsNearEnoughToBeATypo) {
  const std::vector<std::string> names = {"run", "status", "query", "explain", "export", "gc"};
  EXPECT_EQ(closest_name("stauts", names), "status");
  EXPECT_EQ(closest_name("expalin", names), "explain");
  EXPECT_EQ(closest_name("RUN", names), "run");  // case does not count
  EXPECT_EQ(closest_name("frobnicate", names), std::nullopt);
  EXPECT_EQ(closest_name("xyz", names), std::nullopt);  // 3 letters: 1 edit allowed
  // The nearest of two candidates wins; a tie keeps the first listed.
  EXPECT_EQ(closest_name("exprt", names), "export");
}

}  // namespace
}  // namespace ppipe::cli
