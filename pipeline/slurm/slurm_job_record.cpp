#include "pipeline/slurm/slurm_job_record.h"

#include <nlohmann/json.hpp>

#include "store/atomic_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace ppipe::pipeline {

namespace {
constexpr int kRecordFormat = 1;
constexpr const char* kArrayJobIdFile = "array-job-id";
}  // namespace

std::string SlurmJobRecord::label() const {
  if (array_job_id.empty()) return "task " + std::to_string(task) + " of " + script.string();
  return array_job_id + "_" + std::to_string(task);
}

void write_slurm_record(const fs::path& job_dir, const SlurmJobRecord& record) {
  // Atomic and flushed: a record half-written when the orchestrator dies
  // would lose the job it names.
  store::write_file_atomic(job_dir / kSlurmRecordFile,
                           json{{"format", kRecordFormat},
                                {"submission", record.submission.string()},
                                {"script", record.script.string()},
                                {"task", record.task},
                                {"log", record.log.string()}}.dump(1));
}

std::optional<SlurmJobRecord> read_slurm_record(const fs::path& job_dir) {
  try {
    const json j = json::parse(store::read_file(job_dir / kSlurmRecordFile));
    if (j.at("format").get<int>() != kRecordFormat) return std::nullopt;
    SlurmJobRecord record;
    record.submission = j.at("submission").get<std::string>();
    record.script = j.at("script").get<std::string>();
    record.task = j.at("task").get<int>();
    record.log = j.at("log").get<std::string>();
    std::error_code ec;
    if (fs::exists(record.submission / kArrayJobIdFile, ec)) {
      record.array_job_id = store::read_file(record.submission / kArrayJobIdFile);
    }
    return record;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void write_array_job_id(const fs::path& submission, const std::string& id) {
  store::write_file_atomic(submission / kArrayJobIdFile, id);
}

void remove_slurm_record(const fs::path& job_dir) {
  std::error_code ec;
  fs::remove(job_dir / kSlurmRecordFile, ec);
}

}  // namespace ppipe::pipeline
