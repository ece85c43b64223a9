// _isoemp: the engine for Python (pybind11). Thin: converts numpy and dicts, calls the
// engine; the package isoemp/__init__.py adds Scene and Result around it.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <optional>

#include "common/error.h"
#include "demonstration/demonstration_loader.h"
#include "ik/ik_solver.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/robot_model.h"
#include "optim/isoemp_optimizer.h"
#include "report/atomic_file.h"
#include "report/joint_path_csv.h"
#include "report/result_writer.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"

namespace py = pybind11;
using namespace isoemp;

namespace {

py::dict breakdown(const CostBreakdown& c) {
  py::dict d;
  d["total"] = c.total;
  d["ik"] = c.ik;
  d["dissimilarity"] = c.dissimilarity;
  d["collision"] = c.collision;
  d["via_point"] = c.via_point;
  d["joint_acceleration"] = c.joint_acceleration;
  d["limits"] = c.limits;
  return d;
}

Eigen::Matrix4d matrix(const Eigen::Isometry3d& T) { return T.matrix(); }

// The search, as `isoemp run` runs it; the GIL is released while it runs and taken back only
// for the callback, which may return False to stop.
py::dict run(const std::string& scene_json, const std::string& scene_path,
             std::optional<int> updates, std::optional<int> rollouts,
             std::optional<std::uint64_t> seed, int threads, const std::string& out,
             const std::function<py::object(int, py::dict)>& on_update) {
  Scene scene = parse_scene(scene_json, scene_path);
  if (seed) scene.optimizer.seed = *seed;
  if (updates) {
    if (*updates < 0)
      throw Error("updates: expected a number >= 0, got " + std::to_string(*updates));
    scene.optimizer.updates = *updates;
  }
  if (rollouts) {
    if (*rollouts < 2)
      throw Error("rollouts: expected a number >= 2, got " + std::to_string(*rollouts));
    scene.optimizer.rollouts = *rollouts;
  }
  std::shared_ptr<Problem> problem;
  std::unique_ptr<IsoempOptimizer> optimizer;
  double seconds = 0.0;
  bool stopped = false;
  {
    py::gil_scoped_release release;
    problem = build_problem(scene);
    const auto start = std::chrono::steady_clock::now();
    optimizer = std::make_unique<IsoempOptimizer>(problem, threads);
    size_t reported = 0;
    bool more = true;
    while (more && !stopped) {
      more = optimizer->step();
      if (!on_update) continue;
      const auto& history = optimizer->history();
      py::gil_scoped_acquire acquire;
      for (; reported < history.size() && !stopped; ++reported) {
        const py::object answer =
            on_update(history[reported]->update, breakdown(history[reported]->cost));
        stopped = answer.is(py::bool_(false));
      }
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!out.empty()) {
      write_results(out, {scene, *problem, optimizer->history(), *optimizer->result(), seconds});
    }
  }
  const auto& history = optimizer->history();
  const Snapshot& result = *optimizer->result();
  const DeliveredTrajectory delivered = deliver(*problem, result);
  const RunRecord record{scene, *problem, history, result, seconds, &delivered};
  py::dict r;
  const Eigen::Index T = result.q.rows();
  // t and q as joints.csv holds them (the delivered timing); the search's path beside them.
  const Eigen::Index K = delivered.timing.q.rows();
  r["t"] = Eigen::VectorXd(Eigen::VectorXd::LinSpaced(K, 0.0, delivered.timing.dt * (K - 1)));
  r["q"] = delivered.timing.q;
  r["path_t"] = Eigen::VectorXd(Eigen::VectorXd::LinSpaced(T, 0.0, problem->dt * (T - 1)));
  r["path_q"] = result.q;
  r["X_W"] = result.X_W;
  r["X_D"] = result.X_D;
  r["X_H"] = problem->X_H;
  r["e"] = result.e;
  r["T_WD"] = matrix(result.T_WD);
  r["initial"] = breakdown(history.front()->cost);
  r["result"] = breakdown(result.cost);
  r["summary_json"] = summary_json(record);
  r["stopped"] = stopped;
  std::vector<std::string> names;
  for (const Joint& j : problem->model->joints()) names.push_back(j.name);
  r["joint_names"] = names;
  Eigen::MatrixXd costs(static_cast<Eigen::Index>(history.size()), 9);
  for (size_t k = 0; k < history.size(); ++k) {
    const CostBreakdown& c = history[k]->cost;
    costs.row(static_cast<Eigen::Index>(k)) << history[k]->update, c.total, c.ik, c.dissimilarity,
        c.collision, c.via_point, c.joint_acceleration, c.limits, history[k]->seconds;
  }
  r["costs"] = costs;
  return r;
}

RobotModel robot(const std::string& urdf, const std::string& base, const std::string& tip) {
  return RobotModel::from_urdf_file(urdf, base, tip);
}

py::object fk(const std::string& urdf, const Eigen::MatrixXd& q, bool many, const std::string& base,
              const std::string& tip) {
  const RobotModel model = robot(urdf, base, tip);
  if (!many) {
    const Eigen::VectorXd v = q.reshaped();
    model.check_configuration(v, "q");
    return py::cast(matrix(end_pose(model, v)));
  }
  if (q.cols() != model.dof()) {
    throw Error("q: expected " + std::to_string(model.dof()) + " columns (one per joint), got " +
                std::to_string(q.cols()));
  }
  std::vector<Eigen::Matrix4d> poses;
  for (Eigen::Index t = 0; t < q.rows(); ++t) {
    const Eigen::VectorXd v = q.row(t).transpose();
    model.check_configuration(v, "q row " + std::to_string(t));
    poses.push_back(matrix(end_pose(model, v)));
  }
  return py::cast(poses);
}

py::dict ik(const std::string& urdf, const Eigen::Vector3d& position,
            std::optional<Eigen::Vector3d> rpy, std::optional<Eigen::VectorXd> seed,
            const std::string& base, const std::string& tip, const std::string& method,
            double tolerance, int max_iterations, int restarts, double orientation_weight) {
  const RobotModel model = robot(urdf, base, tip);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = position;
  IkOptions options;
  options.tolerance = tolerance;
  options.max_iterations = max_iterations;
  options.restarts = restarts;
  options.orientation_weight = orientation_weight;
  options.mode = IkMode::kPosition;
  if (rpy) {
    const Eigen::Vector3d r = *rpy;
    target.linear() = (Eigen::AngleAxisd(r[2], Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(r[1], Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(r[0], Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    options.mode = IkMode::kPose;
  }
  Eigen::VectorXd start = Eigen::VectorXd::Zero(model.dof());
  if (seed) {
    start = *seed;
    model.check_configuration(start, "seed");
  }
  model.clamp(start);
  const auto solver = make_ik_solver(ik_method_from_name(method, "method"), model, options);
  const IkResult result = solver->solve(target, start);
  py::dict d;
  d["q"] = result.q;
  d["error"] = result.error_norm;
  d["iterations"] = result.iterations;
  d["converged"] = result.converged;
  return d;
}

py::tuple retime_path(const Eigen::VectorXd& t, const Eigen::MatrixXd& q, const std::string& urdf,
                      const std::string& mode, const std::string& base, const std::string& tip,
                      double rate, int grid, bool torque, double velocity_scale,
                      std::optional<double> acceleration, std::optional<double> jerk) {
  const RobotModel model = robot(urdf, base, tip);
  if (q.cols() != model.dof()) {
    throw Error("retime: q: expected " + std::to_string(model.dof()) +
                " columns (the chain's joints), got " + std::to_string(q.cols()));
  }
  if (t.size() != q.rows() || t.size() < 2) {
    throw Error("retime: t: expected one time per row of q (at least 2), got " +
                std::to_string(t.size()) + " for " + std::to_string(q.rows()) + " rows");
  }
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]) || !q.row(k).allFinite())
      throw Error("retime: row " + std::to_string(k) + ": expected finite numbers");
    if (k > 0 && !(t[k] > t[k - 1]))
      throw Error("retime: t[" + std::to_string(k) + "]: expected increasing times");
  }
  LimitSettings limits;
  limits.velocity_scale = velocity_scale;
  if (jerk) {
    if (!(*jerk > 0.0) || !std::isfinite(*jerk))
      throw Error("retime: jerk: expected a number > 0, got " + std::to_string(*jerk));
    limits.jerk = {*jerk};
  }
  if (acceleration) {
    if (*acceleration <= 0.0)
      limits.acceleration_none = true;
    else
      limits.acceleration = {*acceleration};
  }
  TimingSettings s;
  if (mode == "follow")
    s.mode = TimingMode::kFollow;
  else if (mode == "fastest")
    s.mode = TimingMode::kFastest;
  else if (mode == "fixed")
    s.mode = TimingMode::kFixed;
  else
    throw Error("retime: mode: expected follow, fastest or fixed, got '" + mode + "'");
  s.rate = rate;
  s.grid = grid;
  s.torque = torque;
  double dt = 0.0;
  const Eigen::MatrixXd even = TimedJointPath{t, q}.uniform(dt);
  const Retiming r = retime(even, dt, model, joint_limits(model, limits, "retime"), s);
  const Eigen::VectorXd times =
      Eigen::VectorXd::LinSpaced(r.q.rows(), 0.0, r.dt * (r.q.rows() - 1));
  return py::make_tuple(times, r.q);
}

template <class T>
T option(const py::handle& value, const std::string& key) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw Error("load_demonstration: " + key + ": expected a " +
                (std::is_same_v<T, std::string> ? "string" : "number") + ", got " +
                std::string(py::str(value)));
  }
}

