#include "stages/lammps/pinned_driver.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "stages/stage.h"
#include "store/atomic_dir.h"
#include "store/digest.h"
#include "store/exclusive_file.h"

namespace fs = std::filesystem;

namespace ppipe::lammps {
namespace {

constexpr const char* kVerifiedCopyName = "ppipe-lammps-verified";

// The whole file, read through one descriptor that is not a link: what is
// hashed is what is then written out, with no second open in between.
std::optional<std::string> read_regular_file(const fs::path& file, std::string& problem) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    problem = errno == ELOOP ? "it is a symbolic link" : std::strerror(errno);
    return std::nullopt;
  }
  store::FileDescriptor owned(fd);
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    problem = "it is not a regular file";
    return std::nullopt;
  }
  std::string bytes;
  char block[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, block, sizeof block);
    if (got < 0) {
      if (errno == EINTR) continue;
      problem = std::strerror(errno);
      return std::nullopt;
    }
    if (got == 0) break;
    bytes.append(block, static_cast<std::size_t>(got));
  }
  return bytes;
}

void write_executable(const store::TemporaryFile& file, std::string_view bytes, mode_t mode) {
  store::write_all(file.fd.get(), bytes, file.path);
  if (::fchmod(file.fd.get(), mode) != 0 || ::fsync(file.fd.get()) != 0) {
    throw std::runtime_error("cannot finish " + file.path.string() + ": " + std::strerror(errno));
  }
}

}  // namespace

std::string driver_digest(std::string_view bytes) {
  return store::digest_hex(bytes).substr(0, 16);
}

std::optional<std::string> pinned_driver_digest(const fs::path& driver) {
  const std::string name = driver.filename().string();
  const std::string prefix = kPinnedDriverPrefix;
  if (name.size() != prefix.size() + 16 || name.rfind(prefix, 0) != 0) return std::nullopt;
  const std::string digest = name.substr(prefix.size());
  if (digest.find_first_not_of("0123456789abcdef") != std::string::npos) return std::nullopt;
  return digest;
}

fs::path pin_driver_copy(const fs::path& driver, const fs::path& copies_dir) {
  // The digest of what was read, not of the file, which a rebuild may be
  // rewriting at this moment.
  const std::string bytes = store::read_file(driver);
  const std::string digest = driver_digest(bytes);
  store::make_real_directory(copies_dir);
  const fs::path copy = copies_dir / (kPinnedDriverPrefix + digest);
  std::string problem;
  const auto present = read_regular_file(copy, problem);
  if (present && driver_digest(*present) == digest) return copy;
  store::TemporaryFile temporary = store::create_temporary_beside(copies_dir / ".ppipe-lammps", 0700);
  try {
    write_executable(temporary, bytes, 0755);
    temporary.fd.close();
    // Over a copy that does not match its name, or a link in its place:
    // rename replaces the entry itself, never what a link points to.
    if (::rename(temporary.path.c_str(), copy.c_str()) != 0) {
      throw std::runtime_error("cannot pin " + copy.string() + ": " + std::strerror(errno));
    }
  } catch (...) {
    ::unlink(temporary.path.c_str());
    throw;
  }
  return copy;
}

fs::path verified_driver_copy(const fs::path& pinned, const fs::path& private_dir) {
  const auto expected = pinned_driver_digest(pinned);
  if (!expected) throw std::invalid_argument(pinned.string() + " is not a pinned driver");
  std::string problem;
  const auto bytes = read_regular_file(pinned, problem);
  if (!bytes) {
    throw stages::StageFailure("cannot verify the pinned LAMMPS driver " + pinned.string() + ": " +
                               problem + " (the next ppipe run pins a good copy)");
  }
  const std::string found = driver_digest(*bytes);
  if (found != *expected) {
    throw stages::StageFailure("the pinned LAMMPS driver " + pinned.string() +
                               " does not match its digest: expected " + *expected + ", found " +
                               found + "; not started (the next ppipe run pins a good copy)");
  }
  // Mode 0700 and a fresh name in the stage's own folder: nobody else can
  // swap this file between the check and the start.
  store::TemporaryFile copy = store::create_temporary_beside(private_dir / kVerifiedCopyName, 0700);
  try {
    write_executable(copy, *bytes, 0700);
    copy.fd.close();  // a file still open for writing cannot be executed (ETXTBSY)
  } catch (...) {
    ::unlink(copy.path.c_str());
    throw;
  }
  return copy.path;
}

void remove_verified_copies(const fs::path& private_dir) {
  std::error_code ec;
  const std::string prefix = std::string(kVerifiedCopyName) + ".tmp.";
  for (const auto& entry : fs::directory_iterator(private_dir, ec)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) {
      std::error_code ignored;
      fs::remove(entry.path(), ignored);
    }
  }
}

}  // namespace ppipe::lammps
