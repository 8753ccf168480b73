// Stage `coordination`: the tables for a hand-built contact list, worked
// out by hand, and the balance N_i Z_ij = N_j Z_ji of the matrix rows.
#include "stages/coordination_stage.h"

#include <gtest/gtest.h>

#include "stages/contact_artifact.h"
#include "store/hdf5_artifact.h"
#include "tests/unit/analysis_stage_support.h"

namespace ppipe::stages {
namespace {

using testing::StageRun;

geometry::Contact pair(std::uint32_t i, std::uint32_t j) {
  geometry::Contact c;
  c.i = i;
  c.j = j;
  c.overlap = 0.01;
  return c;
}

// Components {0, 1, 1, 2, 2, 2}; particle 5 (d = 10) is the large one and
// touches its own image. Bonded (beyond contact): 0-4.
// Contacts per particle: 2, 3, 2, 2, 1, 6 (16 = 2M, M = 8).
void prepare(StageRun& run) {
  run.set_packing(testing::particle_state(
      {30, 0, 0, 0, 30, 0, 0, 0, 30}, {0, 0, 0},
      {{1, 1, 1}, {3, 1, 1}, {5, 1, 1}, {7, 1, 1}, {9, 1, 1}, {20, 20, 20}},
      {1, 1, 1.2, 1.5, 2, 10}, {0, 1, 1, 2, 2, 2}, {"API", "filler", "lubricant"}));
  geometry::ContactLists lists;
  lists.contacts = {pair(0, 1), pair(0, 3), pair(1, 2), pair(1, 5),
                    pair(2, 5), pair(3, 5), pair(4, 5), pair(5, 5)};
  lists.near_pairs = {pair(0, 4)};
  write_contact_lists(run.input("contacts") / kContactFileName, {"packing", 1, "k"}, lists, 6);
}

TEST(CoordinationStage, MatrixDistributionAndSizeClassesByHand) {
  const CoordinationStage stage;
  StageRun run(stage);
  prepare(run);
  const StageResult result = run.run();

  // M_00 = 0, M_01 = 1, M_02 = 1, M_11 = 1, M_12 = 2, M_22 = 3; N = 1, 2, 3.
  const double expected[3][3] = {{0, 1, 1}, {0.5, 1, 1}, {1.0 / 3, 2.0 / 3, 2}};
  const int contacts[3][3] = {{0, 1, 1}, {1, 1, 2}, {1, 2, 3}};
  const int particles[3] = {1, 2, 3};
  const auto matrix = testing::table(stage, result, "coordination_matrix");
  ASSERT_EQ(matrix.size(), 9u);
  double got[3][3] = {};
  int got_particles[3] = {};
  for (const auto& row : matrix) {
    const int i = row.at("component_i").get<int>(), j = row.at("component_j").get<int>();
    EXPECT_NEAR(row.at("coordination").get<double>(), expected[i][j], 1e-15) << i << "," << j;
    EXPECT_EQ(row.at("contacts").get<int>(), contacts[i][j]);
    EXPECT_EQ(row.at("particles_i").get<int>(), particles[i]);
    got[i][j] = row.at("coordination").get<double>();
    got_particles[i] = row.at("particles_i").get<int>();
  }
  // The stage's rows balance: N_i Z_ij = N_j Z_ji = M_ij off the diagonal,
  // and N_i Z_ii = 2 M_ii (a contact within component i counts at both
  // ends), on the values it wrote: a matrix normalised by N_j instead of
  // N_i, or a diagonal counted once, breaks it.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(got_particles[i] * got[i][j], got_particles[j] * got[j][i], 1e-12)
          << i << "," << j;
      EXPECT_NEAR(got_particles[i] * got[i][j], (i == j ? 2 : 1) * contacts[i][j], 1e-12)
          << i << "," << j;
    }
  }
  EXPECT_EQ(matrix[3].at("name_i"), "filler");
  EXPECT_EQ(matrix[3].at("name_j"), "API");
  EXPECT_DOUBLE_EQ(testing::component_scalar(result, 0, "mean_contacts"), 2.0);
  EXPECT_DOUBLE_EQ(testing::component_scalar(result, 1, "mean_contacts"), 2.5);
  EXPECT_DOUBLE_EQ(testing::component_scalar(result, 2, "mean_contacts"), 3.0);

