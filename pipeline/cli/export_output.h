// Where `ppipe export -o TARGET` writes (docs/cli.md, export):
//   "-" or none          standard output
//   a new name, or a     a temporary file beside it, renamed over it: the
//   regular file         file is whole or unchanged
//   a FIFO, a character  opened and written in place, never replaced
//   device (/dev/null,   (like a shell's `>`); a write error such as
//   /dev/stdout), a      /dev/full's is an error
//   symbolic link
//   a folder, a block    refused, as is any target inside the store
//   device, a socket
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace ppipe::cli {

// Throws std::invalid_argument for a target that is refused (nothing is
// written), std::runtime_error if writing fails.
void write_export_output(const std::string& target, const std::filesystem::path& store_root,
                         std::string_view text);

}  // namespace ppipe::cli
