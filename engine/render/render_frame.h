#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "collision/obstacle.h"
#include "kinematics/robot_model.h"
#include "timing/time_parameterization.h"

namespace isoemp {

struct Problem;
struct Snapshot;

// Everything one picture shows, in frame W; plain data, built without any GL.
struct RenderFrame {
  // A pose of the robot: joint values, opacity, links drawn red.
  struct RobotPose {
    Eigen::VectorXd q;
    float alpha = 1.0f;                   // < 1: a ghost
    std::vector<bool> highlighted_links;  // drawn red (e.g. in collision), by ChainLink index
  };
  // A path in W [m], per-point colours, width [px].
  struct Polyline {
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector4f> colors;  // one per point, or a single colour for all
    float width_px = 2.0f;
  };
  // A sphere in W (a via-point), with an optional arrow [m].
  struct Marker {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector4f color = Eigen::Vector4f(0.95f, 0.55f, 0.1f, 1.0f);
    double radius = 0.015;
    std::optional<Eigen::Vector3d> arrow;  // drawn from the marker, in metres
  };
  // RGB axes of a frame (W, D) with their length [m].
  struct Axes {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    double length = 0.2;
  };

  std::shared_ptr<const RobotModel> robot;
  std::vector<RobotPose> poses;  // the robot's pose first, ghosts after
  std::vector<Polyline> lines;
  std::vector<Obstacle> obstacles;  // translucent
  std::vector<Marker> markers;
  std::vector<Axes> axes;
  bool grid = true;

  // Everything drawn (robot at its poses included), for a camera that frames it all.
  Eigen::AlignedBox3d bounds() const;
  // Points on the outline of everything drawn but the grid (paths, robot links at every pose,
  // obstacles, markers, axes), for a camera that fits them tightly (OrbitCamera::fitting).
  std::vector<Eigen::Vector3d> extent_points() const;
};

// Colour of an IK residual along the path: green at 0, through yellow, red from `red_at` on.
Eigen::Vector4f residual_color(double e, double red_at = 0.05);

// What make_render_frame shows: the time of the robot's pose [s], ghosts, the residual colour scale
// [m].
struct FrameOptions {
  double time = -1.0;  // pose the robot at this time [s]; < 0: the last sample
  // The delivered timing: when set, `time` is on its clock (and mapped to the path's).
  const TimeParameterization* clock = nullptr;
  int ghosts = 0;  // semi-transparent robot poses spread over the motion
  double residual_red_at = 0.05;
};

// The picture of a search state: the demonstration as placed in W (thin, muted), the adapted
// trajectory X_W (bold), the robot's FK path coloured by e_t, obstacles, via-points (arrows
// for speeds), frames W and D, the robot at the chosen time and ghost poses.
RenderFrame make_render_frame(const Problem& problem, const Snapshot& snapshot,
                              const FrameOptions& options);

}  // namespace isoemp
