#include "pipeline/build_info.h"

#include <H5public.h>
#include <fmt/format.h>

#include "ppipe_build_config.h"  // generated at configure time
#include "ppipe_git_commit.h"    // generated at every build

namespace ppipe::pipeline {

const BuildInfo& build_info() {
  static const BuildInfo info = [] {
    BuildInfo b;
    b.version = PPIPE_VERSION;
    b.git_commit = PPIPE_GIT_COMMIT;
    b.build_type = PPIPE_BUILD_TYPE;
    b.lammps = PPIPE_LAMMPS_VERSION;
    b.voro = PPIPE_VORO_VERSION;
    // The library actually loaded, which may differ from the headers'.
    unsigned major = 0, minor = 0, release = 0;
    b.hdf5 = H5get_libversion(&major, &minor, &release) >= 0
                 ? fmt::format("{}.{}.{}", major, minor, release)
                 : std::string(H5_VERS_INFO);
    return b;
  }();
  return info;
}

}  // namespace ppipe::pipeline