py::tuple load_demo(const std::string& path, const py::dict& options) {
  DemonstrationOptions o;
  for (const auto& [k, v] : options) {
    const std::string key = py::str(k);
    if (key == "format")
      o.format = option<std::string>(v, key);
    else if (key == "marker")
      o.markers = {option<std::string>(v, key)};
    else if (key == "markers")
      o.markers = option<std::vector<std::string>>(v, key);
    else if (key == "joint")
      o.joint = option<std::string>(v, key);
    else if (key == "up_axis")
      o.up_axis = option<std::string>(v, key);
    else if (key == "units")
      o.units = option<std::string>(v, key);
    else if (key == "rate")
      o.rate = option<double>(v, key);
    else if (key == "origin")
      o.origin = option<std::string>(v, key);
    else if (key == "max_gap")
      o.max_gap = option<double>(v, key);
    else if (key == "smooth")
      o.smooth = option<int>(v, key);
    else if (key == "trim") {
      const auto ab = option<std::pair<double, double>>(v, key + " (start, end) in seconds");
      o.trim.start = ab.first;
      o.trim.end = ab.second;
    } else if (key == "resample_samples")
      o.resample.samples = option<int>(v, key);
    else if (key == "resample_rate")
      o.resample.rate = option<double>(v, key);
    else
      throw Error("load_demonstration: unknown option '" + key +
                  "' (format, marker, markers, joint, up_axis, units, rate, trim, "
                  "resample_samples, resample_rate, max_gap, smooth, origin)");
  }
  const Demonstration d = load_demonstration(path, o);
  return py::make_tuple(d.t, d.position);
}

}  // namespace

