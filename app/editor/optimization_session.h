#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "optim/problem.h"
#include "optim/snapshot.h"
#include "scene/scene.h"

namespace isoemp::editor {

// What the search behind the editor has reached, immutable once published: the UI takes the
// latest and keeps it as long as it draws, holding no lock.
struct SessionView {
  std::shared_ptr<const Scene> scene;  // what the problem was built from
  std::shared_ptr<const Problem> problem;
  std::vector<std::shared_ptr<const Snapshot>> history;  // clean roll-out per update
  std::shared_ptr<const Snapshot> result;  // what the search delivers (its best, by default)
  int scene_revision = -1;                 // the document revision it reflects
  std::string error;                       // the scene cannot be searched (a bad file or field)
  // With an error but a robot that loads (a capture waiting for its markers): the robot,
  // standing at ik.q0 (zeros clamped to the limits when absent), for the view to draw.
  std::shared_ptr<const RobotModel> robot;
  Eigen::VectorXd robot_q;
  std::string message;  // the last thing that happened, for the status bar
  bool running = false;
  bool done = false;
  double updates_per_second = 0.0;

  const Snapshot* latest() const { return history.empty() ? nullptr : history.back().get(); }
};

// The ISOEMP search on a worker thread (as MuJoCo simulate's physics thread). Calls return at
// once: scenes and commands are queued and applied between updates, the newest scene winning.
// A changed weight, noise, obstacle, via-point or optimizer setting takes effect at the next
// update; a changed robot, demonstration, basis, IK setting, initial location or seed restarts
// the search, since its past updates no longer describe the new problem.
class OptimizationSession {
 public:
  explicit OptimizationSession(int threads);
  ~OptimizationSession();
  OptimizationSession(const OptimizationSession&) = delete;
  OptimizationSession& operator=(const OptimizationSession&) = delete;

  void set_scene(const Scene& scene, int revision);
  // Runs the search; once it is done (budget or convergence), resumes it from the current
  // theta for another optimizer.updates.
  void run();
  void pause();
  void step(int updates = 1);
  void reset();

  std::shared_ptr<const SessionView> view() const;
  // Waits until everything queued is applied and the search is paused or done (headless
  // screenshots, tests); not for the UI loop.
  void wait_idle();

 private:
  struct Worker;
  std::unique_ptr<Worker> worker_;
};

// The part of a scene whose change restarts the search (see OptimizationSession).
std::string restart_key(const Scene& scene);

}  // namespace isoemp::editor
