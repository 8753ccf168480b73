#include "store/atomic_dir.h"

#include "store/exclusive_file.h"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;

namespace ppipe::store {
namespace {

[[noreturn]] void fail(const std::string& what, const fs::path& path) {
  throw std::runtime_error(what + " " + path.string() + ": " + std::strerror(errno));
}

void fsync_path(const fs::path& path, int flags) {
  int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) fail("cannot open", path);
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail("cannot flush", path);
  }
  ::close(fd);
}

}  // namespace

void write_file_atomic(const fs::path& target, std::string_view content) {
  // An unpredictable name, created exclusively: a link planted beside the
  // target can neither be written through nor make the write fail for good.
  TemporaryFile temporary = create_temporary_beside(target);
  try {
    write_all(temporary.fd.get(), content, temporary.path);  // e.g. ENOSPC: the target is untouched
    if (::fsync(temporary.fd.get()) != 0) fail("cannot flush", temporary.path);
    temporary.fd.close();
  } catch (...) {
    ::unlink(temporary.path.c_str());
    throw;
  }
  if (::rename(temporary.path.c_str(), target.c_str()) != 0) {
    int saved = errno;
    ::unlink(temporary.path.c_str());
    errno = saved;
    fail("cannot rename onto", target);
  }
  fsync_path(target.parent_path().empty() ? fs::path(".") : target.parent_path(),
             O_RDONLY | O_DIRECTORY);
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void sync_file(const fs::path& file) { fsync_path(file, O_RDONLY); }

void sync_tree(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) {
      fsync_path(entry.path(), O_RDONLY);
    } else if (entry.is_directory()) {
      fsync_path(entry.path(), O_RDONLY | O_DIRECTORY);
    }
  }
  fsync_path(dir, O_RDONLY | O_DIRECTORY);
}

bool rename_no_replace(const fs::path& from, const fs::path& to) {
  // renameat2(RENAME_NOREPLACE) refuses an existing target, even an empty
  // folder, which plain rename() would silently replace.
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) {
    fsync_path(to.parent_path(), O_RDONLY | O_DIRECTORY);
    return true;
  }
  if (errno == EEXIST || errno == ENOTEMPTY) return false;
  fail("cannot publish to", to);
}

void exchange_directories(const fs::path& a, const fs::path& b) {
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) != 0) {
    fail("cannot exchange with", b);
  }
  fsync_path(a.parent_path(), O_RDONLY | O_DIRECTORY);
  fsync_path(b.parent_path(), O_RDONLY | O_DIRECTORY);
}

}  // namespace ppipe::store
