// isoemp batch: one manifest, many runs (every combination of the varied scene keys), resumable
// and shardable; a summary table and an index page at the end.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "batch/batch_manifest.h"
#include "batch/batch_runner.h"
#include "batch/job_record.h"
#include "commands.h"
#include "common/error.h"

namespace isoemp::cli {
namespace {

// A bar over the jobs on a terminal, one plain line per finished job otherwise.
class BatchProgress : public BatchObserver {
 public:
  explicit BatchProgress(bool quiet) : quiet_(quiet), tty_(isatty(2)) {}
  void job_started(const BatchJob& job) override {
    if (quiet_ || !tty_) return;
    running_ = job.name;
    draw();
  }
  void job_finished(const BatchJob& job, const BatchRow& row, int finished, int total) override {
    finished_ = finished;
    total_ = total;
    ok_ += row.status == "ok";
    failed_ += row.status == "failed";
    skipped_ += row.status == "skipped";
    if (row.status == "failed") {
      // Failures always reach stderr, each on its own line.
      if (tty_ && !quiet_) std::fprintf(stderr, "\r\033[K");
      std::fprintf(stderr, "job %d %s failed: %s\n", job.index, job.name.c_str(),
                   row.error.c_str());
    }
    if (quiet_) return;
    if (tty_) {
      draw();
      if (finished == total) std::fprintf(stderr, "\n");
    } else if (row.status == "ok") {
      std::fprintf(stderr, "job %d/%d %s: ok in %.2f s\n", finished, total, job.name.c_str(),
                   std::atof(row.seconds.c_str()));
    } else if (row.status == "skipped") {
      std::fprintf(stderr, "job %d/%d %s: skipped (done before)\n", finished, total,
                   job.name.c_str());
    }
  }

 private:
  void draw() {
    const int width = 30;
    const int filled = total_ > 0 ? width * finished_ / total_ : 0;
    std::fprintf(stderr, "\r\033[K[%-*s] %d/%d jobs  ok %d  failed %d  skipped %d  %s", width,
                 std::string(filled, '#').c_str(), finished_, total_, ok_, failed_, skipped_,
                 finished_ < total_ ? running_.c_str() : "");
    std::fflush(stderr);
  }

  bool quiet_, tty_;
  int finished_ = 0, total_ = 0, ok_ = 0, failed_ = 0, skipped_ = 0;
  std::string running_;
};

void parse_shard(const std::string& text, BatchOptions& options) {
  int i = -1, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &tail) != 2 || n < 1 || i < 0 || i >= n)
    throw Error("--shard: expected I/N with 0 <= I < N (e.g. 0/4), got '" + text + "'");
  options.shard = i;
  options.shards = n;
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "batch", "Run every combination of a batch manifest (resumable, shardable) into one table");
  struct Options {
    std::string manifest, out, shard;
    int jobs = 1, threads = 0;
    std::optional<int> updates, rollouts;
    bool list = false, collect = false, force = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("manifest", opt->manifest, "batch manifest JSON file")->required();
  cmd->add_option("--out", opt->out, "results folder (default: the manifest's \"out\")");
  cmd->add_option("--shard", opt->shard, "run only the jobs whose index % N == I (I/N)");
  cmd->add_option("--jobs", opt->jobs, "jobs at once; the threads are split between them")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--threads", opt->threads, "worker threads in all (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--updates", opt->updates, "updates K for every job (overrides the scenes)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--rollouts", opt->rollouts, "roll-outs per update for every job")
      ->check(CLI::Range(2, 100000));
  cmd->add_flag("--list", opt->list, "print the jobs (of the shard) and whether each is done");
  cmd->add_flag("--collect", opt->collect,
                "merge the shard summaries and finished jobs into summary.csv and index.html");
  cmd->add_flag("--force", opt->force, "rerun jobs that already hold their result");
  cmd->add_flag("--quiet", opt->quiet, "no progress output (failures are still reported)");
  cmd->callback([opt] {
    const auto start = std::chrono::steady_clock::now();
    BatchOverrides overrides;
    if (!opt->out.empty()) overrides.out = opt->out;
    overrides.updates = opt->updates;
    overrides.rollouts = opt->rollouts;
    BatchOptions options;
    if (!opt->shard.empty()) parse_shard(opt->shard, options);
    options.jobs = opt->jobs;
    options.threads = opt->threads;
    options.force = opt->force;
    const BatchManifest manifest = load_batch_manifest(opt->manifest, overrides);

    if (opt->list) {
      for (const int i :
           shard_jobs(static_cast<int>(manifest.jobs.size()), options.shard, options.shards)) {
        const BatchJob& job = manifest.jobs[i];
        std::printf("%d %s %s", job.index, job.name.c_str(),
                    job_is_done(job_folder(manifest, job), job) ? "done" : "pending");
        for (size_t k = 0; k < manifest.keys.size(); ++k)
          std::printf(" %s=%s", manifest.keys[k].c_str(), job.values[k].c_str());
        std::printf("\n");
      }
      return;
    }
    BatchProgress progress(opt->quiet);
    const BatchTotals totals =
        opt->collect ? collect_batch(manifest) : run_batch(manifest, options, &progress);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // What the batch adds over its jobs: reading and checking the manifest, the resume checks,
    // the records and the tables (with several jobs at once, against their mean share).
    const double jobs_share = totals.job_seconds / totals.concurrency;
    const double overhead = std::max(0.0, seconds - jobs_share);
    char share[64] = "no job ran";
    if (jobs_share > 0)
      std::snprintf(share, sizeof share, "%.1f %%", 100.0 * overhead / jobs_share);
    std::printf(
        "batch %s: %d jobs: %d ok, %d failed, %d skipped%s in %.2f s; jobs %.2f s, "
        "batch overhead %.3f s (%s); summary in %s\n",
        manifest.path.c_str(), totals.jobs, totals.ok, totals.failed, totals.skipped,
        totals.missing ? (", " + std::to_string(totals.missing) + " missing").c_str() : "", seconds,
        totals.job_seconds, overhead, share, totals.summary.c_str());
    std::fflush(stdout);
    if (totals.failed > 0 || totals.missing > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace isoemp::cli
