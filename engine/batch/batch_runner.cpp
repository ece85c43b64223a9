#include "batch/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <regex>
#include <thread>

#include "batch/job_record.h"
#include "batch/scene_run.h"
#include "common/error.h"
#include "common/text_file.h"
#include "report/atomic_file.h"

namespace isoemp {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void count(BatchTotals& totals, const BatchRow& row) {
  totals.ok += row.status == "ok";
  totals.failed += row.status == "failed";
  totals.skipped += row.status == "skipped";
  totals.missing += row.status == "missing";
}

// Temporary files of a run that was killed while it wrote (write_file_atomically's names).
void remove_leftovers(const std::string& folder) {
  std::error_code ec;
  static const std::regex temporary(R"(.*\.tmp\.\d+)");
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (std::regex_match(entry.path().filename().string(), temporary))
      std::filesystem::remove(entry.path(), ec);
  }
}

}  // namespace

std::string job_folder(const BatchManifest& manifest, const BatchJob& job) {
  return manifest.out + "/" + job.name;
}

BatchTotals run_batch(const BatchManifest& m, const BatchOptions& options,
                      BatchObserver* observer) {
  const auto start = Clock::now();
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards)
    throw Error("--shard: expected I/N with 0 <= I < N");
  const std::vector<int> mine =
      shard_jobs(static_cast<int>(m.jobs.size()), options.shard, options.shards);
  BatchTotals totals;
  totals.jobs = static_cast<int>(mine.size());
  totals.rows.resize(mine.size());
  const int total_threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  const int concurrent = std::max(1, std::min<int>(options.jobs, std::max<int>(1, mine.size())));
  totals.concurrency = concurrent;
  SceneRunOptions run;
  run.threads = std::max(1, total_threads / concurrent);
  run.png = m.png;
  run.pictures.width = m.width;
  run.pictures.height = m.height;

  std::mutex mutex;
  std::atomic<size_t> next{0};
  int finished = 0;
  const auto work = [&] {
    for (size_t k = next++; k < mine.size(); k = next++) {
      const BatchJob& job = m.jobs[mine[k]];
      const std::string folder = job_folder(m, job);
      BatchRow row;
      double seconds = 0.0;
      if (!options.force && job_is_done(folder, job)) {
        row = job_row(m.out, job, "skipped");
      } else {
        if (observer) {
          const std::lock_guard<std::mutex> lock(mutex);
          observer->job_started(job);
        }
        remove_job_record(folder);  // a kill from here on leaves the job to be run again
        remove_leftovers(folder);
        const auto job_start = Clock::now();
        JobRecord record;
        record.inputs = job.inputs;
        try {
          run_scene(job.scene, folder, run);
          record.status = "ok";
        } catch (const std::exception& e) {
          record.status = "failed";
          record.error = dynamic_cast<const Error*>(&e)
                             ? e.what()
                             : std::string("internal error: ") + e.what();
        }
        seconds = since(job_start);
        record.seconds = seconds;
        try {
          write_job_record(folder, job, record);
        } catch (const Error& e) {
          record.status = "failed";
          record.error = e.what();
        }
        row = record.status == "ok" ? job_row(m.out, job, "ok")
                                    : job_row_without_result(job, "failed", record.error, seconds);
      }
      const std::lock_guard<std::mutex> lock(mutex);
      totals.job_seconds += seconds;
      totals.rows[k] = row;
      ++finished;
      if (observer) observer->job_finished(job, row, finished, totals.jobs);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < concurrent; ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();

  for (const BatchRow& row : totals.rows) count(totals, row);
  if (options.shards == 1) {
    totals.summary = m.out + "/summary.csv";
    write_file_atomically(m.out + "/index.html", index_html(m, totals.rows));
  } else {
    totals.summary = m.out + "/summary.shard-" + std::to_string(options.shard) + "-of-" +
                     std::to_string(options.shards) + ".csv";
  }
  write_file_atomically(totals.summary, summary_csv(m, totals.rows));
  totals.seconds = since(start);
  return totals;
}

BatchTotals collect_batch(const BatchManifest& m) {
  const auto start = Clock::now();
  namespace fs = std::filesystem;
  // Statuses from the shard summaries: the newest file says last.
  std::vector<std::pair<fs::file_time_type, std::string>> shard_files;
  std::error_code ec;
  const std::regex shard_name(R"(summary\.shard-\d+-of-\d+\.csv)");
  for (const auto& entry : fs::directory_iterator(m.out, ec)) {
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, shard_name))
      shard_files.emplace_back(fs::last_write_time(entry.path(), ec), entry.path().string());
  }
  std::sort(shard_files.begin(), shard_files.end());
  std::map<std::string, std::string> shard_status;  // folder -> status
  for (const auto& [time, file] : shard_files) {
    const auto rows = parse_csv(read_file_text_if_present(file).value_or(""), file);
    if (rows.empty()) continue;
    const auto& head = rows[0];
    const auto column = [&](const char* name) {
      return static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin());
    };
    const size_t status = column("status"), folder = column("folder");
    for (size_t r = 1; r < rows.size(); ++r) {
      if (status < rows[r].size() && folder < rows[r].size())
        shard_status[rows[r][folder]] = rows[r][status];
    }
  }

  BatchTotals totals;
  totals.jobs = static_cast<int>(m.jobs.size());
  for (const BatchJob& job : m.jobs) {
    const std::string folder = job_folder(m, job);
    const std::optional<JobRecord> record = read_job_record(folder);
    BatchRow row;
    if (record && record->inputs == job.inputs && record->status == "ok" &&
        fs::is_regular_file(folder + "/summary.json", ec)) {
      const auto it = shard_status.find(job.name);
      row = job_row(m.out, job,
                    it != shard_status.end() && it->second == "skipped" ? "skipped" : "ok");
    } else if (record && record->inputs == job.inputs) {
      row = job_row_without_result(job, "failed", record->error, record->seconds);
    } else {
      row = job_row_without_result(job, "missing", "no result for these inputs yet", 0.0);
    }
    count(totals, row);
    totals.rows.push_back(row);
  }
  totals.summary = m.out + "/summary.csv";
  write_file_atomically(m.out + "/index.html", index_html(m, totals.rows));
  write_file_atomically(totals.summary, summary_csv(m, totals.rows));
  totals.seconds = since(start);
  return totals;
}

}  // namespace isoemp
