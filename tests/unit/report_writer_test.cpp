// The report's writer with a fake plotting program (no gnuplot started):
// what it writes for a drawn and for a not-computed figure, the script it
// hands over, and the page. And the real program's failure paths.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pipeline/report/html_page.h"
#include "pipeline/report/plot_program.h"
#include "pipeline/report/report_writer.h"
#include "tests/support/temp_dir.h"

namespace ppipe::report {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class RecordingProgram final : public PlotProgram {
 public:
  void run(const fs::path& script, const fs::path& working_dir) override {
    scripts.push_back(script);
    folders.push_back(working_dir);
  }
  std::vector<fs::path> scripts, folders;
};

Figure drawn_figure() {
  Figure f;
  f.name = "scene-1-example";
  f.group = "Scene 1: phi0=0.05, rep 1";
  f.title = "An <example> & a test";
  f.thesis_figures = "Fig. 4.8";
  f.description = "Drawn.";
  f.shows = "scene 1 (phi0=0.05, rep 1)";
  f.sql = "SELECT a, b FROM t WHERE x < 1";
  f.data.columns = {"a", "b"};
  f.data.rows = {{std::int64_t{1}, 0.5}, {std::int64_t{2}, nullptr}};
  f.plot = "plot DATA using 1:2 with lines";
  f.width_px = 640;
  f.height_px = 480;
  return f;
}

TEST(ReportWriter, WritesDataScriptAndPageAndRunsTheProgramOncePerDrawnFigure) {
  testing::TempDir dir;
  RecordingProgram program;
  const std::vector<Figure> figures = {
      drawn_figure(), not_computed("scene-1-missing", "Scene 1: phi0=0.05, rep 1", "Missing one",
                                   "Fig. 4.16", "uniformity")};
  const auto summary = write_report(figures, 3, "ppipe report: campaign c", "2 scenes.", dir / "out", program);
  EXPECT_EQ(summary.drawn, 1u);
  EXPECT_EQ(summary.not_computed, 1u);
  ASSERT_EQ(program.scripts.size(), 1u);
  EXPECT_EQ(program.scripts[0], dir / "out" / "scene-1-example.gp");
  EXPECT_EQ(program.folders[0], dir / "out");
  EXPECT_EQ(read(dir / "out" / "scene-1-example.csv"), "a,b\n1,0.5\n2,\n");
  EXPECT_FALSE(fs::exists(dir / "out" / "scene-1-missing.csv"));
  EXPECT_FALSE(fs::exists(dir / "out" / "scene-1-missing.gp"));

  const std::string script = read(dir / "out" / "scene-1-example.gp");
  EXPECT_NE(script.find("set terminal pngcairo size 640,480"), std::string::npos);
  EXPECT_NE(script.find("set terminal svg size 640,480"), std::string::npos);
  EXPECT_NE(script.find("set output 'scene-1-example.png'"), std::string::npos);
  EXPECT_NE(script.find("set output 'scene-1-example.svg'"), std::string::npos);
  EXPECT_NE(script.find("DATA = 'scene-1-example.csv'"), std::string::npos);
  EXPECT_NE(script.find("set linetype 3 lc rgb"), std::string::npos);  // three components

  const std::string page = read(dir / "out" / "index.html");
  EXPECT_NE(page.find("<img src=\"scene-1-example.png\" width=\"640\" height=\"480\""), std::string::npos);
  EXPECT_NE(page.find("An &lt;example&gt; &amp; a test"), std::string::npos);
  EXPECT_NE(page.find("SELECT a, b FROM t WHERE x &lt; 1"), std::string::npos);
  EXPECT_NE(page.find("Missing one (thesis Fig. 4.16): not computed: add uniformity to outputs"),
            std::string::npos);
  EXPECT_EQ(page.find("scene-1-missing.png"), std::string::npos);
}

TEST(ReportWriter, CsvIsWhatPpipeQueryPrints) {
  Table table;
  table.columns = {"name", "value"};
  table.rows = {{std::string("a,b"), 1.25}, {std::string("say \"x\""), std::int64_t{3}}};
  EXPECT_EQ(csv_text(table), "name,value\n\"a,b\",1.25\n\"say \"\"x\"\"\",3\n");
}

TEST(GnuplotProgram, AMissingProgramNamesTheInstallScript) {
  testing::TempDir dir;
  std::ofstream(dir / "f.gp") << "print 1\n";
  GnuplotProgram program("ppipe-no-such-gnuplot");
  try {
    program.run(dir / "f.gp", dir.path());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("tools/install-deps.sh"), std::string::npos) << e.what();
  }
}

TEST(GnuplotProgram, AWarningIsAFailureWithGnuplotsMessage) {
  testing::TempDir dir;
  std::ofstream(dir / "empty.csv") << "x,y\n";
  std::ofstream(dir / "f.gp") << "set terminal svg\nset output 'f.svg'\nplot 'empty.csv' using 1:2\n";
  GnuplotProgram program;
  try {
    program.run(dir / "f.gp", dir.path());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("f.gp"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "f.gp.log"));  // its messages are in the error, not left behind
}

}  // namespace
}  // namespace ppipe::report
