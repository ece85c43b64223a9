#include "optimization_session.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <deque>

#include "common/error.h"
#include "optim/isoemp_optimizer.h"
#include "scene/problem_builder.h"

namespace isoemp::editor {

std::string restart_key(const Scene& scene) {
  // Everything but what a running search can take at its next update.
  Scene s = scene;
  s.location.sigma = Scene::Location{}.sigma;
  s.location.locked = {};
  s.shape.sigma = Scene::Shape{}.sigma;
  s.shape.clipped = true;
  s.shape.speed_sigma = Scene::Shape{}.speed_sigma;
  s.weights = CostWeights{};
  s.collision = Scene::Collision{};
  s.obstacles.clear();
  s.via_points.clear();
  const std::uint64_t seed = s.optimizer.seed;
  s.optimizer = OptimizerSettings{};
  s.optimizer.seed = seed;
  s.name.clear();
  return scene_to_json(s);
}

struct OptimizationSession::Worker {
  explicit Worker(int worker_threads) : threads(worker_threads) {}

  void loop();
  void apply(const Scene& scene, int revision);
  void restart();
  void publish();

  const int threads;
  std::thread thread;

  // Shared with the UI, under `mutex`: the queue and the published view.
  mutable std::mutex mutex;
  std::condition_variable wake, idle;
  std::optional<std::pair<Scene, int>> pending_scene;
  bool pending_reset = false;
  int pending_steps = 0;
  bool want_run = false;
  bool pending_resume = false;
  bool quit = false;
  bool busy = false;
  bool can_step = false;
  std::shared_ptr<const SessionView> view = std::make_shared<SessionView>();

  // The worker's own.
  std::unique_ptr<IsoempOptimizer> optimizer;
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<const Problem> problem;
  ProblemInputs inputs;  // the robot and demonstration read, reused while they stay the same
  int revision = -1;
  std::string key, error, message;
  std::shared_ptr<const RobotModel> standing;  // the robot while the scene cannot be searched
  Eigen::VectorXd standing_q;
  std::deque<std::chrono::steady_clock::time_point> recent_updates;
};

void OptimizationSession::Worker::restart() {
  optimizer = std::make_unique<IsoempOptimizer>(problem, threads);
  optimizer->evaluate();
  recent_updates.clear();
}

void OptimizationSession::Worker::apply(const Scene& next, int next_revision) {
  revision = next_revision;
  scene = std::make_shared<const Scene>(next);
  const std::string next_key = restart_key(next);
  const bool had_progress = optimizer && optimizer->update() > 0;
  try {
    problem = build_problem(next, inputs);
    error.clear();
    standing.reset();
    if (optimizer && next_key == key) {
      try {
        optimizer->set_problem(problem);
        message = "";
        std::lock_guard<std::mutex> lock(mutex);
        if (want_run) return;  // the next update shows it
      } catch (const Error&) {
        optimizer.reset();  // e.g. the demonstration file changed length on disk
      }
      if (optimizer) {
        optimizer->evaluate();
        return;
      }
    }
    key = next_key;
    restart();
    message = had_progress ? "search restarted: the robot, demonstration, basis, IK, initial "
                             "location or seed changed"
                           : "";
  } catch (const std::exception& e) {
    optimizer.reset();
    problem.reset();
    key.clear();
    error = e.what();
    // build_problem reads the robot before the demonstration and drops it when it fails.
    standing = inputs.model;
    if (standing) {
      standing_q = next.ik.q0 && next.ik.q0->size() == standing->dof()
                       ? *next.ik.q0
                       : Eigen::VectorXd::Zero(standing->dof());
      standing->clamp(standing_q);
    }
    std::lock_guard<std::mutex> lock(mutex);
    want_run = false;
  }
}

void OptimizationSession::Worker::publish() {
  auto v = std::make_shared<SessionView>();
  v->scene = scene;
  v->problem = problem;
  v->scene_revision = revision;
  v->error = error;
  v->message = message;
  v->robot = standing;
  v->robot_q = standing_q;
  if (optimizer) {
    v->history = optimizer->history();
    v->result = optimizer->result();
    v->done = optimizer->done();
  }
  if (recent_updates.size() >= 2) {
    const double span =
        std::chrono::duration<double>(recent_updates.back() - recent_updates.front()).count();
    if (span > 0) v->updates_per_second = (recent_updates.size() - 1) / span;
  }
  std::lock_guard<std::mutex> lock(mutex);
  can_step = optimizer && !optimizer->done();
  if (!can_step) want_run = false;
  v->running = want_run;
  view = std::move(v);
}

void OptimizationSession::Worker::loop() {
  // Below the interface in the scheduler's eyes: on a busy machine the UI (and the software
  // renderer's threads) keep their frame rate and the search takes what is left. Linux threads
  // made from here (the search's worker pool) inherit it.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex);
    wake.wait(lock, [&] {
      return quit || pending_scene || pending_reset || pending_resume ||
             (can_step && (want_run || pending_steps));
    });
    if (quit) return;
    std::optional<std::pair<Scene, int>> next;
    next.swap(pending_scene);
    const bool reset = pending_reset;
    pending_reset = false;
    const bool resume = pending_resume;
    pending_resume = false;
    bool stepping = can_step && (want_run || pending_steps > 0);
    if (stepping && !want_run) --pending_steps;
    busy = true;
    lock.unlock();

    if (next) apply(next->first, next->second);
    if (reset && problem) {
      restart();
      message = "search reset to the initial guess";
    }
    if (resume && optimizer && optimizer->done() && !reset) {
      optimizer->resume(problem->optimizer.updates);
      message = optimizer->done() ? "" : "search resumed from the current parameters";
      std::lock_guard<std::mutex> guard(mutex);
      can_step = !optimizer->done();
    }
    stepping = stepping && optimizer && !optimizer->done() && !reset;
    if (stepping) {
      try {
        if (optimizer->step()) optimizer->evaluate();  // show the update's result at once
        recent_updates.push_back(std::chrono::steady_clock::now());
        if (recent_updates.size() > 20) recent_updates.pop_front();
      } catch (const std::exception& e) {
        error = std::string("the search stopped: ") + e.what();
        std::lock_guard<std::mutex> guard(mutex);
        want_run = false;
      }
    }
    if (next || reset || resume || stepping) publish();

    lock.lock();
    busy = false;
    if (!can_step) pending_steps = 0;
    lock.unlock();
    idle.notify_all();
  }
}

