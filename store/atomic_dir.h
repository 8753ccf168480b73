// Writing files and folders so that they exist completely or not at all.
// Everything is written under a temporary name in the same file system,
// flushed to disk, and then renamed: a crash, a kill or a full disk at any
// point leaves either the old state or the new one, never a half.
#pragma once

#include <filesystem>
#include <string_view>

namespace ppipe::store {

// Replaces `target` with `content` atomically (temporary file + fsync + rename).
void write_file_atomic(const std::filesystem::path& target, std::string_view content);

// Reads a whole file; throws std::runtime_error if it cannot.
std::string read_file(const std::filesystem::path& file);

// Flushes one file written by someone else (LAMMPS's write_restart) to
// disk before it is renamed into place.
void sync_file(const std::filesystem::path& file);

// Flushes every regular file below `dir` and the folders themselves.
void sync_tree(const std::filesystem::path& dir);

// Moves the folder `from` to `to` in one rename. Returns false, and leaves
// both untouched, when `to` already exists (another process published the
// same object first). Throws on any other error.
bool rename_no_replace(const std::filesystem::path& from, const std::filesystem::path& to);

// Swaps the folders `a` and `b` in one step (renameat2 RENAME_EXCHANGE):
// a reader sees one or the other complete, never neither, never a half.
// Both must exist; throws otherwise.
void exchange_directories(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace ppipe::store
