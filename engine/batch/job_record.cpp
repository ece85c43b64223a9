#include "batch/job_record.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/text_file.h"
#include "report/atomic_file.h"

namespace isoemp {

using json = nlohmann::json;

std::optional<JobRecord> read_job_record(const std::string& folder) {
  const std::optional<std::string> text = read_file_text_if_present(folder + "/" + kJobRecordFile);
  if (!text) return std::nullopt;
  const json j = json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("status") || !j["status"].is_string() ||
      !j.contains("inputs")) {
    return std::nullopt;
  }
  JobRecord r;
  r.status = j["status"].get<std::string>();
  r.error = j.value("error", "");
  r.seconds = j.contains("seconds") && j["seconds"].is_number() ? j["seconds"].get<double>() : 0.0;
  r.inputs = j["inputs"].dump();
  return r;
}

void write_job_record(const std::string& folder, const BatchJob& job, const JobRecord& record) {
  json j;
  j["job"] = job.index;
  j["name"] = job.name;
  j["status"] = record.status;
  j["error"] = record.error;
  j["seconds"] = record.seconds;
  j["inputs"] = json::parse(record.inputs);
  write_file_atomically(folder + "/" + kJobRecordFile, j.dump(1) + "\n");
}

void remove_job_record(const std::string& folder) {
  std::error_code ec;
  std::filesystem::remove(folder + "/" + kJobRecordFile, ec);
}

bool job_is_done(const std::string& folder, const BatchJob& job) {
  const std::optional<JobRecord> r = read_job_record(folder);
  std::error_code ec;
  return r && r->status == "ok" && r->inputs == job.inputs &&
         std::filesystem::is_regular_file(folder + "/summary.json", ec);
}

}  // namespace isoemp
