// Files the store creates are never written through a symbolic link planted
// where they are about to be created: temporary files, staging folders, the
// pinned LAMMPS driver's temporary copy.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "stages/lammps/pinned_driver.h"
#include "store/atomic_dir.h"
#include "store/content_store.h"
#include "store/digest.h"
#include "store/exclusive_file.h"
#include "tests/support/temp_dir.h"

namespace ppipe::store {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const std::string kKey = "00112233445566778899aabbccddeeff";
const std::string kVictimText = "precious\n";

std::string text_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

fs::path make_victim(const TempDir& dir) {
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << kVictimText;
  return victim;
}

// The names the temporary files used to have, <target>.tmp.<pid>.<n>, all
// planted as links to the victim.
TEST(LinkSafety, AtomicWriteNeverWritesThroughAPlantedTemporaryName) {
  TempDir dir;
  const fs::path victim = make_victim(dir);
  const fs::path target = dir / "export.data";
  for (int n = 0; n < 1000; ++n) {
    fs::create_symlink(victim,
                       target.string() + ".tmp." + std::to_string(::getpid()) + "." +
                           std::to_string(n));
  }
  write_file_atomic(target, "first\n");
  write_file_atomic(target, "second\n");
  EXPECT_EQ(text_of(victim), kVictimText);
  EXPECT_EQ(text_of(target), "second\n");
  EXPECT_FALSE(fs::is_symlink(target));
}

TEST(LinkSafety, NewFileIsNeverCreatedThroughALink) {
  TempDir dir;
  const fs::path victim = make_victim(dir);
  fs::create_symlink(victim, dir / "new.txt");
  EXPECT_THROW(create_new_file(dir / "new.txt"), std::runtime_error);
  fs::create_symlink(dir / "nowhere", dir / "dangling.txt");
  EXPECT_THROW(create_new_file(dir / "dangling.txt"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "nowhere"));
  EXPECT_EQ(text_of(victim), kVictimText);
}

TEST(LinkSafety, AppendRefusesALink) {
  TempDir dir;
  const fs::path victim = make_victim(dir);
  fs::create_symlink(victim, dir / "ppipe.log");
  try {
    open_for_append(dir / "ppipe.log");
    FAIL() << "a link was opened for appending";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("symbolic link"), std::string::npos) << e.what();
  }
  EXPECT_EQ(text_of(victim), kVictimText);
}

// staging/<key> as a link to a folder of the victim's: preparing the output
// would empty victim/out and put the job's files there.
TEST(LinkSafety, StagingFolderThatIsALinkIsRefused) {
  TempDir dir;
  ContentStore store(dir / "store");
  const fs::path elsewhere = dir / "elsewhere";
  fs::create_directories(elsewhere / "out");
  std::ofstream(elsewhere / "out" / "keep.txt") << kVictimText;
  fs::create_directory_symlink(elsewhere, store.staging_dir(kKey));
  try {
    store.prepare_output(kKey);
    FAIL() << "a linked staging folder was used";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(store.staging_dir(kKey).string()), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("symbolic link"), std::string::npos) << e.what();
  }
  EXPECT_EQ(text_of(elsewhere / "out" / "keep.txt"), kVictimText);
  EXPECT_EQ(std::distance(fs::directory_iterator(elsewhere), fs::directory_iterator()), 1);
}

TEST(LinkSafety, CheckpointFolderThatIsALinkIsRefused) {
  TempDir dir;
  ContentStore store(dir / "store");
  fs::create_directories(dir / "elsewhere");
  fs::create_directories(store.staging_dir(kKey));
  fs::create_directory_symlink(dir / "elsewhere", store.checkpoint_dir(kKey));
  EXPECT_THROW(store.prepare_output(kKey), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir / "elsewhere"));
}

// The pinned driver's temporary copy used to be bin/.ppipe-lammps.<pid>.tmp,
// copied onto with overwrite_existing, which follows a link.
TEST(LinkSafety, PinningTheDriverNeverWritesThroughAPlantedTemporary) {
  TempDir dir;
  const fs::path victim = make_victim(dir);
  const fs::path driver = dir / "ppipe-lammps";
  const std::string program = "#!/bin/sh\necho driver\n";
  std::ofstream(driver) << program;
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  fs::create_symlink(victim, bin / (".ppipe-lammps." + std::to_string(::getpid()) + ".tmp"));
  const fs::path copy = lammps::pin_driver_copy(driver, bin);
  EXPECT_EQ(text_of(victim), kVictimText);
  EXPECT_EQ(copy, bin / ("ppipe-lammps-" + digest_hex(program).substr(0, 16)));
  EXPECT_EQ(text_of(copy), program);
  EXPECT_EQ(::access(copy.c_str(), X_OK), 0);
}

// A copy whose content does not match its name, or a link in its place, is
// replaced by a good copy; the link's target is left alone.
TEST(LinkSafety, PinningReplacesACopyThatDoesNotMatchItsName) {
  TempDir dir;
  const fs::path victim = make_victim(dir);
  const fs::path driver = dir / "ppipe-lammps";
  const std::string program = "#!/bin/sh\necho driver\n";
  std::ofstream(driver) << program;
  const fs::path bin = dir / "bin";
  const fs::path copy = lammps::pin_driver_copy(driver, bin);
  fs::remove(copy);
  std::ofstream(copy) << "#!/bin/sh\necho impostor\n";
  EXPECT_EQ(lammps::pin_driver_copy(driver, bin), copy);
  EXPECT_EQ(text_of(copy), program);
  fs::remove(copy);
  fs::create_symlink(victim, copy);
  EXPECT_EQ(lammps::pin_driver_copy(driver, bin), copy);
  EXPECT_FALSE(fs::is_symlink(copy));
  EXPECT_EQ(text_of(copy), program);
  EXPECT_EQ(text_of(victim), kVictimText);
}

}  // namespace
}  // namespace ppipe::store
