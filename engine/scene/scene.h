#pragma once

#include <array>
#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "collision/obstacle.h"
#include "cost/cost_model.h"
#include "cost/via_point.h"
#include "demonstration/demonstration_options.h"
#include "dynamics/joint_limits.h"
#include "ik/ik_options.h"
#include "optim/problem.h"

namespace isoemp {

// Every input of a run, as a scene file states it (see docs/scene-file.md). Paths are
// stored as written in the file; resolve() makes them usable from the current directory.
struct Scene {
  std::string path;  // the file it was read from ("" for a scene built in memory)
  std::string name;  // "name", or the file's stem

  // "robot": the URDF, the chain's base and tip links, the tool frame after the tip [m, rad].
  struct Robot {
    std::string urdf;
    std::string base_link, tip_link;
    Eigen::Vector3d tool_xyz = Eigen::Vector3d::Zero();
    Eigen::Vector3d tool_rpy = Eigen::Vector3d::Zero();
  } robot;

  // "demonstration": the capture, its scale about D's origin, how it is read and prepared, its
  // time scale.
  struct Demonstration {
    std::string file;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    DemonstrationOptions options;  // format, marker(s) or joint, up axis, units, trim, ...
    // Applied after preparation: 2 plays the capture twice as slow (via-point times are
    // multiplied by it, their speeds divided).
    double time_scale = 1.0;
  } demonstration;

  // "location": the initial theta_L (xyz [m], rpy [rad] of T_WD), its sigma [m, rad] and locked
  // components.
  struct Location {
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
    Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
    LocationParameters sigma = LocationParameters::Constant(0.02);
    std::array<bool, 6> locked{};
  } location;

  // "shape": the Gaussian basis (N, width in centre spacings) and its sigma [m].
  struct Shape {
    int basis = 20;
    double width = 1.0;
    double sigma = 0.02;
    bool clipped = true;
    // Independent noise on the weights around each via-point that asks for a speed [m]: the
    // smooth noise alone cannot stretch the path there (0: none).
    double speed_sigma = 0.05;
  } shape;

  // "ik": the IK mode and method, tolerance, iteration cap, restarts and q0.
  struct Ik {
    IkMode mode = IkMode::kPosition;
    IkMethod method = IkMethod::kLevenbergMarquardt;
    int max_iterations = 50;
    double tolerance = 1e-4;
    double orientation_weight = 1.0;
    int restarts = 20;  // for the first step only
    std::optional<Eigen::VectorXd> q0;
    Eigen::Vector3d orientation_rpy = Eigen::Vector3d::Zero();  // pose mode: end frame in D
  } ik;

  CostWeights weights;
  // Whether the file sets weights.v4; if not, v4 is 100 in "fixed" timing and 0 in "follow"
  // and "fastest", where the timing keeps the limits.
  bool v4_given = false;
  LimitSettings limits;  // "limits": which robot limits the v4 term and the verdict use

  // "collision": path or arm mode, the margin [m], link shapes and self-collision.
  struct Collision {
    enum class Mode { kPath, kArm };
    Mode mode = Mode::kPath;  // the end-effector path, or every link of the arm
    double margin = 0.02;
    bool capsules = false;        // arm mode: cylinders collide as capsules
    bool self_collision = false;  // arm mode: links that share no joint
  } collision;

  std::vector<Obstacle> obstacles;
  std::vector<ViaPoint> via_points;
  OptimizerSettings optimizer;
  TimingSettings timing;  // "timing": follow (default), fastest or fixed

  // A path from the scene file made usable from the current directory.
  std::string resolve(const std::string& relative) const;
};

// Reads and checks a scene file. Throws Error "FILE: json.path: what was expected".
Scene load_scene(const std::string& path);
// The same from JSON text, as if it were the file `path` (relative paths resolve against it);
// messages start with `label` instead of the path when one is given (a batch names its job).
Scene parse_scene(const std::string& json_text, const std::string& path,
                  const std::string& label = "");
// The one-line message for a JSON text that nlohmann refused: file, line, column and, where
// it helps (a number overflow such as 1e999), the JSON path of the value.
std::string json_error_text(const std::string& file, const std::string& content,
                            const std::exception& error);
// The same scene to be stored at `new_path`: its relative file paths (URDF, demonstration,
// meshes) rewritten to point at the same files from there; absolute paths stay.
Scene relocated(const Scene& scene, const std::string& new_path);

// The scene as JSON text (every key, defaults included); paths as in the scene.
std::string scene_to_json(const Scene& scene);

}  // namespace isoemp
