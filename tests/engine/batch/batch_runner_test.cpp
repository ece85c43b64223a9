// Batch jobs side by side (--jobs): each job's result is the one it gets alone, whatever
// ran beside it. Also the batch's part of the ThreadSanitizer suite (scripts/sanitize.sh).
#include "batch/batch_runner.h"

#include <gtest/gtest.h>

#include "support/test_paths.h"

namespace isoemp {
namespace {

BatchTotals run_letters(int jobs, const std::string& out) {
  const std::string path = test::write_temp_file(
      "jobs_" + std::to_string(jobs) + ".json",
      "{\"scene\": \"" + test::asset("scenes/letter_a_planar3r.json") +
          "\", \"png\": false, \"set\": {\"optimizer.updates\": 3, \"optimizer.rollouts\": 6}, "
          "\"vary\": {\"optimizer.seed\": [1, 2, 3], \"weights.v1\": [1, 10]}}");
  BatchOverrides overrides;
  overrides.out = test::temp_path(out);
  BatchOptions options;
  options.jobs = jobs;
  options.threads = 2;
  options.force = true;
  return run_batch(load_batch_manifest(path, overrides), options);
}

TEST(BatchRunner, JobsSideBySideGiveEachJobItsResultAlone) {
  const BatchTotals one = run_letters(1, "jobs_one");
  const BatchTotals two = run_letters(2, "jobs_two");
  ASSERT_EQ(one.ok, 6);
  ASSERT_EQ(two.ok, 6);
  EXPECT_EQ(two.concurrency, 2);
  ASSERT_EQ(one.rows.size(), two.rows.size());
  for (size_t i = 0; i < one.rows.size(); ++i) {
    EXPECT_EQ(one.rows[i].folder, two.rows[i].folder);
    EXPECT_EQ(one.rows[i].result_total, two.rows[i].result_total) << one.rows[i].folder;
    EXPECT_EQ(one.rows[i].mean_ik_error_m, two.rows[i].mean_ik_error_m) << one.rows[i].folder;
  }
}

}  // namespace
}  // namespace isoemp
