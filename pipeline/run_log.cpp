#include "pipeline/run_log.h"

#include <spdlog/sinks/base_sink.h>

#include <mutex>

#include "store/exclusive_file.h"

namespace ppipe::pipeline {
namespace {

// spdlog's file sinks open by name (following links); this one writes to a
// descriptor opened safely beforehand.
class DescriptorSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  DescriptorSink(store::FileDescriptor fd, std::filesystem::path file)
      : fd_(std::move(fd)), file_(std::move(file)) {}

 protected:
  void sink_it_(const spdlog::details::log_msg& message) override {
    spdlog::memory_buf_t formatted;
    formatter_->format(message, formatted);
    store::write_all(fd_.get(), std::string_view(formatted.data(), formatted.size()), file_);
  }
  void flush_() override {}  // every line is written at once, unbuffered

 private:
  store::FileDescriptor fd_;
  std::filesystem::path file_;
};

}  // namespace

std::shared_ptr<spdlog::logger> open_run_log(const std::filesystem::path& file) {
  auto sink = std::make_shared<DescriptorSink>(store::open_for_append(file), file);
  return std::make_shared<spdlog::logger>("ppipe", std::move(sink));
}

}  // namespace ppipe::pipeline
