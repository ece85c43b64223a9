#include "placement.h"

#include <random>

#include "ik/random_configuration.h"
#include "kinematics/forward_kinematics.h"
#include "policy/location_transform.h"

namespace isoemp::editor {

Eigen::AlignedBox3d reachable_workspace(const RobotModel& model, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  KinematicsWorkspace ws(model);
  Eigen::VectorXd q(model.dof());
  Eigen::AlignedBox3d box;
  for (int i = 0; i < samples; ++i) {
    random_configuration(model, rng, q);
    forward_kinematics(model, q, ws);
    box.extend(ws.end.translation());
  }
  return box;
}

Scene placed_near_robot(const Scene& scene, const Problem& problem) {
  LocationParameters theta_L;
  theta_L << scene.location.xyz, scene.location.rpy;
  const Eigen::Isometry3d T_WD = location_to_transform(theta_L);
  Eigen::AlignedBox3d demo;
  for (Eigen::Index t = 0; t < problem.X_H.rows(); ++t)
    demo.extend(T_WD * Eigen::Vector3d(problem.X_H.row(t).transpose()));
  Scene s = scene;
  s.location.xyz += reachable_workspace(*problem.model).center() - demo.center();
  return s;
}

}  // namespace isoemp::editor