OptimizationSession::OptimizationSession(int threads) : worker_(std::make_unique<Worker>(threads)) {
  worker_->thread = std::thread([w = worker_.get()] { w->loop(); });
}

OptimizationSession::~OptimizationSession() {
  {
    std::lock_guard<std::mutex> lock(worker_->mutex);
    worker_->quit = true;
  }
  worker_->wake.notify_all();
  worker_->thread.join();
}

void OptimizationSession::set_scene(const Scene& scene, int revision) {
  {
    std::lock_guard<std::mutex> lock(worker_->mutex);
    worker_->pending_scene.emplace(scene, revision);
  }
  worker_->wake.notify_all();
}

void OptimizationSession::run() {
  {
    std::lock_guard<std::mutex> lock(worker_->mutex);
    worker_->want_run = true;
    worker_->pending_resume = !worker_->can_step;
  }
  worker_->wake.notify_all();
}

void OptimizationSession::pause() {
  std::lock_guard<std::mutex> lock(worker_->mutex);
  worker_->want_run = false;
  worker_->pending_steps = 0;
}

void OptimizationSession::step(int updates) {
  {
    std::lock_guard<std::mutex> lock(worker_->mutex);
    worker_->want_run = false;
    worker_->pending_steps += updates;
  }
  worker_->wake.notify_all();
}

void OptimizationSession::reset() {
  {
    std::lock_guard<std::mutex> lock(worker_->mutex);
    worker_->want_run = false;
    worker_->pending_steps = 0;
    worker_->pending_reset = true;
  }
  worker_->wake.notify_all();
}

std::shared_ptr<const SessionView> OptimizationSession::view() const {
  std::lock_guard<std::mutex> lock(worker_->mutex);
  return worker_->view;
}

void OptimizationSession::wait_idle() {
  std::unique_lock<std::mutex> lock(worker_->mutex);
  worker_->idle.wait(lock, [&] {
    const Worker& w = *worker_;
    return !w.busy && !w.pending_scene && !w.pending_reset && !w.pending_resume &&
           !(w.can_step && (w.want_run || w.pending_steps > 0));
  });
}

}  // namespace isoemp::editor
