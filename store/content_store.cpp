#include "store/content_store.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

#include "store/atomic_dir.h"
#include "store/digest.h"
#include "store/exclusive_file.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace ppipe::store {
namespace {

constexpr const char* kManifestName = "manifest.json";
constexpr const char* kKeyTextName = "key.txt";

json describe_files(const fs::path& dir) {
  json files = json::object();
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string relative = fs::relative(entry.path(), dir).generic_string();
    if (relative == kManifestName) continue;
    files[relative] = {{"size", entry.file_size()}, {"xxh128", file_digest_hex(entry.path())}};
  }
  return files;
}

bool verify_object(const fs::path& dir, const std::string& key) {
  try {
    const json manifest = json::parse(read_file(dir / kManifestName));
    if (manifest.at("format").get<int>() != kManifestFormatVersion) return false;
    if (manifest.at("key").get<std::string>() != key) return false;
    for (const auto& [name, entry] : manifest.at("files").items()) {
      const fs::path file = dir / name;
      std::error_code ec;
      const auto size = fs::file_size(file, ec);
      if (ec || size != entry.at("size").get<std::uintmax_t>()) return false;
      if (file_digest_hex(file) != entry.at("xxh128").get<std::string>()) return false;
    }
    return true;
  } catch (const std::exception&) {
    return false;  // unreadable or malformed manifest: a corrupt object, not a crash
  }
}

fs::path object_dir_in(const fs::path& root, const std::string& key) {
  return root / "objects" / key.substr(0, 2) / key;
}

}  // namespace

bool is_key(const std::string& text) {
  if (text.size() != 32) return false;
  for (char c : text) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

ContentStore::ContentStore(fs::path root) : root_(std::move(root)) {
  fs::create_directories(root_);
  const fs::path format_file = root_ / "FORMAT";
  const std::string expected = "ppipe-store " + std::to_string(kStoreFormatVersion) + "\n";
  if (fs::exists(format_file)) {
    if (read_file(format_file) != expected) {
      throw std::runtime_error(root_.string() + " holds a store of another format (" +
                               format_file.string() + "); use another --store");
    }
  } else {
    write_file_atomic(format_file, expected);
  }
  for (const char* sub : {"objects", "staging", "locks", "corrupt", "trash", "campaigns", "logs"}) {
    fs::create_directories(root_ / sub);
  }
}

fs::path ContentStore::object_dir(const fs::path& root, const std::string& key) {
  return object_dir_in(root, key);
}

fs::path ContentStore::object_dir(const std::string& key) const {
  return object_dir_in(root_, key);
}

bool holds_valid_object(const fs::path& root, const std::string& key) {
  const fs::path dir = object_dir_in(root, key);
  std::error_code ec;
  return fs::is_directory(dir, ec) && verify_object(dir, key);
}

fs::path ContentStore::staging_dir(const std::string& key) const {
  return root_ / "staging" / key;
}

fs::path ContentStore::checkpoint_dir(const std::string& key) const {
  return staging_dir(key) / "checkpoints";
}

fs::path ContentStore::lock_file(const std::string& key) const {
  return root_ / "locks" / (key + ".lock");
}

LookupResult ContentStore::lookup(const std::string& key) {
  const fs::path dir = object_dir(key);
  if (!fs::exists(dir)) return LookupResult::Missing;
  if (verify_object(dir, key)) return LookupResult::Valid;
  // Quarantine rather than delete: someone may want to see what went wrong.
  for (int n = 0;; ++n) {
    const fs::path target = root_ / "corrupt" / (key + "." + std::to_string(n));
    if (!fs::exists(target)) {
      if (rename_no_replace(dir, target)) break;
    }
  }
  return LookupResult::Corrupt;
}

fs::path ContentStore::prepare_output(const std::string& key) {
  // Every level is a real folder: a symbolic link planted as staging/<key>
  // (or below it) would make the stage, its job file and its checkpoints
  // write wherever the link points.
  make_real_directory(root_ / "staging");
  make_real_directory(staging_dir(key));
  const fs::path out = staging_dir(key) / "out";
  fs::remove_all(out);  // a previous attempt's partial output is never reused; a link goes, not its target
  make_real_directory(out);
  make_real_directory(checkpoint_dir(key));
  return out;
}

namespace {

// Writes key.txt and manifest.json into a finished output folder and
// flushes it; returns the manifest's file list.
json seal_output(const fs::path& out, const std::string& key, const std::string& key_text,
                 const std::string& stage, int stage_version) {
  write_file_atomic(out / kKeyTextName, key_text);
  const json manifest = {{"format", kManifestFormatVersion},
                         {"key", key},
                         {"stage", stage},
                         {"stage_version", stage_version},
                         {"files", describe_files(out)}};
  write_file_atomic(out / kManifestName, manifest.dump(1));
  sync_tree(out);
  return manifest.at("files");
}

}  // namespace

ContentStore::Republished ContentStore::republish(const std::string& key,
                                                  const std::string& key_text,
                                                  const std::string& stage, int stage_version) {
  const fs::path target = object_dir(key);
  if (!fs::exists(target)) {
    return publish(key, key_text, stage, stage_version) ? Republished::Published
                                                        : Republished::Unchanged;
  }
  const fs::path out = staging_dir(key) / "out";
  const json files = seal_output(out, key, key_text, stage, stage_version);
  bool same = false;
  try {
    same = json::parse(read_file(target / kManifestName)).at("files") == files;
  } catch (const std::exception&) {
    same = false;  // an unreadable manifest: the new object replaces it
  }
  if (same) {
    discard_staging(key);
    return Republished::Unchanged;
  }
  exchange_directories(out, target);  // out now holds the old object
  discard_staging(key);
  return Republished::Replaced;
}

bool ContentStore::publish(const std::string& key, const std::string& key_text,
                           const std::string& stage, int stage_version) {
  const fs::path out = staging_dir(key) / "out";
  seal_output(out, key, key_text, stage, stage_version);
  const fs::path target = object_dir(key);
  fs::create_directories(target.parent_path());
  const bool published = rename_no_replace(out, target);
  discard_staging(key);
  return published;
}

void ContentStore::discard_staging(const std::string& key) {
  std::error_code ec;
  fs::remove_all(staging_dir(key), ec);
}

std::vector<std::string> ContentStore::list_objects() const {
  std::vector<std::string> keys;
  for (const auto& fan : fs::directory_iterator(root_ / "objects")) {
    if (!fan.is_directory()) continue;
    for (const auto& object : fs::directory_iterator(fan.path())) {
      const std::string name = object.path().filename().string();
      if (is_key(name)) keys.push_back(name);
    }
  }
  return keys;
}

std::vector<std::string> ContentStore::list_staging() const {
  std::vector<std::string> keys;
  for (const auto& entry : fs::directory_iterator(root_ / "staging")) {
    const std::string name = entry.path().filename().string();
    if (is_key(name)) keys.push_back(name);
  }
  return keys;
}

void ContentStore::remove_object(const std::string& key) {
  // Rename first, then delete: a reader never sees a half-deleted object
  // that still has its published name.
  const fs::path dir = object_dir(key);
  const fs::path doomed = root_ / "trash" / key;
  fs::remove_all(doomed);
  if (rename_no_replace(dir, doomed)) fs::remove_all(doomed);
}

}  // namespace ppipe::store
