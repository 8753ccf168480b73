// The store: whole objects or none, corruption detected, never reused.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "store/atomic_dir.h"
#include "store/content_store.h"
#include "tests/support/temp_dir.h"

namespace ppipe::store {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

const std::string kKey = "0123456789abcdef0123456789abcdef";

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

TEST(ContentStore, PublishedObjectIsValidAndComplete) {
  TempDir dir;
  ContentStore store(dir.path());
  EXPECT_EQ(store.lookup(kKey), LookupResult::Missing);
  const fs::path out = store.prepare_output(kKey);
  write_text(out / "result.json", "{}");
  write_text(out / "data.bin", std::string(1000, 'x'));
  ASSERT_TRUE(store.publish(kKey, "ppipe-key 1\n", "fake", 1));
  EXPECT_EQ(store.lookup(kKey), LookupResult::Valid);
  EXPECT_TRUE(fs::exists(store.object_dir(kKey) / "key.txt"));
  EXPECT_TRUE(fs::exists(store.object_dir(kKey) / "manifest.json"));
  EXPECT_FALSE(fs::exists(store.staging_dir(kKey)));
  EXPECT_EQ(store.list_objects(), std::vector<std::string>{kKey});
}

TEST(ContentStore, SecondPublishOfTheSameKeyKeepsTheFirst) {
  TempDir dir;
  ContentStore store(dir.path());
  write_text(store.prepare_output(kKey) / "v", "first");
  ASSERT_TRUE(store.publish(kKey, "k", "fake", 1));
  write_text(store.prepare_output(kKey) / "v", "second");
  EXPECT_FALSE(store.publish(kKey, "k", "fake", 1));
  EXPECT_EQ(read_file(store.object_dir(kKey) / "v"), "first");
  EXPECT_EQ(store.lookup(kKey), LookupResult::Valid);
}

TEST(ContentStore, KilledWriterLeavesNoPublishedObject) {
  TempDir dir;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ContentStore store(dir.path());
    const fs::path out = store.prepare_output(kKey);
    write_text(out / "result.json", "{}");
    std::ofstream partial(out / "data.bin");
    partial << std::string(100000, 'y');
    partial.flush();
    ::raise(SIGKILL);  // dies in the middle of its work, before publishing
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  ContentStore store(dir.path());
  EXPECT_EQ(store.lookup(kKey), LookupResult::Missing);
  EXPECT_TRUE(store.list_objects().empty());
  // A new attempt starts from an empty output folder.
  EXPECT_TRUE(fs::is_empty(store.prepare_output(kKey)));
}

TEST(ContentStore, FlippedBitIsDetectedAndQuarantined) {
  TempDir dir;
  ContentStore store(dir.path());
  write_text(store.prepare_output(kKey) / "data.bin", std::string(4096, 'a'));
  ASSERT_TRUE(store.publish(kKey, "k", "fake", 1));
  {
    std::fstream file(store.object_dir(kKey) / "data.bin",
                      std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(1234);
    file.put('a' ^ 0x01);  // one bit
  }
  EXPECT_EQ(store.lookup(kKey), LookupResult::Corrupt);
  EXPECT_EQ(store.lookup(kKey), LookupResult::Missing);  // moved aside, not used
  EXPECT_TRUE(fs::exists(dir.path() / "corrupt" / (kKey + ".0") / "data.bin"));
}

TEST(ContentStore, MissingOrTruncatedFilesAreCorruption) {
  TempDir dir;
  ContentStore store(dir.path());
  write_text(store.prepare_output(kKey) / "data.bin", std::string(100, 'a'));
  ASSERT_TRUE(store.publish(kKey, "k", "fake", 1));
  fs::resize_file(store.object_dir(kKey) / "data.bin", 50);
  EXPECT_EQ(store.lookup(kKey), LookupResult::Corrupt);

  write_text(store.prepare_output(kKey) / "data.bin", std::string(100, 'a'));
  ASSERT_TRUE(store.publish(kKey, "k", "fake", 1));
  write_text(store.object_dir(kKey) / "manifest.json", "{not json");
  EXPECT_EQ(store.lookup(kKey), LookupResult::Corrupt);
}

// A published object whose manifest is rewritten by `edit`: the digests of
// the files stay right, only the manifest's own fields change.
void edit_manifest(const ContentStore& store, const std::function<void(nlohmann::json&)>& edit) {
  const fs::path file = store.object_dir(kKey) / "manifest.json";
  nlohmann::json manifest = nlohmann::json::parse(read_file(file));
  edit(manifest);
  write_text(file, manifest.dump(1));
}

void publish_one(ContentStore& store) {
  write_text(store.prepare_output(kKey) / "data.bin", std::string(100, 'a'));
  ASSERT_TRUE(store.publish(kKey, "k", "fake", 1));
}

// Guards the manifest's key and format checks (either dropped, a copied or
// old-format object would be used).
TEST(ContentStore, ManifestOfAnotherKeyOrFormatIsCorruption) {
  TempDir dir;
  ContentStore store(dir.path());
  publish_one(store);
  // Rewriting the manifest unchanged keeps the object valid: the checks
  // below fail on the field, not on the rewrite.
  edit_manifest(store, [](nlohmann::json&) {});
  ASSERT_EQ(store.lookup(kKey), LookupResult::Valid);

  // An object copied under another key's name (the manifest names its own key).
  edit_manifest(store, [](nlohmann::json& m) { m["key"] = "ffffffffffffffffffffffffffffffff"; });
  EXPECT_EQ(store.lookup(kKey), LookupResult::Corrupt);

  publish_one(store);
  edit_manifest(store, [](nlohmann::json& m) { m["format"] = kManifestFormatVersion + 1; });
  EXPECT_EQ(store.lookup(kKey), LookupResult::Corrupt);

  publish_one(store);
  edit_manifest(store, [](nlohmann::json& m) { m.erase("key"); });
  EXPECT_EQ(store.lookup(kKey), LookupResult::Corrupt);
}

// Guards against skipping listed files that cannot be found (a check that
// catches truncated files but lets a missing one through).
TEST(ContentStore, DeletedFileIsCorruption) {
  TempDir dir;
  ContentStore store(dir.path());
  publish_one(store);
  fs::remove(store.object_dir(kKey) / "data.bin");
  EXPECT_EQ(store.lookup(kKey), LookupResult::Corrupt);
  // The key text is listed in the manifest too: losing it is corruption.
  publish_one(store);
  fs::remove(store.object_dir(kKey) / "key.txt");
  EXPECT_EQ(store.lookup(kKey), LookupResult::Corrupt);
}

// An object is what its manifest lists: a file added to it later (an
// editor's backup, a file manager's metadata) is not read by any stage and
// does not make the object corrupt. Decided so; the listed files are still
// checked one by one.
TEST(ContentStore, ExtraFileInAnObjectIsIgnored) {
  TempDir dir;
  ContentStore store(dir.path());
  publish_one(store);
  write_text(store.object_dir(kKey) / "notes.txt", "added by hand");
  EXPECT_EQ(store.lookup(kKey), LookupResult::Valid);
  EXPECT_EQ(read_file(store.object_dir(kKey) / "notes.txt"), "added by hand");
  // ... but not a listed file changed beside it.
  write_text(store.object_dir(kKey) / "data.bin", std::string(100, 'b'));
  EXPECT_EQ(store.lookup(kKey), LookupResult::Corrupt);
}

// Guards against a quarantine that reuses one name (replacing the copy
// kept before) or gives up when the name is taken (leaving the corrupt
// object in place, to be found again).
TEST(ContentStore, SecondQuarantineOfTheSameKeyGetsTheNextNumber) {
  TempDir dir;
  ContentStore store(dir.path());
  for (const char fill : {'1', '2', '3'}) {
    write_text(store.prepare_output(kKey) / "data.bin", std::string(10, fill));
    ASSERT_TRUE(store.publish(kKey, "k", "fake", 1));
    fs::resize_file(store.object_dir(kKey) / "data.bin", 5);
    EXPECT_EQ(store.lookup(kKey), LookupResult::Corrupt);
    EXPECT_EQ(store.lookup(kKey), LookupResult::Missing);
  }
  // Each bad copy kept, none overwritten: .0 from the first, .2 from the third.
  for (int n = 0; n < 3; ++n) {
    const fs::path kept = dir.path() / "corrupt" / (kKey + "." + std::to_string(n)) / "data.bin";
    ASSERT_TRUE(fs::exists(kept)) << n;
    EXPECT_EQ(read_file(kept), std::string(5, static_cast<char>('1' + n))) << n;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "corrupt" / (kKey + ".3")));
}

TEST(ContentStore, RefusesAStoreOfAnotherFormat) {
  TempDir dir;
  write_text(dir.path() / "FORMAT", "ppipe-store 99\n");
  EXPECT_THROW(ContentStore store(dir.path()), std::runtime_error);
}

TEST(AtomicFile, ReplacesWholeOrNotAtAll) {
  TempDir dir;
  const fs::path target = dir / "file.txt";
  write_file_atomic(target, "old");
  write_file_atomic(target, "new content");
  EXPECT_EQ(read_file(target), "new content");
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename(), "file.txt");  // no temporary left behind
  }
}

