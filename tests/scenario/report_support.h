// Helpers for the tests of `ppipe report`: one small campaign that computes
// every output a figure needs (two components, 30 and 45 particles, three
// replicates, the fast protocol), run once into a folder of the build tree
// and found there, all cached, by every later test (about 25 s the first
// time, under a second after), with its report; and readers for what a
// report writes.
#pragma once

#include <fcntl.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {

inline const std::string kReportFixtureRecipe =
    "campaign: report-fixture\n"
    "seed: 7\n"
    "components:\n"
    "  - {name: API,    density_kg_m3: 1291, mass_fraction: 0.3, mean_um: 16, std_um: 3}\n"
    "  - {name: filler, density_kg_m3: 1539, mass_fraction: 0.7, mean_um: 30, std_um: 4}\n"
    "sampling: {target_n: 40, tolerance: 1.0e-2}\n"
    "compression: {protocol: fast, max_steps: 1000000}\n"
    "adhesion: {protocol: fast}\n"
    "master_curve: {bins: 5}\n"
    "lmpm: {bins: 5}\n"
    "variability: {resamplings: 50, realisations: 50}\n"
    "sweep:\n"
    "  replicates: 3\n"
    "  grid:\n"
    "    sampling.target_n: [30, 45]\n"
    "outputs: [sample, place, compress, adhere, tessellation, packing, coordination,\n"
    "          master_curve, uniformity, local_packing, lmpm, ensemble, variability, lmpm_fit]\n";

struct ReportFixture {
  std::filesystem::path recipe;
  std::filesystem::path store;   // the recipe's .ppipe/
  std::filesystem::path report;  // `ppipe report recipe --scene 1 -o report`
};

// The fixture campaign, run (or found cached), and its report, written
// again whenever the ppipe binary is newer than it. Under an exclusive
// lock, so that tests run in parallel (ctest -j) share one campaign and one
// report instead of racing to write them.
inline ReportFixture report_fixture() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(PPIPE_TEST_FIXTURE_DIR) / "report";
  fs::create_directories(dir);
  const int lock = ::open((dir / "lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock < 0 || ::flock(lock, LOCK_EX) != 0) throw std::runtime_error("cannot lock " + dir.string());
  struct Unlock {
    int fd;
    ~Unlock() { ::close(fd); }
  } unlock{lock};
  ReportFixture fixture{dir / "recipe.yaml", dir / ".ppipe", dir / "out"};
  std::ifstream current(fixture.recipe);
  const std::string text((std::istreambuf_iterator<char>(current)), std::istreambuf_iterator<char>());
  if (text != kReportFixtureRecipe) {
    std::ofstream(fixture.recipe) << kReportFixtureRecipe;
    fs::remove_all(fixture.report);
  }
  const auto run = ppipe({"run", fixture.recipe.string(), "-q"});
  if (run.exit_code != 0) {
    throw std::runtime_error("the report fixture campaign failed: " + run.out + run.err);
  }
  const fs::path page = fixture.report / "index.html";
  if (!fs::exists(page) || fs::last_write_time(page) < fs::last_write_time(kPpipe)) {
    fs::remove_all(fixture.report);
    const auto report = ppipe({"report", fixture.recipe.string(), "--scene", "1", "-o", fixture.report.string()});
    if (report.exit_code != 0) {
      fs::remove_all(fixture.report);
      throw std::runtime_error("ppipe report failed on the fixture: " + report.out + report.err);
    }
  }
  return fixture;
}

inline std::string read_file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Width and height of a PNG from its IHDR chunk (bytes 16-23, big-endian);
// {0, 0} if the file is not a PNG.
inline std::pair<std::uint32_t, std::uint32_t> png_size(const std::filesystem::path& file) {
  const std::string bytes = read_file_text(file);
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return {0, 0};
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

// A parsed SVG: its size attributes and the text of every <text> element
// (the tspans of one element joined). `parsed` is false if libxml2 refused it.
struct SvgContent {
  bool parsed = false;
  std::string width, height;
  std::vector<std::string> texts;
  bool has_text(const std::string& part) const {
    for (const auto& t : texts) {
      if (t.find(part) != std::string::npos) return true;
    }
    return false;
  }
};

inline void collect_svg_texts(xmlNode* node, SvgContent& svg) {
  for (xmlNode* n = node; n; n = n->next) {
    if (n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, BAD_CAST "text") == 0) {
      xmlChar* content = xmlNodeGetContent(n);
      svg.texts.emplace_back(content ? reinterpret_cast<const char*>(content) : "");
      xmlFree(content);
      continue;
    }
    collect_svg_texts(n->children, svg);
  }
}

inline SvgContent read_svg(const std::filesystem::path& file) {
  SvgContent svg;
  xmlDoc* doc = xmlReadFile(file.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (!doc) return svg;
  xmlNode* root = xmlDocGetRootElement(doc);
  if (root && xmlStrcmp(root->name, BAD_CAST "svg") == 0) {
    svg.parsed = true;
    for (const char* attribute : {"width", "height"}) {
      xmlChar* value = xmlGetProp(root, BAD_CAST attribute);
      (std::string(attribute) == "width" ? svg.width : svg.height) =
          value ? reinterpret_cast<const char*>(value) : "";
      xmlFree(value);
    }
    collect_svg_texts(root, svg);
  }
  xmlFreeDoc(doc);
  return svg;
}

// The figures index.html shows: name -> {width, height} of its <img>.
inline std::map<std::string, std::pair<int, int>> page_images(const std::string& html) {
  std::map<std::string, std::pair<int, int>> images;
  const std::regex img(R"re(<img src="([^"]+)\.png" width="(\d+)" height="(\d+)")re");
  for (std::sregex_iterator it(html.begin(), html.end(), img), end; it != end; ++it) {
    images[(*it)[1]] = {std::stoi((*it)[2]), std::stoi((*it)[3])};
  }
  return images;
}

// `ppipe query --csv SQL` on the store.
inline std::string query_csv(const std::filesystem::path& store, const std::string& sql) {
  const auto result = ppipe({"query", "--store", store.string(), "--csv", sql});
  return result.exit_code == 0 ? result.out : "query failed: " + result.err;
}

}  // namespace ppipe::testing
