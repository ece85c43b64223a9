#include "cost/cost_model.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "cost/via_point_outcome.h"
#include "dynamics/joint_rates.h"
#include "ik/pose_error.h"
#include "kinematics/forward_kinematics.h"

namespace isoemp {
namespace {

// Per-thread scratch for the hot path (every roll-out's cost), so that evaluate() does not
// allocate once a thread has run it; rebuilt when a thread meets another robot.
struct Scratch {
  const RobotModel* model = nullptr;
  std::optional<KinematicsWorkspace> ws;
  Eigen::VectorXd q_t;
  std::vector<CollisionWorld::LinkClearance> clearances;
  CollisionWorld::PathCull along;
};

Scratch& scratch(const RobotModel& model) {
  thread_local Scratch s;
  if (s.model != &model || !s.ws || static_cast<int>(s.ws->joint_frames.size()) != model.dof()) {
    s.model = &model;
    s.ws.emplace(model);
    s.q_t.resize(model.dof());
  }
  return s;
}

}  // namespace

CostModel::CostModel(const CostWeights& weights, std::shared_ptr<const CollisionWorld> world,
                     const CollisionSettings& collision, std::vector<ViaPoint> via_points,
                     double dt, std::shared_ptr<const RobotModel> model)
    : weights_(weights),
      world_(std::move(world)),
      collision_(collision),
      via_points_(std::move(via_points)),
      dt_(dt),
      model_(std::move(model)) {}

bool CostModel::needs_joint_frames() const {
  return collision_.mode == CollisionSettings::Mode::kArm && weights_.v2 != 0.0 &&
         !world_->obstacles().empty();
}

int CostModel::step_at(double time, int T) const { return via_point_step(time, dt_, T); }

double CostModel::horizontal_speed(const Eigen::MatrixXd& X, int t) const {
  return isoemp::horizontal_speed(X, t, dt_);
}

CostBreakdown CostModel::evaluate(const TrajectoryView& x) const {
  const int T = static_cast<int>(x.X_W.rows());
  CostBreakdown c;
  c.ik = weights_.w * x.e.sum();
  c.dissimilarity = weights_.v1 * (x.X_H - x.X_D).rowwise().norm().sum();

  if (weights_.v2 != 0.0 && !world_->obstacles().empty()) {
    const double margin = collision_.margin;
    double penalty = 0.0;
    if (collision_.mode == CollisionSettings::Mode::kArm) {
      Scratch& s = scratch(*model_);
      const int n = model_->dof();
      s.along.start();
      for (int t = 0; t < T; ++t) {
        // The IK's own kinematics at q_t where it kept them, read in place (not recomputed).
        const Eigen::Isometry3d* frames = nullptr;
        if (x.joint_frames) {
          frames = x.joint_frames->data() + static_cast<std::ptrdiff_t>(t) * n;
        } else {
          s.q_t = x.q.row(t).transpose();  // a row of q is strided
          forward_kinematics(*model_, s.q_t, *s.ws);
          frames = s.ws->joint_frames.data();
        }
        world_->link_clearances(frames, margin, s.clearances, s.along);
        for (const auto& link : s.clearances) {
          if (link.distance < margin) penalty += margin - link.distance;
        }
      }
    } else {
      thread_local CollisionWorld::PathCull along;  // this thread's, as Scratch
      along.start();
      for (int t = 0; t < T; ++t) {
        const Eigen::Vector3d p = x.X_W.row(t).transpose();
        const double d = world_->point_distance(p, margin, along).distance;
        if (d < margin) penalty += margin - d;
      }
    }
    c.collision = weights_.v2 * penalty;
  }

  if (weights_.v3 != 0.0 && !via_points_.empty()) {
    double miss = 0.0;
    for (const ViaPoint& via : via_points_) {
      const int t = step_at(via.time, T);
      miss += (x.X_W.row(t).transpose() - via.position).norm();
      if (via.orientation) {
        Scratch& s = scratch(*model_);
        s.q_t = x.q.row(t).transpose();
        forward_kinematics(*model_, s.q_t, *s.ws);
        miss += rotation_error(*via.orientation, s.ws->end.linear()).norm();
      }
      if (via.speed) miss += std::abs(horizontal_speed(x.X_W, t) - *via.speed);
    }
    c.via_point = weights_.v3 * miss;
  }

  if (weights_.joint_acceleration != 0.0 && T >= 3) {
    double integral = 0.0;
    for (int t = 1; t + 1 < T; ++t) {
      const double a =
          ((x.q.row(t + 1) - 2.0 * x.q.row(t) + x.q.row(t - 1)) / (dt_ * dt_)).squaredNorm();
      integral += a * dt_;
    }
    c.joint_acceleration = weights_.joint_acceleration * integral;
  }
  if (weights_.v4 != 0.0 && !limits_.empty() && T >= 2) {
    // Exactly zero when every rate is within its charged limit, which joint_rates_within tells
    // without the rates' divisions: computed, it took 7 us of a golf_lwr4 roll-out's 100, and
    // about half of that search's roll-outs are within.
    if (joint_rates_within(x.q, dt_, charged_velocity_, charged_acceleration_)) {
      c.limits = weights_.v4 * 0.0;  // the bits of the sum below when it has only zeros
    } else {
      thread_local Eigen::MatrixXd qd, qdd;  // per-thread: the term allocates nothing once sized
      joint_velocities(x.q, dt_, qd);
      joint_accelerations(x.q, dt_, qdd);
      const auto over = [](const Eigen::MatrixXd& rate, const Eigen::VectorXd& limit) {
        return (rate.array().abs().rowwise() / limit.array().transpose() - 1.0).max(0.0).sum();
      };
      c.limits = weights_.v4 * (over(qd, charged_velocity_) + over(qdd, charged_acceleration_));
    }
  }
  c.total = c.ik + c.dissimilarity + c.collision + c.via_point + c.joint_acceleration + c.limits;
  return c;
}

}  // namespace isoemp
