// `ppipe export -o TARGET` for every kind of target: a regular file is
// replaced whole; a FIFO, a device and a link are written in place and stay
// what they are; a folder and the store itself are refused.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <thread>

#include "tests/scenario/scenario_support.h"
#include "tests/support/skip_policy.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class ExportTarget : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto recipe = write_recipe(dir_, small_recipe(1, 100));
    ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
    const auto reference = ppipe({"export", "1", "--stage", "place", "--store", store().string()});
    ASSERT_EQ(reference.exit_code, 0) << reference.err;
    expected_ = reference.out;
    ASSERT_NE(expected_.find("100 atoms"), std::string::npos) << expected_;
  }
  fs::path store() const { return dir_ / ".ppipe"; }
  ProcessResult export_to(const std::string& target) {
    return ppipe({"export", "1", "--stage", "place", "--store", store().string(), "-o", target});
  }

  TempDir dir_;
  std::string expected_;
};

TEST_F(ExportTarget, DashIsStandardOutput) {
  const auto result = export_to("-");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, expected_);
  EXPECT_FALSE(fs::exists(dir_ / "-"));
}

TEST_F(ExportTarget, RegularFileIsReplacedWhole) {
  const fs::path file = dir_ / "scene.data";
  std::ofstream(file) << "old content that is longer than nothing\n";
  const auto result = export_to(file.string());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(text_of(file), expected_);
}

TEST_F(ExportTarget, FifoIsWrittenAndStaysAFifo) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // The reader opens first (non-blocking) and reads until the writer has
  // written and closed; it gives up after 60 s, so a broken export fails
  // the test instead of hanging it.
  std::string received;
  std::thread reader([&] {
    const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    if (fd < 0) return;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    char block[4096];
    while (std::chrono::steady_clock::now() < deadline) {
      const ssize_t got = ::read(fd, block, sizeof block);
      if (got > 0) {
        received.append(block, static_cast<std::size_t>(got));
      } else if (got == 0 && !received.empty()) {
        break;  // the writer closed after writing
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    ::close(fd);
  });
  const auto result = export_to(fifo.string());
  reader.join();
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
  EXPECT_EQ(received, expected_);
}

TEST_F(ExportTarget, DevStdoutIsStandardOutput) {
  const auto result = export_to("/dev/stdout");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, expected_);
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
}

TEST_F(ExportTarget, LinkIsWrittenThroughAndStaysALink) {
  const fs::path real = dir_ / "real.data";
  std::ofstream(real) << "old\n";
  const fs::path link = dir_ / "link.data";
  fs::create_symlink(real, link);
  const auto result = export_to(link.string());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(text_of(real), expected_);
}

TEST_F(ExportTarget, DanglingLinkIsRefused) {
  const fs::path link = dir_ / "dangling.data";
  fs::create_symlink(dir_ / "nowhere", link);
  const auto result = export_to(link.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("symbolic link to nothing"), std::string::npos) << result.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_FALSE(fs::exists(dir_ / "nowhere"));
}

// Device nodes of our own (mknod needs root), so that a broken export
// replaces a node in the test's folder, never one in /dev.
TEST_F(ExportTarget, CharacterDevicesAreWrittenAndStayDevices) {
  if (::geteuid() != 0) PPIPE_SKIP_OR_FAIL("mknod needs root");
  const fs::path null_device = dir_ / "null";
  const fs::path full_device = dir_ / "full";
  ASSERT_EQ(::mknod(null_device.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
  ASSERT_EQ(::mknod(full_device.c_str(), S_IFCHR | 0666, makedev(1, 7)), 0);
  const auto to_null = export_to(null_device.string());
  EXPECT_EQ(to_null.exit_code, 0) << to_null.err;
  EXPECT_EQ(fs::status(null_device).type(), fs::file_type::character);
  const auto to_full = export_to(full_device.string());
  EXPECT_EQ(to_full.exit_code, 3);
  EXPECT_NE(to_full.err.find(full_device.string()), std::string::npos) << to_full.err;
  EXPECT_NE(to_full.err.find("No space left on device"), std::string::npos) << to_full.err;
  EXPECT_EQ(fs::status(full_device).type(), fs::file_type::character);
}

TEST_F(ExportTarget, FolderIsRefused) {
  fs::create_directories(dir_ / "folder");
  const auto result = export_to((dir_ / "folder").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("is a folder"), std::string::npos) << result.err;
  EXPECT_TRUE(fs::is_empty(dir_ / "folder"));
}

TEST_F(ExportTarget, InsideTheStoreIsRefused) {
  for (const fs::path target : {store() / "scene.data", store() / "logs" / "scene.data",
                                store() / "logs" / ".." / "FORMAT"}) {
    const std::string format_before = text_of(store() / "FORMAT");
    const auto result = export_to(target.string());
    EXPECT_EQ(result.exit_code, 2) << target;
    EXPECT_NE(result.err.find("is inside the store"), std::string::npos) << result.err;
    EXPECT_EQ(text_of(store() / "FORMAT"), format_before);
  }
  EXPECT_FALSE(fs::exists(store() / "scene.data"));
  EXPECT_FALSE(fs::exists(store() / "logs" / "scene.data"));
}

// A relative -o and --store name files in the folder ppipe was started in.
TEST_F(ExportTarget, RelativePathsAreFromTheCurrentFolder) {
  const auto result = run_process(
      {kPpipe, "export", "1", "--stage", "place", "--store", ".ppipe", "-o", "rel.data"}, dir_.path());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(text_of(dir_ / "rel.data"), expected_);
}

}  // namespace
}  // namespace ppipe::testing