// What a full disk must leave: the old content, and no temporary file.
void expect_refused_write_keeps_the_old_content(const fs::path& folder) {
  const fs::path target = folder / "file.txt";
  EXPECT_THROW(write_file_atomic(target, std::string(1 << 20, 'z')), std::runtime_error);
  EXPECT_EQ(read_file(target), "old");
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1u);
}

// A full disk. Where a 64 KiB tmpfs can be mounted (a sandbox that allows
// it), the real ENOSPC; everywhere, a write past RLIMIT_FSIZE, which fails
// with EFBIG (SIGXFSZ ignored) in the middle of the temporary file exactly
// as one past a full disk does.
TEST(AtomicFile, FullDiskLeavesTheOldContent) {
  TempDir dir;
  const fs::path mount_point = dir / "small";
  fs::create_directories(mount_point);
  if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=64k") == 0) {
    write_file_atomic(mount_point / "file.txt", "old");
    expect_refused_write_keeps_the_old_content(mount_point);
    ::umount(mount_point.c_str());
  } else {
    std::printf("no tmpfs can be mounted here: the file-size limit only\n");
  }

  const fs::path limited = dir / "limited";
  fs::create_directories(limited);
  write_file_atomic(limited / "file.txt", "old");
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 64 * 1024;
  auto* previous = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  expect_refused_write_keeps_the_old_content(limited);
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
}