PYBIND11_MODULE(_isoemp, m) {
  m.doc() =
      "isoemp's engine, the compiled half of the isoemp package: the package's Scene, run, fk, ik "
      "and load_demonstration call these with the scene as JSON text. Use the package.";
  py::register_exception<Error>(m, "Error", PyExc_ValueError).attr("__doc__") =
      "Bad input (a file, a field, a value): the one line the CLI prints, naming the file, the "
      "line or JSON path and what was expected. A ValueError.";
  m.def(
      "scene_json", [](const std::string& path) { return scene_to_json(load_scene(path)); },
      py::arg("path"),
      "The scene file at `path` as JSON text, every default filled in and file paths made "
      "absolute (as results/NAME/scene.json holds it). Raises Error for a bad scene.");
  m.def(
      "check_scene",
      [](const std::string& text, const std::string& path) {
        return scene_to_json(parse_scene(text, path));
      },
      py::arg("text"), py::arg("path"),
      "Parses scene JSON `text` as if read from `path` (relative paths resolve from its folder) "
      "and returns it with the defaults filled in; raises Error naming the JSON path of anything "
      "wrong.");
  m.def(
      "save_scene",
      [](const std::string& text, const std::string& from, const std::string& to) {
        const std::string saved = scene_to_json(relocated(parse_scene(text, from), to));
        write_file_atomically(to, saved);
        return saved;
      },
      py::arg("text"), py::arg("from_path"), py::arg("to_path"),
      "Writes scene JSON `text` (read as from `from_path`) to `to_path` atomically, its relative "
      "file paths rewritten to point at the same files from there; returns the text written.");
  m.def("run", &run, py::arg("scene_json"), py::arg("scene_path"), py::arg("updates"),
        py::arg("rollouts"), py::arg("seed"), py::arg("threads"), py::arg("out"),
        py::arg("on_update"),
        "Runs the ISOEMP search of the scene (JSON text, read as from scene_path) as `isoemp run` "
        "does, without the GIL; updates, rollouts, seed override the scene's (None: as the scene "
        "says), threads <= 0: one per core, out: also write the results folder there (\"\": "
        "none). on_update(k, cost) is called with the GIL after each update; False stops the "
        "search. Returns a dict of numpy arrays (t, q, X_W, X_D, X_H, e, T_WD), the costs and "
        "summary.json's text, as isoemp.Result reads it (t, q: the delivered timing; path_t, "
        "path_q: the search's path).");
  m.def("fk", &fk, py::arg("urdf"), py::arg("q"), py::arg("many"), py::arg("base"), py::arg("tip"),
        "Forward kinematics of the URDF's chain (base, tip: \"\" for the defaults): the tip frame "
        "in the base frame as a 4 x 4 matrix for one configuration q (many False), else one per "
        "row of q (T x n). Joint values in radians or metres.");
  m.def("ik", &ik, py::arg("urdf"), py::arg("position"), py::arg("rpy"), py::arg("seed"),
        py::arg("base"), py::arg("tip"), py::arg("method"), py::arg("tolerance"),
        py::arg("max_iterations"), py::arg("restarts"), py::arg("orientation_weight"),
        "Inverse kinematics as `isoemp ik`: the chain's joint values reaching `position` [m] in "
        "the base frame (with rpy [rad]: the pose, R = Rz(y) Ry(p) Rx(r)); returns {\"q\", "
        "\"error\", \"iterations\", \"converged\"}.");
  m.def("load_demonstration", &load_demo, py::arg("path"), py::arg("options"),
        "A capture (CSV, TRC, C3D, BVH) prepared as a scene's demonstration block with these "
        "options would be: (t [s, from 0], X [m, T x 3, z up]).");
  m.def("retime", &retime_path, py::arg("t"), py::arg("q"), py::arg("urdf"), py::arg("mode"),
        py::arg("base"), py::arg("tip"), py::arg("rate"), py::arg("grid"), py::arg("torque"),
        py::arg("velocity_scale"), py::arg("acceleration"), py::arg("jerk"),
        "A joint path (t [s], q: T x n) timed within the URDF chain's limits as `isoemp retime "
        "--joints` does: mode follow, fastest or fixed; rate [Hz] (0: the path's own), grid "
        "(0: the default), acceleration (None: 5 x velocity; <= 0: none), jerk (None: none). "
        "Returns (t, q).");
}
