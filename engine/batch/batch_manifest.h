#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace isoemp {

// One job of a batch: a scene with the manifest's overrides applied, already checked.
struct BatchJob {
  int index = 0;     // position in the manifest's full order; --shard I/N takes index % N == I
  std::string name;  // its folder under the batch's output, from the varied values, unique
  std::vector<std::string> values;  // per varied key, the value as summary.csv shows it
  Scene scene;                      // the full scene of the job
  // What the result depends on: the scene after overrides (every default filled, paths
  // absolute), a hash of each input file's contents and the pictures asked for, as one JSON
  // text. A folder whose stored inputs equal these holds this job's result.
  std::string inputs;
};

// A batch manifest (docs/batch.md): a scene, the scene JSON paths to vary over lists of
// values, and where the results go.
struct BatchManifest {
  std::string path;                // the manifest file
  std::string out;                 // results folder
  std::vector<std::string> keys;   // the varied keys, in the manifest's order
  bool png = true;                 // final.png per job (the index's thumbnails)
  int width = 1280, height = 960;  // its size
  std::vector<BatchJob> jobs;      // every combination, the last key varying fastest
};

// What the command line adds to every job.
struct BatchOverrides {
  std::optional<std::string> out;  // --out, relative to the current directory
  std::optional<int> updates, rollouts;
};

// Reads the manifest, expands globs, builds every job's scene and checks it (fields, files)
// before anything runs. Throws Error naming the manifest, the job and the JSON path.
BatchManifest load_batch_manifest(const std::string& path, const BatchOverrides& overrides = {});

// The job indices that shard `shard` of `shards` runs (index % shards == shard).
std::vector<int> shard_jobs(int job_count, int shard, int shards);

}  // namespace isoemp
