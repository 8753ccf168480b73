// The report's page in a real browser: headless Chromium (Debian package
// chromium, installed by tools/install-deps.sh) loads index.html from the
// file system, offline, and a small script added to a copy of the page
// writes into the DOM how many images loaded (naturalWidth > 0) and which
// did not; --dump-dom prints that DOM. A screenshot of the page is saved
// as report_browser_screenshot.png in the test's working folder.
#include <gtest/gtest.h>

#include <regex>

#include "tests/scenario/report_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

std::string chromium_binary() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(candidate)) return candidate;
  }
  return "";
}

// Runs as root in CI containers: Chromium's sandbox needs user namespaces
// there, so it is off; the page is local and trusted.
std::vector<std::string> chromium_args(const std::string& binary, const fs::path& profile) {
  return {binary, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
          "--user-data-dir=" + profile.string(), "--virtual-time-budget=10000",
          // Offline: any request that leaves the machine fails.
          "--host-resolver-rules=MAP * ~NOTFOUND"};
}

constexpr const char* kImageCheck = R"(<script>
window.addEventListener('load', function () {
  var images = document.images, loaded = 0, broken = [];
  for (var i = 0; i < images.length; ++i) {
    if (images[i].complete && images[i].naturalWidth > 0) loaded++;
    else broken.push(images[i].getAttribute('src'));
  }
  var mark = document.createElement('div');
  mark.id = 'image-check';
  mark.textContent = 'images=' + images.length + ' loaded=' + loaded + ' broken=' + broken.join(' ');
  document.body.appendChild(mark);
});
</script>
)";

TEST(ReportBrowser, EveryImageLoadsInHeadlessChromium) {
  const std::string chromium = chromium_binary();
  ASSERT_FALSE(chromium.empty())
      << "chromium is not installed: run tools/install-deps.sh (Debian package chromium)";
  TempDir dir;
  fs::copy(report_fixture().report, dir / "report", fs::copy_options::recursive);

  // A copy of the page with the check, beside it, so that the images'
  // relative paths stay the same; the report itself has no script.
  std::string html = read_file_text(dir / "report" / "index.html");
  html.replace(html.rfind("</body>"), 7, std::string(kImageCheck) + "</body>");
  const fs::path checked = dir / "report" / "image-check.html";
  std::ofstream(checked) << html;

  auto args = chromium_args(chromium, dir / "profile");
  args.push_back("--dump-dom");
  args.push_back("file://" + checked.string());
  const auto dom = run_process(args);
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(dom.out, match, std::regex(R"(images=(\d+) loaded=(\d+) broken=([^<]*))")))
      << dom.out.substr(0, 2000);
  const int images = std::stoi(match[1]);
  EXPECT_GE(images, 15);
  EXPECT_EQ(std::stoi(match[2]), images);
  EXPECT_EQ(match[3].str(), "");

  auto shot = chromium_args(chromium, dir / "profile");
  const fs::path screenshot = fs::absolute("report_browser_screenshot.png");
  shot.push_back("--screenshot=" + screenshot.string());
  shot.push_back("--window-size=1100,2400");
  shot.push_back("file://" + (dir / "report" / "index.html").string());
  const auto taken = run_process(shot);
  ASSERT_EQ(taken.exit_code, 0) << taken.err;
  EXPECT_EQ(png_size(screenshot).first, 1100u);
}

}  // namespace
}  // namespace ppipe::testing
