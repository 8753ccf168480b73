// The protocol benchmark's figures (pipeline/report/protocol_figures.h) on a
// table written by hand: the Pareto front of a worked example, the plotted
// numbers (|error| and the half-width of its interval, CPU seconds summed
// over compress and adhere), a scene with too few variants, and the CSV
// reader's refusals.
#include <gtest/gtest.h>

#include <fstream>

#include "pipeline/report/figure_support.h"
#include "pipeline/report/protocol_figures.h"
#include "tests/support/temp_dir.h"

namespace ppipe::report {
namespace {

namespace fs = std::filesystem;

// Cost and error of five variants, worked by hand: A (10, 0.5) and
// B (20, 0.2) and E (40, 0.0) are on the front; C (30, 0.3) is beaten by B
// (cheaper and closer), D (20, 0.4) by B (as cheap, closer).
TEST(ProtocolFigures, ParetoFrontOfAWorkedExample) {
  const std::vector<double> cost = {10, 20, 30, 20, 40};
  const std::vector<double> error = {0.5, 0.2, 0.3, 0.4, 0.0};
  EXPECT_EQ(pareto_front(cost, error), (std::vector<bool>{true, true, false, false, true}));
  // Two identical variants do not beat each other.
  EXPECT_EQ(pareto_front({5, 5}, {0.1, 0.1}), (std::vector<bool>{true, true}));
}

const char* kCsv =
    "scene,variant,replicates,compress_cpu_s,adhere_cpu_s,phi_error,phi_low,phi_high,"
    "Z_nr_error,Z_nr_low,Z_nr_high\n"
    "s1,reference,4,40,10,0,0,0,0,0,0\n"
    "s1,thesis,4,20,8,-0.002,-0.004,0,0.1,0.0,0.2\n"
    "s1,fast,4,6,4,0.001,-0.002,0.004,-0.3,-0.5,-0.1\n"
    "s1,slow,4,30,10,0.003,0.001,0.005,0.2,0.1,0.3\n"
    "s2,reference,4,40,nan,0,0,0,0,0,0\n"
    "s2,thesis,4,20,8,0.001,0,0.002,0.1,0,0.2\n";

fs::path write_csv(const testing::TempDir& dir, const std::string& text) {
  const fs::path file = dir / "protocols.csv";
  std::ofstream(file) << text;
  return file;
}

TEST(ProtocolFigures, PlottedNumbersAreTheTablesWithTheFrontFirst) {
  testing::TempDir dir;
  const Table table = read_protocol_table(write_csv(dir, kCsv));
  ASSERT_EQ(table.rows.size(), 6u);
  const auto figures = protocol_figures(table, "protocols.csv");
  ASSERT_EQ(figures.size(), 4u);  // two scenes x (phi, Z_nr)
  const Figure& phi = figures[0];
  EXPECT_EQ(phi.name, "protocols-s1-phi");
  ASSERT_TRUE(phi.computed());
  // Costs 50, 28, 10, 40; |errors| 0, 0.002, 0.001, 0.003. Front: fast
  // (10, 0.001) and reference (50, 0); thesis (28, 0.002) is beaten by
  // fast, slow (40, 0.003) by fast too.
  ASSERT_EQ(phi.data.rows.size(), 4u);
  const std::vector<std::string> order = {"fast", "reference", "thesis", "slow"};
  const std::vector<double> cpu = {10, 50, 28, 40};
  const std::vector<double> abs_error = {0.001, 0, 0.002, 0.003};
  const std::vector<double> half_width = {0.003, 0, 0.002, 0.002};
  const std::vector<int> front = {1, 1, 0, 0};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& row = phi.data.rows[k];
    EXPECT_EQ(cli::value_text(row[0]), order[k]);
    EXPECT_DOUBLE_EQ(number(row[1]), cpu[k]);
    EXPECT_NEAR(number(row[2]), abs_error[k], 1e-15);
    EXPECT_NEAR(number(row[3]), half_width[k], 1e-15);
    EXPECT_EQ(number(row[4]), front[k]);
    EXPECT_EQ(number(row[5]), order[k] == "thesis" ? 1 : 0);
  }
  // The front's two rows are what `every ::0::1` draws.
  EXPECT_NE(phi.plot.find("every ::0::1 "), std::string::npos) << phi.plot;

  const Figure& z_nr = figures[1];
  EXPECT_EQ(z_nr.name, "protocols-s1-z-nr");
  // |Z_nr errors| 0, 0.1, 0.3, 0.2: the front is reference (50, 0),
  // thesis (28, 0.1) and fast (10, 0.3).
  EXPECT_EQ(cli::value_text(z_nr.data.rows[0][0]), "fast");
  EXPECT_EQ(cli::value_text(z_nr.data.rows[1][0]), "thesis");
  EXPECT_EQ(cli::value_text(z_nr.data.rows[2][0]), "reference");
  EXPECT_EQ(number(z_nr.data.rows[3][4]), 0);

  // Scene s2: the reference has no adhesion time, so one variant is left.
  EXPECT_FALSE(figures[2].computed());
  EXPECT_NE(figures[2].missing_reason.find("scene s2 has 1 variant"), std::string::npos)
      << figures[2].missing_reason;
}

TEST(ProtocolFigures, MalformedCsvIsRefusedWithFileAndLine) {
  testing::TempDir dir;
  try {
    read_protocol_table(write_csv(dir, std::string(kCsv) + "s3,fast,4\n"));
    FAIL() << "a short row was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("protocols.csv:8: 3 fields where the header has 11"),
              std::string::npos)
        << e.what();
  }
  try {
    read_protocol_table(write_csv(dir, "a,b\n1,2\n"));
    FAIL() << "a table without the benchmark's columns was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("protocols.csv:1: no column 'scene'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ppipe::report
