// The content-addressed store: one immutable folder per stage result, named
// by the result's key.
//
// Layout below the store root (format 1, in the file FORMAT):
//   objects/<first two hex digits>/<key>/   published results; never modified
//       key.txt        the text that was hashed into the key (for `explain`)
//       manifest.json  size and digest of every other file (for verification)
//       result.json    the scalars the stage reported
//       *.h5           the stage's arrays
//   staging/<key>/out/          where a stage writes; renamed into objects/
//   staging/<key>/checkpoints/  restart files that survive an interrupted run
//   locks/<key>.lock            held while one process computes <key>
//   locks/store.lock            held shared by every `ppipe run` for its whole
//                               life, exclusively by `ppipe gc`
//   corrupt/<key>.<n>/          objects that failed verification, kept for a look
//   trash/                      objects being removed by `ppipe gc`
//   campaigns/<name>.json       the scenes of each campaign (to rebuild the database)
//   logs/                       run logs
//   bin/ppipe-lammps-<digest>   the LAMMPS driver a `ppipe run` used, copied once
//                               (lammps_stage_runner.h); `gc` leaves bin/ alone
//   results.sqlite              the database, an index of all the above
// The two-digit fan-out keeps folders small (256 of them) for stores with
// hundreds of thousands of objects.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ppipe::store {

inline constexpr int kStoreFormatVersion = 1;
inline constexpr int kManifestFormatVersion = 1;

enum class LookupResult { Missing, Valid, Corrupt };

class ContentStore {
 public:
  // Opens (and creates, if absent) the store at `root`. Throws if the folder
  // holds a store of another format.
  explicit ContentStore(std::filesystem::path root);

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path object_dir(const std::string& key) const;
  // The same, for a store that is only read (constructing one creates it).
  static std::filesystem::path object_dir(const std::filesystem::path& root,
                                          const std::string& key);
  std::filesystem::path staging_dir(const std::string& key) const;
  std::filesystem::path lock_file(const std::string& key) const;
  std::filesystem::path store_lock_file() const { return store_lock_file(root_); }
  static std::filesystem::path store_lock_file(const std::filesystem::path& root) {
    return root / "locks" / "store.lock";
  }
  std::filesystem::path database_path() const { return root_ / "results.sqlite"; }
  std::filesystem::path campaigns_dir() const { return root_ / "campaigns"; }
  std::filesystem::path logs_dir() const { return root_ / "logs"; }

  // Whether a valid object exists for `key`. A corrupt object (missing file,
  // wrong size or digest, unreadable manifest) is moved to corrupt/ and
  // reported as Corrupt: the caller recomputes it, it is never used.
  LookupResult lookup(const std::string& key);

  // An empty staging/<key>/out/ for a new attempt. Checkpoints in
  // staging/<key>/checkpoints/ are kept.
  std::filesystem::path prepare_output(const std::string& key);
  std::filesystem::path checkpoint_dir(const std::string& key) const;

  // Seals staging/<key>/out (writes key.txt and manifest.json, flushes
  // everything) and renames it to objects/. Returns false if the object
  // was already there (published by a concurrent run); the staging output
  // is then discarded.
  bool publish(const std::string& key, const std::string& key_text, const std::string& stage,
               int stage_version);

  // For a forced recomputation (`ppipe run --force`) of an object the
  // store may already hold: seals staging/<key>/out as publish does, and
  // then, if its files equal the published object's (same names, sizes and
  // digests), discards it and changes nothing (Unchanged); otherwise swaps
  // it with the published object in one rename and removes the old one
  // (Replaced). A missing object is published as by publish (Published).
  // The only exception to "published objects are never modified", and the
  // swap is atomic: the object is always the old one or the new one whole.
  enum class Republished { Published, Unchanged, Replaced };
  Republished republish(const std::string& key, const std::string& key_text,
                        const std::string& stage, int stage_version);

  // Removes staging/<key> entirely (after a successful publish).
  void discard_staging(const std::string& key);

  std::vector<std::string> list_objects() const;
  std::vector<std::string> list_staging() const;
  void remove_object(const std::string& key);

 private:
  std::filesystem::path root_;
};

// Whether the store at `root` holds a valid object for `key`, without
// changing anything (no quarantine, no folder created): for a dry run.
bool holds_valid_object(const std::filesystem::path& root, const std::string& key);

// Whether `text` looks like a key (32 lowercase hex digits).
bool is_key(const std::string& text);

}  // namespace ppipe::store
