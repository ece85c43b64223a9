#pragma once

#include <optional>
#include <string>

#include "batch/batch_manifest.h"

namespace isoemp {

// What a batch stores beside a job's result (batch_job.json): how the job ended and the
// inputs it ran with. Written last, after every result file, and removed before a job runs,
// so that a folder with a record "ok" for the same inputs holds that job's complete result.
struct JobRecord {
  std::string status;    // "ok" or "failed"
  std::string error;     // why it failed
  double seconds = 0.0;  // the job's wall time when it ran
  std::string inputs;    // BatchJob::inputs
};

inline constexpr const char* kJobRecordFile = "batch_job.json";

// The record in `folder`, or nothing when there is none (or it cannot be read).
std::optional<JobRecord> read_job_record(const std::string& folder);
// Writes the record into `folder` atomically, with the job's inputs (BatchJob::inputs).
void write_job_record(const std::string& folder, const BatchJob& job, const JobRecord& record);
// Removes the record from `folder`, before the job runs again (none there: nothing to do).
void remove_job_record(const std::string& folder);

// True when `folder` holds the complete result of `job` for its current inputs.
bool job_is_done(const std::string& folder, const BatchJob& job);

}  // namespace isoemp
