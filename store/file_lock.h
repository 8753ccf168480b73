// An advisory lock on a file (flock), exclusive or shared. The kernel drops the lock
// when its holder dies, so a killed run never leaves a stale lock behind,
// and no lock file ever needs cleaning up by hand.
#pragma once

#include <filesystem>

namespace ppipe::store {

class FileLock {
 public:
  FileLock() = default;
  ~FileLock();
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  // Takes the lock if nobody holds it; returns an unlocked FileLock otherwise.
  static FileLock try_acquire(const std::filesystem::path& lock_file);
  // Waits until the lock is free, then takes it.
  static FileLock acquire(const std::filesystem::path& lock_file);
  // Waits until nobody holds the lock exclusively, then takes it shared:
  // any number of shared holders at once, none while it is held exclusively.
  static FileLock acquire_shared(const std::filesystem::path& lock_file);

  bool locked() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  void release();

 private:
  explicit FileLock(int fd) : fd_(fd) {}
  static FileLock wait_for(const std::filesystem::path& lock_file, int operation);
  int fd_ = -1;
};

}  // namespace ppipe::store
