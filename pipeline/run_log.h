// The run log (STORE/logs/ppipe.log), appended to by every `ppipe run`. It
// is opened without following a symbolic link: a link planted in logs/
// must not make a run append its log to another file.
#pragma once

#include <spdlog/logger.h>

#include <filesystem>
#include <memory>

namespace ppipe::pipeline {

// Throws std::runtime_error if `file` is a symbolic link or cannot be opened.
std::shared_ptr<spdlog::logger> open_run_log(const std::filesystem::path& file);

}  // namespace ppipe::pipeline
