#include "store/file_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace ppipe::store {
namespace {

int open_lock_file(const std::filesystem::path& lock_file) {
  // O_CLOEXEC: a child must not keep the lock alive after its parent died.
  // O_NOFOLLOW: a link planted as the lock file is refused, not created through.
  int fd = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) {
    throw std::runtime_error("cannot open lock file " + lock_file.string() + ": " +
                             std::strerror(errno));
  }
  return fd;
}

}  // namespace

FileLock::~FileLock() { release(); }

FileLock::FileLock(FileLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

FileLock FileLock::try_acquire(const std::filesystem::path& lock_file) {
  int fd = open_lock_file(lock_file);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return FileLock();
  }
  return FileLock(fd);
}

FileLock FileLock::acquire(const std::filesystem::path& lock_file) {
  return wait_for(lock_file, LOCK_EX);
}

FileLock FileLock::acquire_shared(const std::filesystem::path& lock_file) {
  return wait_for(lock_file, LOCK_SH);
}

FileLock FileLock::wait_for(const std::filesystem::path& lock_file, int operation) {
  int fd = open_lock_file(lock_file);
  while (::flock(fd, operation) != 0) {
    if (errno != EINTR) {
      ::close(fd);
      throw std::runtime_error("cannot lock " + lock_file.string());
    }
  }
  return FileLock(fd);
}

void FileLock::release() {
  if (fd_ >= 0) {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
    fd_ = -1;
  }
}

}  // namespace ppipe::store
