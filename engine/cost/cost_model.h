#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "collision/collision_world.h"
#include "cost/cost_breakdown.h"
#include "cost/via_point.h"
#include "dynamics/joint_limits.h"
#include "kinematics/robot_model.h"

namespace isoemp {

// The weights of the cost terms: w (IK residual), v1 (dissimilarity), v2 (collision), v3
// (via-points), v4 (limits), and the joint acceleration's.
struct CostWeights {
  double w = 100.0;    // IK residual
  double v1 = 1.0;     // dissimilarity to the demonstration
  double v2 = 1000.0;  // collision
  double v3 = 100.0;   // via-points
  double joint_acceleration = 0.0;
  double v4 = 100.0;  // the robot's joint velocity and acceleration limits
};

// What the collision term checks: the end-effector path (X_W, the paper's choice) or every
// link of the arm at q_t against the obstacles.
struct CollisionSettings {
  enum class Mode { kPath, kArm };
  Mode mode = Mode::kPath;
  double margin = 0.02;  // clearance below which the penalty starts [m]
};

// What a roll-out produced, as the cost sees it.
struct TrajectoryView {
  const Eigen::MatrixXd& X_H;  // T x 3, the demonstration in D
  const Eigen::MatrixXd& X_D;  // T x 3, the adapted shape in D
  const Eigen::MatrixXd& X_W;  // T x 3, the adapted trajectory in W
  const Eigen::MatrixXd& q;    // T x dof, the IK joint path
  const Eigen::VectorXd& e;    // T, IK residual norms
  // Optional: the joint frames at every q_t (TrajectoryIkResult::joint_frames), which arm
  // collision then uses instead of its own forward kinematics.
  const std::vector<Eigen::Isometry3d>* joint_frames = nullptr;
};

// The ISOEMP cost (paper eqs. 5-7):
//   C_IK = w sum_t ||e_t||, dissimilarity v1 sum_t ||X_H,t - X_D,t|| (in D),
//   collision v2 sum_t max(0, margin - d(X_W,t)) against the obstacles (penetration plus a
//   clearance margin of the end-effector path), or in arm mode v2 sum_t sum_links
//   max(0, margin - clearance of the link at q_t), via-points v3 sum_v (||X_W(t_v) - p_v||
//   + ||rotation error of FK(q(t_v))|| when an orientation is given + |speed(t_v) - s_v|
//   when a speed is given), joint_acceleration sum_t ||q''_t||^2 dt (an integral), limits
//   v4 sum_t sum_j (max(0, |qd_j,t| / (f qd_max_j) - 1) + max(0, |qdd_j,t| / (f qdd_max_j) - 1))
//   by the finite differences of dynamics/joint_rates.h, f the fraction of the limits it
//   charges from (no term while no limits are set).
class CostModel {
 public:
  CostModel(const CostWeights& weights, std::shared_ptr<const CollisionWorld> world,
            const CollisionSettings& collision, std::vector<ViaPoint> via_points, double dt,
            std::shared_ptr<const RobotModel> model);

  // Allocation-free after a thread's first call.
  CostBreakdown evaluate(const TrajectoryView& trajectory) const;
  // Whether evaluate() places the links (arm collision), so that TrajectoryView's
  // joint_frames would save it a forward kinematics pass per step.
  bool needs_joint_frames() const;

  const CostWeights& weights() const { return weights_; }
  void set_weights(const CostWeights& weights) { weights_ = weights; }
  const CollisionSettings& collision() const { return collision_; }
  // The limits the v4 term charges, from the fraction charge_from of each on (in (0, 1]);
  // empty (the default): no limits term.
  void set_joint_limits(const JointLimits& limits, double charge_from = 1.0) {
    limits_ = limits;
    charge_from_ = charge_from;
    charged_velocity_ = charge_from * limits.velocity;
    charged_acceleration_ = charge_from * limits.acceleration;
  }
  const JointLimits& joint_limits() const { return limits_; }
  double charge_from() const { return charge_from_; }
  double dt() const { return dt_; }
  const std::vector<ViaPoint>& via_points() const { return via_points_; }
  const CollisionWorld& world() const { return *world_; }
  // Horizontal speed of X (T x 3) at step t, by central differences.
  double horizontal_speed(const Eigen::MatrixXd& X, int t) const;
  // The sample index closest to a time.
  int step_at(double time, int T) const;

 private:
  CostWeights weights_;
  std::shared_ptr<const CollisionWorld> world_;
  CollisionSettings collision_;
  std::vector<ViaPoint> via_points_;
  double dt_;
  std::shared_ptr<const RobotModel> model_;
  JointLimits limits_;
  double charge_from_ = 1.0;
  Eigen::VectorXd charged_velocity_, charged_acceleration_;  // charge_from x the limits
};

}  // namespace isoemp
