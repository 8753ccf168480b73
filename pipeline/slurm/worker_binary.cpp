#include "pipeline/slurm/worker_binary.h"

#include <sys/stat.h>

#include <system_error>

#include "store/atomic_dir.h"
#include "store/digest.h"
#include "store/exclusive_file.h"

namespace fs = std::filesystem;

namespace ppipe::pipeline {

namespace {

bool holds(const fs::path& file, const std::string& bytes) {
  std::error_code ec;
  if (fs::is_symlink(file, ec) || !fs::is_regular_file(file, ec)) return false;
  if (fs::file_size(file, ec) != bytes.size()) return false;
  try {
    return store::read_file(file) == bytes;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

fs::path pin_worker_binary(const fs::path& bin_dir) {
  const std::string bytes = store::read_file("/proc/self/exe");
  const fs::path target = bin_dir / ("ppipe-worker-" + store::digest_hex(bytes).substr(0, 16));
  if (holds(target, bytes)) return target;
  fs::create_directories(bin_dir);
  store::TemporaryFile temporary = store::create_temporary_beside(target, 0755);
  store::write_all(temporary.fd.get(), bytes, temporary.path);
  temporary.fd.close();
  ::chmod(temporary.path.c_str(), 0755);  // whatever the umask took away
  fs::rename(temporary.path, target);  // replaces a file or a link, never writes through one
  return target;
}

}  // namespace ppipe::pipeline