// `run --force`: a recomputed object replaces the stored one only when its
// bytes differ, in one swap; equal bytes leave the stored folder as it was.
TEST(ContentStore, RepublishOfEqualBytesChangesNothing) {
  TempDir dir;
  ContentStore store(dir.path());
  write_text(store.prepare_output(kKey) / "v", "same");
  ASSERT_TRUE(store.publish(kKey, "k", "fake", 1));
  struct stat before {};
  ASSERT_EQ(::stat(store.object_dir(kKey).c_str(), &before), 0);
  write_text(store.prepare_output(kKey) / "v", "same");
  EXPECT_EQ(store.republish(kKey, "k", "fake", 1), ContentStore::Republished::Unchanged);
  struct stat after {};
  ASSERT_EQ(::stat(store.object_dir(kKey).c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);  // the very folder that was published first
  EXPECT_FALSE(fs::exists(store.staging_dir(kKey)));
  EXPECT_EQ(store.lookup(kKey), LookupResult::Valid);
}

TEST(ContentStore, RepublishOfOtherBytesReplacesTheObjectWhole) {
  TempDir dir;
  ContentStore store(dir.path());
  const fs::path first = store.prepare_output(kKey);
  write_text(first / "v", "old");
  write_text(first / "only-in-old", "x");
  ASSERT_TRUE(store.publish(kKey, "k", "fake", 1));
  write_text(store.prepare_output(kKey) / "v", "new");
  EXPECT_EQ(store.republish(kKey, "k", "fake", 1), ContentStore::Republished::Replaced);
  EXPECT_EQ(read_file(store.object_dir(kKey) / "v"), "new");
  EXPECT_FALSE(fs::exists(store.object_dir(kKey) / "only-in-old"));  // not a merge
  EXPECT_EQ(store.lookup(kKey), LookupResult::Valid);
  EXPECT_FALSE(fs::exists(store.staging_dir(kKey)));  // the old one is gone with it
  EXPECT_EQ(store.list_objects(), std::vector<std::string>{kKey});
  // A key not yet stored is simply published.
  const std::string other = "fedcba9876543210fedcba9876543210";
  write_text(store.prepare_output(other) / "v", "n");
  EXPECT_EQ(store.republish(other, "k", "fake", 1), ContentStore::Republished::Published);
  EXPECT_EQ(store.lookup(other), LookupResult::Valid);
}

}  // namespace
}  // namespace ppipe::store
