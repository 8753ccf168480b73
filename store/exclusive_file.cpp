#include "store/exclusive_file.h"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace fs = std::filesystem;

namespace ppipe::store {
namespace {

[[noreturn]] void fail(const std::string& what, const fs::path& path, int error) {
  throw std::runtime_error(what + " " + path.string() + ": " + std::strerror(error));
}

// 16 hex digits from the kernel's random source: a name nobody can plant a
// link under in advance, unlike a pid and a counter.
std::string random_suffix() {
  unsigned char bytes[8];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("cannot draw a random name: ") + std::strerror(errno));
    }
    got += static_cast<std::size_t>(n);
  }
  static const char* digits = "0123456789abcdef";
  std::string text;
  for (unsigned char b : bytes) {
    text += digits[b >> 4];
    text += digits[b & 15];
  }
  return text;
}

}  // namespace

FileDescriptor::~FileDescriptor() {
  if (fd_ >= 0) ::close(fd_);
}

FileDescriptor::FileDescriptor(FileDescriptor&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)) {}

FileDescriptor& FileDescriptor::operator=(FileDescriptor&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void FileDescriptor::close() {
  const int fd = std::exchange(fd_, -1);
  if (fd >= 0 && ::close(fd) != 0) {
    throw std::runtime_error(std::string("cannot close a file: ") + std::strerror(errno));
  }
}

FileDescriptor create_new_file(const fs::path& file, mode_t mode) {
  // O_EXCL with O_CREAT also refuses a symbolic link in place of the file,
  // dangling or not; O_NOFOLLOW says so explicitly.
  const int fd =
      ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
  if (fd < 0) fail("cannot create", file, errno);
  return FileDescriptor(fd);
}

TemporaryFile create_temporary_beside(const fs::path& target, mode_t mode) {
  for (int attempt = 0;; ++attempt) {
    const fs::path candidate = target.string() + ".tmp." + random_suffix();
    const int fd =
        ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
    if (fd >= 0) return {FileDescriptor(fd), candidate};
    if (errno != EEXIST || attempt >= 16) fail("cannot create", candidate, errno);
  }
}

FileDescriptor open_for_append(const fs::path& file) {
  const int fd =
      ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ELOOP) {
      throw std::runtime_error("refusing to write " + file.string() + ": it is a symbolic link");
    }
    fail("cannot open", file, errno);
  }
  FileDescriptor owned(fd);
  struct stat info {};
  if (::fstat(fd, &info) != 0) fail("cannot inspect", file, errno);
  if (!S_ISREG(info.st_mode)) {
    throw std::runtime_error("refusing to write " + file.string() + ": not a regular file");
  }
  return owned;
}

void write_all(int fd, std::string_view bytes, const fs::path& file) {
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", file, errno);
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

void make_real_directory(const fs::path& dir) {
  if (::mkdir(dir.c_str(), 0755) == 0) return;
  if (errno != EEXIST) fail("cannot create the folder", dir, errno);
  struct stat info {};
  if (::lstat(dir.c_str(), &info) != 0) fail("cannot inspect", dir, errno);
  if (S_ISLNK(info.st_mode)) {
    throw std::runtime_error("refusing to use " + dir.string() +
                             ": it is a symbolic link, not a folder (remove it)");
  }
  if (!S_ISDIR(info.st_mode)) {
    throw std::runtime_error("refusing to use " + dir.string() + ": it is not a folder");
  }
}

}  // namespace ppipe::store
