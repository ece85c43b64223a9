#pragma once

#include <string>
#include <vector>

#include "batch/batch_manifest.h"
#include "batch/batch_summary.h"

namespace isoemp {

// How a batch runs its jobs: the shard, jobs at once, threads, and whether to rerun finished jobs.
struct BatchOptions {
  int shard = 0, shards = 1;  // run the jobs whose index % shards == shard
  int jobs = 1;               // jobs at once; the threads are split between them
  int threads = 0;            // worker threads in all; <= 0: one per core
  bool force = false;         // rerun jobs whose folder already holds their result
};

// Told as jobs start and end (from the job's thread, one call at a time).
class BatchObserver {
 public:
  virtual ~BatchObserver() = default;
  virtual void job_started(const BatchJob& job) { (void)job; }
  virtual void job_finished(const BatchJob& job, const BatchRow& row, int finished, int total) = 0;
};

// What a batch did: job counts by status, its wall time and the jobs' own time.
struct BatchTotals {
  int jobs = 0, ok = 0, failed = 0, skipped = 0, missing = 0;
  double seconds = 0.0;      // wall time of the whole call
  double job_seconds = 0.0;  // sum of the jobs' run times (build, search, results, picture)
  int concurrency = 1;       // jobs that ran at once
  std::string summary;       // the table written (summary.csv or summary.shard-I-of-N.csv)
  std::vector<BatchRow> rows;
};

// The folder of a job: <out>/<name>.
std::string job_folder(const BatchManifest& manifest, const BatchJob& job);

// Runs the shard's jobs in-process (run_scene, as `isoemp run` does) into their folders,
// skipping those already done for the same inputs unless forced; a job that fails (an
// unreadable capture, ...) fails alone. Writes summary.csv and index.html, or for a shard
// summary.shard-I-of-N.csv.
BatchTotals run_batch(const BatchManifest& manifest, const BatchOptions& options,
                      BatchObserver* observer = nullptr);

// Merges the shard summaries and whatever the job folders hold into summary.csv and
// index.html; a job with no result for its current inputs is "missing".
BatchTotals collect_batch(const BatchManifest& manifest);

}  // namespace isoemp
