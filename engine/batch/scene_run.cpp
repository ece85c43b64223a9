#include "batch/scene_run.h"

#include <chrono>
#include <mutex>

#include "optim/isoemp_optimizer.h"
#include "report/output_folder.h"
#include "report/result_writer.h"
#include "scene/problem_builder.h"

namespace isoemp {

SceneRunResult run_scene(const Scene& scene, const std::string& out,
                         const SceneRunOptions& options) {
  SceneRunResult result;
  const std::shared_ptr<Problem> problem = build_problem(scene);
  result.problem = problem;
  // Before the search: an `out` that cannot take results, or that another run is writing,
  // fails now rather than after minutes of work; the lock is held until the files are written.
  const OutputFolderLock lock(out);
  const auto start = std::chrono::steady_clock::now();
  IsoempOptimizer optimizer(problem, options.threads);
  for (OptimizationObserver* o : options.observers) optimizer.add_observer(o);
  optimizer.run();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.history = optimizer.history();
  result.result = optimizer.result();
  result.threads = optimizer.threads();
  result.delivered = deliver(*problem, *result.result);
  write_results(
      out, {scene, *problem, result.history, *result.result, result.seconds, &result.delivered});
  if (options.png || options.frames > 0) {
    // One OpenGL context at a time: batch jobs running side by side take turns to draw.
    static std::mutex drawing;
    const std::lock_guard<std::mutex> lock(drawing);
    if (options.png) write_picture(*problem, *result.result, options.pictures, out + "/final.png");
    if (options.frames > 0) {
      PictureOptions pictures = options.pictures;
      pictures.frame.clock = &result.delivered.timing.clock;  // evenly over the delivered time
      write_frames(*problem, *result.result, pictures, options.frames, out);
    }
  }
  return result;
}

}  // namespace isoemp
