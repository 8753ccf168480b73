// Every example query of docs/database.md and docs/cli.md, taken from the
// Markdown itself (```sql blocks; `ppipe query "..."` in ```sh blocks), run
// on the report's fixture campaign: it must run, have exactly the columns
// its comment names, and return one row per what the comment says. The
// fixture (report_support.h) is an N-sweep, sampling.target_n in {30, 45}
// with three replicates each, of two components, computing every output,
// so the counts below follow from its recipe alone.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "tests/scenario/report_support.h"

namespace ppipe::testing {
namespace {

struct Example {
  std::string file;
  std::string comment;  // the comment lines, joined by spaces
  std::string sql;
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string strip_comment(const std::string& line, const std::string& marker) {
  std::string rest = line.substr(line.find(marker) + marker.size());
  if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
  return rest;
}

// The fenced blocks of `language` in a Markdown file, each as its lines.
std::vector<std::vector<std::string>> fenced_blocks(const std::string& markdown,
                                                    const std::string& language) {
  std::vector<std::vector<std::string>> blocks;
  bool inside = false;
  for (const auto& line : lines_of(markdown)) {
    if (!inside && line == "```" + language) {
      inside = true;
      blocks.emplace_back();
    } else if (inside && line == "```") {
      inside = false;
    } else if (inside) {
      blocks.back().push_back(line);
    }
  }
  return blocks;
}

std::vector<Example> examples_of(const std::string& name) {
  const std::string markdown = text_of(std::string(PPIPE_SOURCE_DIR) + "/docs/" + name);
  std::vector<Example> examples;
  // A ```sql block: its leading `--` lines are the comment, the rest the SQL.
  for (const auto& block : fenced_blocks(markdown, "sql")) {
    Example e{name, "", ""};
    for (const auto& line : block) {
      if (e.sql.empty() && line.rfind("--", 0) == 0) {
        e.comment += strip_comment(line, "--") + " ";
      } else {
        e.sql += line + "\n";
      }
    }
    examples.push_back(e);
  }
  // A ```sh block: `# ...` lines comment the `ppipe query [--csv] "SQL"`
  // that follows, whose SQL may run over several lines.
  for (const auto& block : fenced_blocks(markdown, "sh")) {
    std::string comment, command;
    for (const auto& line : block) {
      if (command.empty() && line.rfind("#", 0) == 0) {
        comment += strip_comment(line, "#") + " ";
        continue;
      }
      command += line + "\n";
      const auto open = command.find('"');
      const auto close = open == std::string::npos ? open : command.find('"', open + 1);
      if (close == std::string::npos) continue;  // the SQL goes on
      if (command.find("ppipe query") != std::string::npos) {
        examples.push_back({name, comment, command.substr(open + 1, close - open - 1)});
      }
      comment.clear();
      command.clear();
    }
  }
  return examples;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

// What "one row per ..." means in the fixture campaign.
const std::map<std::string, std::size_t> kRowsPer = {
    {"scene", 6},                      // 2 values of N x 3 replicates
    {"sweep point", 2},                // N = 30, 45
    {"component", 2},                  // API, filler
    {"sweep point and component", 4},  // 2 x 2
    {"N", 2},                          // one blend, two N
    {"stage", 14},                     // the 14 outputs, one stage each
    {"failed, invalid or skipped stage of a scene", 0},  // nothing fails
};

class DocExamplesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { fixture_ = new ReportFixture(report_fixture()); }
  static void TearDownTestSuite() { delete fixture_; }
  static ReportFixture* fixture_;

  void check(const Example& e) {
    SCOPED_TRACE(e.file + ": " + e.comment + "\n" + e.sql);
    const std::regex promise(
        R"(one row per ([A-Za-z ,]+?): ([A-Za-z_][A-Za-z0-9_]*(?:, [A-Za-z_][A-Za-z0-9_]*)*))");
    std::smatch match;
    ASSERT_TRUE(std::regex_search(e.comment, match, promise))
        << "the example's comment does not say what it returns: \"(one row per WHAT: column, "
           "column, ...)\"";
    const std::string per = match[1];
    const auto expected_rows = kRowsPer.find(per);
    ASSERT_NE(expected_rows, kRowsPer.end()) << "no known count for \"one row per " << per << "\"";
    std::vector<std::string> columns;
    const std::string named = match[2];
    std::stringstream in(named);
    for (std::string c; std::getline(in, c, ',');) columns.push_back(c[0] == ' ' ? c.substr(1) : c);

    const auto result = ppipe({"query", "--store", fixture_->store.string(), "--csv", e.sql});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(result.err, "");
    const auto lines = lines_of(result.out);
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(split_csv_line(lines[0]), columns);
    EXPECT_EQ(lines.size() - 1, expected_rows->second) << result.out;
  }
};

ReportFixture* DocExamplesTest::fixture_ = nullptr;

TEST_F(DocExamplesTest, DatabaseMdExamplesReturnWhatTheySay) {
  const auto examples = examples_of("database.md");
  EXPECT_GE(examples.size(), 9u);  // the file's examples are found at all
  for (const auto& e : examples) check(e);
}

TEST_F(DocExamplesTest, CliMdExamplesReturnWhatTheySay) {
  const auto examples = examples_of("cli.md");
  EXPECT_GE(examples.size(), 2u);
  for (const auto& e : examples) check(e);
}

// scene_summary and the swept columns agree with the tables they come
// from, row by row.
TEST_F(DocExamplesTest, SceneSummaryIsTheResultsSideBySide) {
  const std::string store = fixture_->store.string();
  const auto wide = query_csv(
      store, "SELECT scene_id, sampling_target_n, phi, Z, Z_nr, rattler_fraction, "
             "zero_contact_fraction, state, packing_status FROM scene_summary ORDER BY scene_id");
  const auto narrow = query_csv(
      store,
      "SELECT s.scene_id, json_extract(s.point_json, '$.\"sampling.target_n\"'), "
      "(SELECT value FROM results WHERE scene_id = s.scene_id AND stage = 'packing' AND name = 'phi'), "
      "(SELECT value FROM results WHERE scene_id = s.scene_id AND stage = 'packing' AND name = 'Z'), "
      "(SELECT value FROM results WHERE scene_id = s.scene_id AND stage = 'packing' AND name = 'Z_nr'), "
      "(SELECT value FROM results WHERE scene_id = s.scene_id AND stage = 'packing' AND "
      "name = 'rattler_fraction'), "
      "(SELECT value FROM results WHERE scene_id = s.scene_id AND stage = 'packing' AND "
      "name = 'zero_contact_fraction'), 'done', 'done' FROM scenes s ORDER BY s.scene_id");
  // Headers differ; the rows must not.
  EXPECT_EQ(wide.substr(wide.find('\n')), narrow.substr(narrow.find('\n')));
  // The old spelling answers with the same value as the new one.
  EXPECT_EQ(query_csv(store, "SELECT COUNT(*) FROM results a JOIN results b USING (scene_id, stage) "
                             "WHERE a.stage = 'packing' AND a.name = 'Z_nr' AND b.name = 'z_nr' "
                             "AND a.value = b.value"),
            "COUNT(*)\n6\n");
  // ensemble_stats: the swept column is the point's value.
  EXPECT_EQ(query_csv(store, "SELECT COUNT(*) FROM ensemble_stats WHERE sampling_target_n IS NULL "
                             "OR sampling_target_n != json_extract(point, '$.\"sampling.target_n\"')"),
            "COUNT(*)\n0\n");
}

}  // namespace
}  // namespace ppipe::testing
