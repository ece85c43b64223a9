// isoemp bench batch: what a batch adds over running its jobs one `isoemp run` at a time, and
// how long a resume over many finished jobs takes.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "batch/batch_manifest.h"
#include "batch/batch_runner.h"
#include "batch/job_record.h"
#include "commands.h"
#include "common/error.h"

namespace isoemp::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string self_path() {
  char buffer[4096];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) throw Error("bench batch: cannot find the isoemp executable (/proc/self/exe)");
  return std::string(buffer, n);
}

}  // namespace

void add_bench_batch_command(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "batch", "A batch against its jobs run one `isoemp run` each; a resume over N done jobs");
  struct Options {
    std::string manifest, work;
    std::optional<int> updates, rollouts;
    int threads = 0, resume_jobs = 1000;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("manifest", opt->manifest, "batch manifest JSON file")->required();
  cmd->add_option("--updates", opt->updates, "updates K for every job")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--rollouts", opt->rollouts, "roll-outs per update for every job")
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--threads", opt->threads, "worker threads (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--resume-jobs", opt->resume_jobs, "finished jobs the resume goes over")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--work", opt->work, "scratch folder (default: a new one in /tmp)");
  cmd->callback([opt] {
    const std::string work =
        opt->work.empty()
            ? (fs::temp_directory_path() / ("isoemp_bench_batch_" + std::to_string(getpid())))
                  .string()
            : opt->work;
    fs::remove_all(work);
    fs::create_directories(work);
    const std::string isoemp = self_path();

    // (a) The batch, in one process, every job run.
    BatchOverrides overrides;
    overrides.out = work + "/batch";
    overrides.updates = opt->updates;
    overrides.rollouts = opt->rollouts;
    const auto start = Clock::now();
    const BatchManifest m = load_batch_manifest(opt->manifest, overrides);
    BatchOptions options;
    options.threads = opt->threads;
    options.force = true;
    const BatchTotals totals = run_batch(m, options);
    const double batch_seconds = since(start);

    // (b) The peer: the same jobs, one `isoemp run` process each, from their scene.json.
    double runs_seconds = 0.0;
    for (const BatchJob& job : m.jobs) {
      const std::string folder = job_folder(m, job);
      if (!fs::exists(folder + "/scene.json")) continue;  // a job that failed in (a)
      std::string command = "'" + isoemp + "' run '" + folder + "/scene.json' --quiet --out '" +
                            work + "/runs/" + job.name + "' --threads " +
                            std::to_string(opt->threads);
      if (m.png)
        command += " --png --size " + std::to_string(m.width) + "x" + std::to_string(m.height);
      const auto t = Clock::now();
      if (std::system(command.c_str()) != 0)
        throw Error("bench batch: `isoemp run` failed for job " + job.name);
      runs_seconds += since(t);
    }

    // (c) A resume over many finished jobs: one job run for real, its folder copied for the
    // others with each one's own record, then the whole batch run again (all skipped).
    const fs::path resume = fs::path(work) / "resume";
    fs::create_directories(resume);
    std::ofstream(resume / "manifest.json")
        << "{\"scene\": \"" << fs::absolute(m.jobs.at(0).scene.path).string()
        << "\", \"set\": {\"optimizer.updates\": 0}, \"png\": false, \"vary\": "
           "{\"optimizer.seed\": ["
        <<
        [&] {
          std::string seeds;
          for (int i = 1; i <= opt->resume_jobs; ++i)
            seeds += (i > 1 ? "," : "") + std::to_string(i);
          return seeds;
        }()
        << "]}}";
    BatchOverrides resume_out;
    resume_out.out = (resume / "out").string();
    const BatchManifest many = load_batch_manifest((resume / "manifest.json").string(), resume_out);
    BatchOptions first;
    first.shards = static_cast<int>(many.jobs.size());
    first.threads = opt->threads;
    run_batch(many, first);  // job 0 only
    const std::string done = job_folder(many, many.jobs[0]);
    const std::optional<JobRecord> record = read_job_record(done);
    if (!record || record->status != "ok")
      throw Error("bench batch: the resume's first job failed: " + (record ? record->error : ""));
    for (size_t j = 1; j < many.jobs.size(); ++j) {
      const std::string folder = job_folder(many, many.jobs[j]);
      fs::create_directories(folder);
      for (const char* f :
           {"summary.json", "joints.csv", "trajectory.csv", "costs.csv", "scene.json"})
        fs::copy_file(done + "/" + f, folder + "/" + f, fs::copy_options::overwrite_existing);
      JobRecord copy = *record;
      copy.inputs = many.jobs[j].inputs;
      write_job_record(folder, many.jobs[j], copy);
    }
    const auto resume_start = Clock::now();
    const BatchManifest again =
        load_batch_manifest((resume / "manifest.json").string(), resume_out);
    const BatchTotals resumed = run_batch(again, BatchOptions{});
    const double resume_seconds = since(resume_start);

    const double overhead = batch_seconds - totals.job_seconds;
    std::printf("batch: %d jobs in %.3f s (jobs %.3f s inside it, %d ok, %d failed)\n", totals.jobs,
                batch_seconds, totals.job_seconds, totals.ok, totals.failed);
    std::printf("isoemp run one by one: %.3f s\n", runs_seconds);
    std::printf("resume over %d finished jobs: %.3f s (%d skipped)\n", resumed.jobs, resume_seconds,
                resumed.skipped);
    std::printf(
        "ratio batch/runs=%.3f overhead=%+.2f %% resume_%d=%.3f s target_overhead_5%%=%s "
        "target_resume_2s=%s\n",
        runs_seconds > 0 ? batch_seconds / runs_seconds : 0.0,
        totals.job_seconds > 0 ? 100.0 * overhead / totals.job_seconds : 0.0, resumed.jobs,
        resume_seconds, overhead < 0.05 * totals.job_seconds ? "met" : "missed",
        resume_seconds < 2.0 ? "met" : "missed");
    if (opt->work.empty()) fs::remove_all(work);
  });
}

}  // namespace isoemp::cli
