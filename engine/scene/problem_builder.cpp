#include "scene/problem_builder.h"

#include <filesystem>

#include "common/error.h"
#include "demonstration/demonstration_loader.h"
#include "policy/location_transform.h"

namespace isoemp {
namespace {

// A file as it stands on disk (a stat, no read): its path, size and modification time.
std::string file_stamp(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  const auto time = std::filesystem::last_write_time(path, ec);
  return path + "|" + std::to_string(ec ? 0 : size) + "|" +
         std::to_string(ec ? 0 : time.time_since_epoch().count());
}

// The scene's fields that decide what is read, as text: the rest of the scene at defaults.
std::string robot_key(const Scene& scene) {
  Scene s;
  s.robot = scene.robot;
  return file_stamp(scene.resolve(scene.robot.urdf)) + scene_to_json(s);
}

std::string demonstration_key(const Scene& scene) {
  Scene s;
  s.demonstration.file = scene.demonstration.file;
  s.demonstration.options = scene.demonstration.options;
  return file_stamp(scene.resolve(scene.demonstration.file)) + scene_to_json(s);
}

std::shared_ptr<Problem> assemble(const Scene& scene, std::shared_ptr<const RobotModel> model,
                                  const Demonstration& demo);

}  // namespace

void check_problem_size(const std::string& where, long long T, long long basis, long long rollouts,
                        long long updates) {
  const auto refuse = [&](const std::string& field, const std::string& product, long long value,
                          long long limit) {
    throw Error(where + ": " + field + ": " + product + " = " + std::to_string(value) +
                " is above the limit of " + std::to_string(limit) +
                " (it would exhaust memory; see docs/reliability.md \"Limits\")");
  };
  if (basis * T > kMaxBasisTimesSamples)
    refuse("shape.basis", "basis N x samples T", basis * T, kMaxBasisTimesSamples);
  if (rollouts * T > kMaxRolloutsTimesSamples)
    refuse("optimizer.rollouts", "roll-outs x samples T", rollouts * T, kMaxRolloutsTimesSamples);
  if ((updates + 1) * T > kMaxUpdatesTimesSamples)
    refuse("optimizer.updates", "(updates + 1) x samples T", (updates + 1) * T,
           kMaxUpdatesTimesSamples);
}

std::shared_ptr<Problem> build_problem(const Scene& scene) {
  ProblemInputs inputs;
  return build_problem(scene, inputs);
}

std::shared_ptr<Problem> build_problem(const Scene& scene, ProblemInputs& inputs) {
  const std::string rk = robot_key(scene), dk = demonstration_key(scene);
  if (!inputs.model || rk != inputs.robot_key) {
    inputs.model.reset();
    auto model = std::make_shared<RobotModel>(RobotModel::from_urdf_file(
        scene.resolve(scene.robot.urdf), scene.robot.base_link, scene.robot.tip_link));
    LocationParameters tool = LocationParameters::Zero();
    tool << scene.robot.tool_xyz, scene.robot.tool_rpy;
    model->set_tool(location_to_transform(tool));
    ++inputs.robot_reads;
    inputs.model = std::move(model);
    inputs.robot_key = rk;
  }
  if (!inputs.demonstration || dk != inputs.demonstration_key) {
    inputs.demonstration.reset();
    ++inputs.demonstration_reads;
    inputs.demonstration = std::make_shared<const Demonstration>(
        load_demonstration(scene.resolve(scene.demonstration.file), scene.demonstration.options));
    inputs.demonstration_key = dk;
  }
  return assemble(scene, inputs.model, *inputs.demonstration);
}

namespace {

std::shared_ptr<Problem> assemble(const Scene& scene, std::shared_ptr<const RobotModel> model,
                                  const Demonstration& demo) {
  const std::string where = scene.path.empty() ? "scene" : scene.path;
  const Eigen::MatrixXd X_H = demo.position * scene.demonstration.scale.asDiagonal();
  // demonstration.time_scale stretches the prepared capture's clock; via-points keep their
  // phase of the motion (time * s) and ask for the slower speed (speed / s).
  const double time_scale = scene.demonstration.time_scale;
  const double dt = demo.dt() * time_scale;
  std::vector<ViaPoint> via_points = scene.via_points;
  for (ViaPoint& via : via_points) {
    if (via.phase) via.time = *via.phase * demo.duration();
    via.time *= time_scale;
    if (via.speed) *via.speed /= time_scale;
  }
  const int T = demo.samples();
  if (scene.shape.basis > T) {
    throw Error(where + ": shape.basis: expected at most " + std::to_string(T) +
                " basis functions (the demonstration's samples), got " +
                std::to_string(scene.shape.basis));
  }
  check_problem_size(where, T, scene.shape.basis, scene.optimizer.rollouts,
                     scene.optimizer.updates);
  GaussianBasis basis(T, scene.shape.basis, scene.shape.width);

  auto world = std::make_shared<CollisionWorld>();
  for (const Obstacle& o : scene.obstacles) {
    Obstacle placed = o;
    if (placed.type == Obstacle::Type::kMesh) placed.mesh = scene.resolve(o.mesh);
    world->add(placed);
  }
  CollisionSettings collision;
  collision.margin = scene.collision.margin;
  if (scene.collision.mode == Scene::Collision::Mode::kArm) {
    collision.mode = CollisionSettings::Mode::kArm;
    world->set_robot(model, scene.collision.capsules, scene.collision.self_collision);
  }
  for (size_t i = 0; i < scene.via_points.size(); ++i) {
    if (!scene.via_points[i].phase && scene.via_points[i].time > demo.duration() + 1e-9) {
      throw Error(where + ": via_points[" + std::to_string(i) +
                  "].time: expected a time within the " + std::to_string(demo.duration()) +
                  " s demonstration");
    }
  }
  // In "follow" and "fastest" the timing keeps the limits: the v4 term charges them in the
  // search only when the scene asks for it.
  CostWeights weights = scene.weights;
  if (!scene.v4_given && scene.timing.mode != TimingMode::kFixed) weights.v4 = 0.0;
  CostModel cost(weights, world, collision, via_points, dt, model);
  cost.set_joint_limits(joint_limits(*model, scene.limits, where + ": limits"),
                        scene.limits.charge_from);

  auto problem = std::make_shared<Problem>(model, X_H, dt, std::move(basis), std::move(cost));
  problem->theta0.theta_L << scene.location.xyz, scene.location.rpy;
  problem->theta0.theta_S = problem->basis.fit(X_H);
  problem->exploration.sigma_L = scene.location.sigma;
  problem->exploration.locked = scene.location.locked;
  problem->exploration.sigma_S = scene.shape.sigma;
  problem->exploration.clipped = scene.shape.clipped;
  for (const ViaPoint& via : problem->cost.via_points()) {
    if (!via.speed || scene.shape.speed_sigma <= 0.0 || T < 2) continue;
    const int t = problem->cost.step_at(via.time, T);
    problem->exploration.local.push_back(
        {static_cast<double>(t) / (T - 1), scene.shape.speed_sigma, 1.5});  // ~0.1 s a side
  }
  if (scene.optimizer.via_points == ViaPointHandling::kConstrain && scene.shape.sigma > 0.0) {
    // The metric: the noise's own covariance (eq. 8, with any local noise), unclipped. With
    // the clipped one, whose ends keep 90 % of the variance, the conditioned step is nearly a
    // rigid shift of the whole swing that the location cannot take back (golf_lwr4, seeds 1
    // and 2: mean deviation 12 cm, total 42 and 44); pinned at start and goal it is a bend
    // towards the via-point, and the location places the rest (3.6 cm, 13.3 and 13.6).
    ExplorationSettings metric = problem->exploration;
    metric.clipped = false;
    problem->via_projection = ViaPointProjection(
        problem->basis.Phi(), ExplorationNoise(problem->basis.N(), metric).shape_covariance(),
        problem->cost.via_points(), dt);
  }
  problem->ik_method = scene.ik.method;
  problem->ik.mode = scene.ik.mode;
  problem->ik.max_iterations = scene.ik.max_iterations;
  problem->ik.tolerance = scene.ik.tolerance;
  problem->ik.orientation_weight = scene.ik.orientation_weight;
  problem->ik.restarts = 0;
  problem->ik.seed = scene.optimizer.seed;
  problem->first_step_restarts = scene.ik.restarts;
  if (scene.ik.q0) {
    model->check_configuration(*scene.ik.q0, where + ": ik.q0");
    problem->q0 = *scene.ik.q0;
  } else {
    problem->q0 = Eigen::VectorXd::Zero(model->dof());
  }
  model->clamp(problem->q0);
  LocationParameters orientation = LocationParameters::Zero();
  orientation.tail<3>() = scene.ik.orientation_rpy;
  problem->orientation_D = location_to_transform(orientation).linear();
  problem->optimizer = scene.optimizer;
  problem->timing = scene.timing;
  // KDL NR_JL refuses position mode: say so with the scene's field.
  if (scene.ik.method == IkMethod::kKdlNrJl && scene.ik.mode != IkMode::kPose) {
    throw Error(where + ": ik.method: \"kdl-nrjl\" needs ik.mode \"pose\"");
  }
  return problem;
}

}  // namespace
}  // namespace isoemp