  // Contact numbers 0..6 for each component.
  const auto distribution = testing::table(stage, result, "contact_number_distribution");
  ASSERT_EQ(distribution.size(), 3u * 7u);
  const int counts[3][7] = {{0, 0, 1, 0, 0, 0, 0}, {0, 0, 1, 1, 0, 0, 0}, {0, 1, 1, 0, 0, 0, 1}};
  for (const auto& row : distribution) {
    const int k = row.at("component").get<int>(), z = row.at("contacts").get<int>();
    EXPECT_EQ(row.at("particles").get<int>(), counts[k][z]) << k << "," << z;
    EXPECT_NEAR(row.at("fraction").get<double>(), counts[k][z] / double(particles[k]), 1e-15);
  }

  // 95th percentile of {1, 1, 1.2, 1.5, 2, 10}: rank 4.75, 2 + 0.75 * 8 = 8.
  EXPECT_DOUBLE_EQ(testing::scalar(result, "split_diameter"), 8.0);
  EXPECT_EQ(testing::scalar(result, "small_particles"), 5);
  EXPECT_EQ(testing::scalar(result, "contacts_small_small"), 3);
  EXPECT_EQ(testing::scalar(result, "contacts_small_large"), 4);
  EXPECT_EQ(testing::scalar(result, "contacts_large_large"), 1);
  const auto sizes = testing::table(stage, result, "size_class_contacts");
  ASSERT_EQ(sizes.size(), 4u);
  EXPECT_EQ(sizes[1].at("class_i"), "small");
  EXPECT_EQ(sizes[1].at("class_j"), "large");
  EXPECT_DOUBLE_EQ(sizes[0].at("coordination").get<double>(), 6.0 / 5);
  EXPECT_DOUBLE_EQ(sizes[1].at("coordination").get<double>(), 4.0 / 5);
  EXPECT_DOUBLE_EQ(sizes[2].at("coordination").get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(sizes[3].at("coordination").get<double>(), 2.0);

  store::Hdf5Reader in(run.output("coordination.h5"));
  EXPECT_EQ(in.shape("components/distribution"), (std::vector<std::uint64_t>{3, 7}));
  EXPECT_EQ(in.read_ints("size_classes/class"), (std::vector<std::int32_t>{0, 0, 0, 0, 0, 1}));
}

TEST(CoordinationStage, BondedPairsCountWhenAsked) {
  const CoordinationStage stage;
  StageRun run(stage);
  prepare(run);
  run.param("count_bonded") = true;
  const StageResult result = run.run();
  EXPECT_EQ(testing::scalar(result, "contacts_counted"), 9);
  EXPECT_DOUBLE_EQ(testing::component_scalar(result, 0, "mean_contacts"), 3.0);
  for (const auto& row : testing::table(stage, result, "coordination_matrix")) {
    if (row.at("component_i") == 2 && row.at("component_j") == 0) {
      EXPECT_NEAR(row.at("coordination").get<double>(), 2.0 / 3, 1e-15);
    }
  }
}

TEST(CoordinationStage, ContactsOfAnotherPackingAreRejected) {
  const CoordinationStage stage;
  StageRun run(stage);
  prepare(run);
  geometry::ContactLists lists;
  lists.contacts = {pair(0, 9)};
  write_contact_lists(run.input("contacts") / kContactFileName, {"packing", 1, "k"}, lists, 10);
  EXPECT_THROW(run.run(), StageFailure);
}

}  // namespace
}  // namespace ppipe::stages
