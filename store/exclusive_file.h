// Creating files in the store without ever writing through a link someone
// planted there. Every file the store, the orchestrator or a stage creates
// goes through these: a new file is created with O_EXCL | O_NOFOLLOW (it
// did not exist, and it is not a symbolic link), temporary names are
// unpredictable, folders are real folders, and logs are opened without
// following a link.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace ppipe::store {

// An open file descriptor, closed when it goes out of scope.
class FileDescriptor {
 public:
  FileDescriptor() = default;
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor();
  FileDescriptor(FileDescriptor&& other) noexcept;
  FileDescriptor& operator=(FileDescriptor&& other) noexcept;
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;

  int get() const { return fd_; }
  // Closes now and reports a failed close (a full disk on NFS shows up here).
  void close();

 private:
  int fd_ = -1;
};

// Creates `file`, which must not exist yet, for writing. Throws if it
// exists, or is a symbolic link (even a dangling one).
FileDescriptor create_new_file(const std::filesystem::path& file, mode_t mode = 0644);

// A new file beside `target` (same folder, so it can be renamed onto it),
// named `<target>.tmp.<random>`, created as by create_new_file.
struct TemporaryFile {
  FileDescriptor fd;
  std::filesystem::path path;
};
TemporaryFile create_temporary_beside(const std::filesystem::path& target, mode_t mode = 0644);

// Opens `file` for appending, creating it if it is absent. Throws if it is a
// symbolic link or not a regular file.
FileDescriptor open_for_append(const std::filesystem::path& file);

// Writes all of `bytes` to `fd`; throws naming `file` on an error.
void write_all(int fd, std::string_view bytes, const std::filesystem::path& file);

// Creates the folder `dir` if it is absent (its parent must exist). Throws
// if it exists as anything but a real folder, a symbolic link to one
// included.
void make_real_directory(const std::filesystem::path& dir);

}  // namespace ppipe::store
