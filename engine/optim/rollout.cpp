#include "optim/rollout.h"

#include "policy/location_transform.h"

namespace isoemp {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t derive_seed(std::uint64_t base, std::uint64_t update, std::uint64_t index) {
  return splitmix64(splitmix64(splitmix64(base) ^ update) ^ index);
}

Snapshot to_snapshot(Rollout&& r) {
  Snapshot s;
  s.theta = std::move(r.theta);
  s.T_WD = r.T_WD;
  s.X_D = std::move(r.X_D);
  s.X_W = std::move(r.X_W);
  s.q = std::move(r.ik.q);
  s.e = std::move(r.ik.e);
  s.cost = r.cost;
  return s;
}

RolloutWorkspace::RolloutWorkspace(const Problem& problem) {
  tracker = make_ik_solver(problem.ik_method, *problem.model, problem.ik);
  IkOptions first = problem.ik;
  first.restarts = problem.first_step_restarts;
  first_step = make_ik_solver(problem.ik_method, *problem.model, first);
  targets.assign(problem.X_H.rows(), Eigen::Isometry3d::Identity());
}

void run_rollout(const Problem& problem, const PolicyParameters& theta, std::uint64_t seed,
                 RolloutWorkspace& ws, Rollout& out) {
  const int T = static_cast<int>(problem.X_H.rows());
  out.theta = theta;
  out.T_WD = location_to_transform(theta.theta_L);
  problem.via_projection.apply(out.T_WD, out.theta.theta_S);
  // Into out's storage: a reused Rollout allocates nothing.
  problem.basis.reconstruct(out.theta.theta_S, out.X_D);
  out.X_W.noalias() = out.X_D * out.T_WD.linear().transpose();
  out.X_W.rowwise() += out.T_WD.translation().transpose();
  const Eigen::Matrix3d orientation_W = out.T_WD.linear() * problem.orientation_D;
  for (int t = 0; t < T; ++t) {
    ws.targets[t].linear() = orientation_W;
    ws.targets[t].translation() = out.X_W.row(t).transpose();
  }
  // Step 1 from q0 (restarting only if q0 cannot reach it), then warm starts.
  ws.first_step->reseed(seed);
  ws.first_step->start_path();
  ws.first_step->solve(ws.targets[0], problem.q0, ws.step);
  // Arm collision places every link at every step: keep the tracker's own kinematics for it.
  TrackingOptions tracking;
  tracking.keep_frames = problem.cost.needs_joint_frames();
  track_trajectory(*ws.tracker, ws.targets, ws.step.q, out.ik, ws.step, tracking);
  out.cost = problem.cost.evaluate({problem.X_H, out.X_D, out.X_W, out.ik.q, out.ik.e,
                                    tracking.keep_frames ? &out.ik.joint_frames : nullptr});
}

}  // namespace isoemp
