#include "pipeline/cli/export_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "store/atomic_dir.h"
#include "store/exclusive_file.h"

namespace fs = std::filesystem;

namespace ppipe::cli {
namespace {

void write_stdout(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
    throw std::runtime_error(std::string("cannot write to standard output: ") +
                             std::strerror(errno));
  }
}

// Whether `path` is the store folder or inside it, by where it really is
// (links resolved as far as they exist).
bool inside(const fs::path& path, const fs::path& root) {
  std::error_code ec;
  const fs::path real_root = fs::canonical(root, ec);
  if (ec) return false;
  const fs::path real = fs::weakly_canonical(path, ec);
  if (ec) return false;
  auto r = real_root.begin();
  auto p = real.begin();
  for (; r != real_root.end(); ++r, ++p) {
    if (p == real.end() || *p != *r) return false;
  }
  return true;
}

// A FIFO, a character device or what a link points to: written where it is.
void write_in_place(const fs::path& target, std::string_view text) {
  const int fd = ::open(target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) {
      throw std::invalid_argument("-o " + target.string() + " is a symbolic link to nothing");
    }
    throw std::runtime_error("cannot open " + target.string() + ": " + std::strerror(errno));
  }
  store::FileDescriptor out(fd);
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    throw std::runtime_error("cannot inspect " + target.string() + ": " + std::strerror(errno));
  }
  if (S_ISBLK(info.st_mode) || S_ISDIR(info.st_mode)) {
    throw std::invalid_argument("-o " + target.string() +
                                " leads to a block device or a folder; not written");
  }
  // A regular file reached through a link: its old content goes, as with `>`.
  if (S_ISREG(info.st_mode) && ::ftruncate(fd, 0) != 0) {
    throw std::runtime_error("cannot truncate " + target.string() + ": " + std::strerror(errno));
  }
  store::write_all(fd, text, target);
  out.close();
}

}  // namespace

void write_export_output(const std::string& target, const fs::path& store_root,
                         std::string_view text) {
  if (target.empty() || target == "-") {
    write_stdout(text);
    return;
  }
  const fs::path path(target);
  if (inside(path, store_root)) {
    throw std::invalid_argument("-o " + target + " is inside the store " + store_root.string() +
                                "; write the export elsewhere");
  }
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0) {
    if (errno != ENOENT) {
      throw std::runtime_error("cannot inspect " + target + ": " + std::strerror(errno));
    }
    store::write_file_atomic(path, text);  // a new file
    return;
  }
  if (S_ISREG(info.st_mode)) {
    store::write_file_atomic(path, text);  // whole or unchanged
  } else if (S_ISLNK(info.st_mode) || S_ISFIFO(info.st_mode) || S_ISCHR(info.st_mode)) {
    write_in_place(path, text);
  } else if (S_ISDIR(info.st_mode)) {
    throw std::invalid_argument("-o " + target + " is a folder; name a file");
  } else {
    throw std::invalid_argument("-o " + target + " is a block device or a socket; not written");
  }
}

}  // namespace ppipe::cli
