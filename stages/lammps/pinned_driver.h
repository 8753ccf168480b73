// The copy of the LAMMPS driver a campaign runs: STORE/bin/ppipe-lammps-<16
// hex digits of its content digest>. The name is the promise; these make
// it hold. Pinning writes a copy whose content matches its name (and
// replaces one that does not); starting checks the content against the name
// and runs exactly the bytes it checked, so a file put in place of the
// pinned driver is never executed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace ppipe::lammps {

inline constexpr const char* kPinnedDriverPrefix = "ppipe-lammps-";

// The first 16 hex digits of the content digest of a driver's bytes.
std::string driver_digest(std::string_view bytes);

// The digest a pinned driver's file name carries, or nothing when the name
// is not that of a pinned driver (a build's own ppipe-lammps, a test's).
std::optional<std::string> pinned_driver_digest(const std::filesystem::path& driver);

// Copies `driver` into `copies_dir` as ppipe-lammps-<digest> and returns the
// copy. A copy of that name whose content matches is kept as it is; one that
// does not (or a link in its place) is replaced. The copy is written under
// a new, unpredictable temporary name first, never through a link.
std::filesystem::path pin_driver_copy(const std::filesystem::path& driver,
                                      const std::filesystem::path& copies_dir);

// Reads the pinned driver once (not through a link), compares its digest
// with the one its name carries, and writes the bytes it compared to a new
// executable file in `private_dir`, which is returned: the caller starts
// that file and removes it afterwards. Throws StageFailure naming both
// digests on a mismatch.
std::filesystem::path verified_driver_copy(const std::filesystem::path& pinned,
                                           const std::filesystem::path& private_dir);

// Removes the verified copies an earlier, killed attempt left in `private_dir`.
void remove_verified_copies(const std::filesystem::path& private_dir);

}  // namespace ppipe::lammps
