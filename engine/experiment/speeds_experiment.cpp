// speeds (paper Fig. 11): the LWR4 with yaw locked; (a) location only, (b, c) a via-point at
// the ball asking for 50 % less and 50 % more horizontal speed than the demonstration.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dynamics/limits_verdict.h"
#include "experiment/experiment_list.h"
#include "experiment/gnuplot.h"
#include "kinematics/forward_kinematics.h"
#include "policy/location_transform.h"
#include "scene/problem_builder.h"

namespace isoemp {
namespace {

// (b, c): the path is time-indexed, so a speed at the ball means stretching or compressing
// the path around it, the weights there moving apart. Eq. 8's smooth noise moves
// neighbouring weights together (its speed at the ball varies by about 0.004 m/s per sample
// whatever N), so these cases add independent noise on the weights around the via time,
// and a finer basis keeps the stretch short (20 functions need about 30 cm of it).
constexpr int kSpeedBasis = 40;
constexpr double kSpeedSigma = 0.05;  // m, the weight at the via time
// Twice the weights and a speed to reach: the cost still falls steeply after the scene's 100
// updates, with IK error left at the top of the backswing.
constexpr int kSpeedUpdateFactor = 2;
// How (b, c) search. The paper's REPS keeps its full exploration to the end and hands back
// where its last step landed: the swing passes the ball by a few centimetres (the report
// shows it beside ours). CMA-ES narrows its own step size once it is near the optimum and
// delivers the best it saw, and then meets the ball within millimetres; but from the same
// initial guess it sometimes settles, like REPS, in a basin where part of the swing leaves
// the arm's reach (total cost about 10^3 against about 10). Starting it from a few seeds
// and keeping the lowest delivered cost (the search's own criterion, not the via miss)
// makes that unlikely. With the ball's position a constraint (optimizer.via_points
// "constrain", the default) every start of seeds 1-3 met the ball within 0.005 cm and both
// speeds within 0.3 %: the starts now only choose the lowest total (slower: 8.0 against 11.4).
constexpr int kSpeedStarts = 3;
constexpr double kViaGoalCm = 2.0;  // "hits the ball": the paper's robot does
void speed_search(OptimizerSettings& o) {
  o.method = UpdaterMethod::kCmaes;
  o.deliver = Delivery::kBest;
  o.via_points = ViaPointHandling::kConstrain;  // the default: the shape meets the ball
}

// The limits verdict of a run's result and the time scale that would make that path
// executable (the same path played slower, not searched again).
struct Executability {
  std::string verdict;
  bool executable = true;
  double time_scale = 1.0;
};
Executability executability(const Problem& p, const Snapshot& s) {
  const JointLimits& limits = p.cost.joint_limits();
  if (limits.empty()) return {"limits disabled", true, 1.0};
  const LimitsVerdict v = limits_verdict(*p.model, limits, s.q, p.dt);
  return {verdict_text(*p.model, v), v.executable,
          executable_time_scale(*p.model, limits, s.q, p.dt)};
}

Eigen::MatrixXd fk_path(const Problem& p, const Snapshot& s) {
  Eigen::MatrixXd X(s.q.rows(), 3);
  for (int t = 0; t < s.q.rows(); ++t) {
    X.row(t) = end_pose(*p.model, s.q.row(t).transpose()).translation().transpose();
  }
  return X;
}

}  // namespace

std::string run_speeds_experiment(const ExperimentContext& cx) {
  Scene base = cx.scene("golf_lwr4.json");
  base.location.locked[5] = true;  // yaw
  if (cx.options.quick) {
    base.optimizer.updates = 8;
    base.optimizer.rollouts = 8;
  }
  const int K = base.optimizer.updates;

  // (a) shape frozen: only where D sits may change.
  Scene a = base;
  a.shape.sigma = 0.0;
  const IsoempRun ra = run_isoemp(a, cx.options.threads);
  const Eigen::Vector3d offset =
      100 * (ra.result->T_WD.translation() - ra.history.front()->T_WD.translation());
  const double a_err = ra.result->e.mean();
  cx.picture(*ra.problem, *ra.result, "location_only");
  std::vector<Executability> exec = {executability(*ra.problem, *ra.result)};

  // (b, c) the demonstration's horizontal speed at the ball, placed in W as the initial guess.
  const Problem& p0 = *ra.problem;
  // On the robot's clock: the scene's demonstration.time_scale stretches the via-point's time.
  const double via_time = p0.cost.via_points().at(0).time;
  const int t_via = p0.cost.step_at(via_time, static_cast<int>(p0.X_H.rows()));
  const Eigen::Isometry3d T0 = location_to_transform(p0.theta0.theta_L);
  const Eigen::MatrixXd X_H_W =
      (p0.X_H * T0.linear().transpose()).rowwise() + T0.translation().transpose();
  const double demo_speed = p0.cost.horizontal_speed(X_H_W, t_via);

  const std::vector<std::string> cases = {"slower", "faster"};
  const std::vector<double> factors = {0.5, 1.5};
  std::vector<double> target, reached, err;
  std::ostringstream profile;
  profile << "# t demo slower faster\n";
  std::vector<Eigen::MatrixXd> paths;
  std::vector<double> commanded, via_miss;
  // Per case: the paper's search for comparison, and every start of ours.
  std::vector<double> paper_miss, paper_reached, paper_total;
  std::vector<std::vector<double>> start_total(cases.size()), start_miss(cases.size()),
      start_reached(cases.size());
  std::vector<std::uint64_t> chosen_seed;
  std::vector<double> chosen_total;
  std::vector<int> chosen_update;
  for (size_t i = 0; i < cases.size(); ++i) {
    Scene s = base;
    s.shape.basis = kSpeedBasis;
    s.optimizer.updates = kSpeedUpdateFactor * K;
    // A scene's via-point speed is on the capture's clock (build_problem divides it by the
    // time scale); the targets below are on the robot's.
    s.via_points[0].speed = factors[i] * demo_speed * base.demonstration.time_scale;
    s.shape.speed_sigma = kSpeedSigma;  // build_problem adds the local noise at the via time
    target.push_back(factors[i] * demo_speed);
    // What a run delivers at the ball, on the robot's FK path.
    struct AtBall {
      Eigen::MatrixXd path;
      double reached, miss_cm;
    };
    const auto at_ball = [&](const IsoempRun& run) {
      AtBall b{fk_path(*run.problem, *run.result), 0.0, 0.0};
      b.reached = run.problem->cost.horizontal_speed(b.path, t_via);
      b.miss_cm = 100 * (b.path.row(t_via).transpose() - s.via_points[0].position).norm();
      return b;
    };
    {
      const IsoempRun paper = run_isoemp(s, cx.options.threads);  // paper_search (cx.scene)
      const AtBall b = at_ball(paper);
      paper_miss.push_back(b.miss_cm);
      paper_reached.push_back(b.reached);
      paper_total.push_back(paper.result->cost.total);
    }
    speed_search(s.optimizer);
    IsoempRun run;
    AtBall best;
    std::uint64_t seed = cx.options.seed;
    for (int j = 0; j < kSpeedStarts; ++j) {
      s.optimizer.seed = cx.options.seed + j;
      IsoempRun start = run_isoemp(s, cx.options.threads);
      const AtBall b = at_ball(start);
      start_total[i].push_back(start.result->cost.total);
      start_miss[i].push_back(b.miss_cm);
      start_reached[i].push_back(b.reached);
      if (j == 0 || start.result->cost.total < run.result->cost.total) {
        run = std::move(start);
        best = b;
        seed = s.optimizer.seed;
      }
    }
    const Snapshot& last = *run.result;
    chosen_seed.push_back(seed);
    chosen_total.push_back(last.cost.total);
    chosen_update.push_back(last.update);
    paths.push_back(best.path);
    reached.push_back(best.reached);
    commanded.push_back(run.problem->cost.horizontal_speed(last.X_W, t_via));
    via_miss.push_back(best.miss_cm);
    err.push_back(last.e.mean());
    exec.push_back(executability(*run.problem, last));
    cx.picture(*run.problem, last, cases[i]);
  }
  for (int t = 0; t < X_H_W.rows(); ++t) {
    profile << t * p0.dt << " " << p0.cost.horizontal_speed(X_H_W, t) << " "
            << p0.cost.horizontal_speed(paths[0], t) << " " << p0.cost.horizontal_speed(paths[1], t)
            << "\n";
  }

  nlohmann::json r;
  r["offset_cm"] = {offset.x(), offset.y(), offset.z()};
  r["location_only_mean_ik_error_m"] = a_err;
  r["cases"] = cases;
  r["demo_speed"] = demo_speed;
  r["speed_target"] = target;
  r["speed_reached"] = reached;
  r["speed_commanded"] = commanded;
  r["via_miss_cm"] = via_miss;
  r["via_goal_cm"] = kViaGoalCm;
  r["via_met"] = nlohmann::json::array();
  for (double m : via_miss) r["via_met"].push_back(m <= kViaGoalCm);
  r["speed_search"] = "cma-es";
  r["speed_deliver"] = "best";
  r["speed_starts"] = kSpeedStarts;
  r["speed_start_seeds"] = nlohmann::json::array();
  for (int j = 0; j < kSpeedStarts; ++j) r["speed_start_seeds"].push_back(cx.options.seed + j);
  r["speed_start_total"] = start_total;
  r["speed_start_via_miss_cm"] = start_miss;
  r["speed_start_reached"] = start_reached;
  r["speed_seed"] = chosen_seed;
  r["speed_total"] = chosen_total;
  r["speed_result_update"] = chosen_update;
  r["paper_search_via_miss_cm"] = paper_miss;
  r["paper_search_speed_reached"] = paper_reached;
  r["paper_search_total"] = paper_total;
  r["speed_basis"] = kSpeedBasis;
  r["speed_local_sigma_m"] = kSpeedSigma;
  r["mean_ik_error_m"] = err;
  r["paper_offset_cm"] = {68.8, -0.3, 47.0};
  r["updates"] = K;
  r["speed_updates"] = kSpeedUpdateFactor * K;
  r["rollouts"] = base.optimizer.rollouts;
  r["seed"] = cx.options.seed;
  r["quick"] = cx.options.quick;
  r["limits_cases"] = {"location_only", "slower", "faster"};
  r["limits_verdict"] = nlohmann::json::array();
  r["executable"] = nlohmann::json::array();
  r["executable_time_scale"] = nlohmann::json::array();
  for (const Executability& e : exec) {
    r["limits_verdict"].push_back(e.verdict);
    r["executable"].push_back(e.executable);
    r["executable_time_scale"].push_back(std::isfinite(e.time_scale) ? nlohmann::json(e.time_scale)
                                                                     : nlohmann::json(nullptr));
  }
  std::ostringstream csv;
  csv << "case,speed_target,speed_reached,speed_commanded,via_miss_cm,mean_ik_error_m,executable,"
         "executable_time_scale\n";
  for (size_t i = 0; i < cases.size(); ++i) {
    csv << cases[i] << "," << target[i] << "," << reached[i] << "," << commanded[i] << ","
        << via_miss[i] << "," << err[i] << "," << (exec[i + 1].executable ? "true" : "false") << ","
        << exec[i + 1].time_scale << "\n";
  }
  cx.write("speeds.csv", csv.str());
  cx.write("speed_profile.csv", profile.str());
  plot_png(
      cx.path("speed_profile.png"),
      "set title 'horizontal speed of the robot (FK) and of the demonstration'\n"
      "set xlabel 't [s]'\nset ylabel 'speed [m/s]'\nset key top left\n"
      "set arrow from " +
          std::to_string(via_time) + ", graph 0 to " + std::to_string(via_time) +
          ", graph 1 nohead dt 2\n"
          "plot 'p.dat' u 1:2 w l lw 2 lc rgb '#999999' t 'demonstration', '' u 1:3 w l lw 2 "
          "lc rgb '#1f4e9c' t '50 % slower', '' u 1:4 w l lw 2 lc rgb '#c0392b' t '50 % faster'",
      {{"p.dat", profile.str()}});

  std::ostringstream md, table;
  md << "# speeds: where and how fast (paper Fig. 11)\n\n"
     << "Case (a): " << kPaperSearchNote << " Cases (b, c) search otherwise (below).\n\n"
     << "LWR4 (golf_lwr4 scene: table, column, via-point at the ball) with yaw locked, " << K
     << " updates of " << base.optimizer.rollouts << " roll-outs"
     << (cx.options.quick ? " (--quick)" : "") << ".\n\n"
     << "(a) shape frozen (sigma_S = 0), location only: frame D moved by [" << fmt(offset.x(), 1)
     << ", " << fmt(offset.y(), 1) << ", " << fmt(offset.z(), 1)
     << "] cm from the initial guess (paper: [68.8, -0.3, 47.0] cm for its own setup and initial "
        "guess, so only the fact that the location alone absorbs the mismatch compares); mean IK "
        "error "
     << fmt(a_err, 4) << " m.\n\n"
     << "(b, c) the demonstration passes the ball at " << fmt(demo_speed, 2)
     << " m/s horizontally; a via-point asks for 50 % less and more. These two cases run "
     << kSpeedUpdateFactor * K << " updates with " << kSpeedBasis
     << " basis functions and, on top of eq. 8's smooth noise, independent noise "
     << "on the weights around the via time (std-dev " << kSpeedSigma << " m at its centre, "
     << "a window of 1.5 centre spacings): the path is time-indexed, so a "
     << "speed means stretching it there, and the smooth noise alone moves neighbouring weights "
     << "together (with it the speed hardly left the demonstration's).\n\n"
     << "**Search of (b, c):** CMA-ES (`optimizer.method` \"cma-es\", deliver \"best\"), started "
        "from "
     << kSpeedStarts << " seeds (" << cx.options.seed << " to "
     << cx.options.seed + kSpeedStarts - 1
     << "), keeping the start with the lowest delivered total cost. Why: the paper's REPS "
        "(fixed exploration, deliver \"last\", the last columns below, same scene and budget) "
        "keeps moving theta by its full sigma (2 cm on the location) to the end and hands back "
        "where its last step landed, so the swing passes beside the ball; CMA-ES shrinks its own "
        "step size near the optimum and delivers the best it saw. From the same initial guess "
        "a start sometimes settles where part of the swing leaves the arm's reach (a total "
        "cost in the hundreds or thousands against about 10, table of starts below), hence "
        "the few seeds. The weights stay the scene's (v3 = "
     << fmt(base.weights.v3, 0)
     << " per m and per m/s): once the search converges they are enough. Reached is measured "
        "on the robot's FK path, commanded on the adapted trajectory X_W (which the cost "
        "sees):\n\n"
     << "| case | target [m/s] | reached [m/s] | commanded [m/s] | ball missed by [cm] | mean IK "
        "error [m] | paper's REPS: reached [m/s] | missed by [cm] |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  table << "speeds  offset cm [" << fmt(offset.x(), 1) << ", " << fmt(offset.y(), 1) << ", "
        << fmt(offset.z(), 1) << "] (paper [68.8, -0.3, 47.0])\n"
        << "        demo " << fmt(demo_speed, 2) << " m/s; (b, c): CMA-ES, best of " << kSpeedStarts
        << " seeds\n";
  double worst = 0.0;
  for (size_t i = 0; i < cases.size(); ++i) {
    md << "| " << cases[i] << " | " << fmt(target[i], 2) << " | " << fmt(reached[i], 2) << " | "
       << fmt(commanded[i], 2) << " | " << fmt(via_miss[i], 1) << " | " << fmt(err[i], 4) << " | "
       << fmt(paper_reached[i], 2) << " | " << fmt(paper_miss[i], 1) << " |\n";
    table << "        " << cases[i] << " target " << fmt(target[i], 2) << " reached "
          << fmt(reached[i], 2) << " m/s, ball missed by " << fmt(via_miss[i], 1)
          << " cm (paper's REPS " << fmt(paper_miss[i], 1) << " cm), IK error " << fmt(err[i], 4)
          << " m\n";
    worst = std::max(worst, std::abs(reached[i] - target[i]) / target[i]);
  }
  md << "\nThe starts (delivered total cost, ball missed by [cm], reached speed [m/s]; the "
        "chosen one in bold):\n\n| case |";
  for (int j = 0; j < kSpeedStarts; ++j) md << " seed " << cx.options.seed + j << " |";
  md << "\n| --- |";
  for (int j = 0; j < kSpeedStarts; ++j) md << " --- |";
  md << "\n";
  for (size_t i = 0; i < cases.size(); ++i) {
    md << "| " << cases[i] << " |";
    for (int j = 0; j < kSpeedStarts; ++j) {
      const bool chosen = cx.options.seed + j == chosen_seed[i];
      const std::string cell = fmt(start_total[i][j], 1) + ", " + fmt(start_miss[i][j], 1) +
                               " cm, " + fmt(start_reached[i][j], 2);
      md << " " << (chosen ? "**" + cell + "**" : cell) << " |";
    }
    md << "\n";
  }
  const bool ordered = reached[0] < demo_speed && demo_speed < reached[1];
  const bool met = via_miss[0] <= kViaGoalCm && via_miss[1] <= kViaGoalCm;
  md << "\n![speed](speed_profile.png)\n\nThe paper reaches both speeds with small IK errors "
        "and its robot hits the ball. "
     << "Here the reached speeds are " << (ordered ? "" : "not ")
     << "ordered slower < demonstration < faster, the farther one " << fmt(100 * worst, 1)
     << " % off its target, with a mean IK error of at most " << fmt(std::max(err[0], err[1]), 4)
     << " m, and the swing passes the ball within " << fmt(std::max(via_miss[0], via_miss[1]), 1)
     << " cm (" << (met ? "within" : "NOT within") << " the " << fmt(kViaGoalCm, 0)
     << " cm goal; the paper's REPS: " << fmt(std::max(paper_miss[0], paper_miss[1]), 1)
     << " cm). The ball's position is a via-point too, weighted like the speed (v3 per m and per "
        "m/s).\n\n"
        "Solutions: ![a](location_only.png) ![b](slower.png) ![c](faster.png)\n";
  md << "\n## Could the robot execute them?\n\n"
        "The paper's real LWR4 executed its swings. Ours are judged against the URDF's joint "
        "velocity, acceleration (the stated rule) and effort limits (summary.json \"limits\"), "
        "with the limits term v4 = "
     << fmt(base.weights.v4, 4) << " in the cost and demonstration.time_scale "
     << fmt(base.demonstration.time_scale, 2)
     << ". The last column is the time scale that would make the same path executable "
        "(played that many times slower; below 1: it could go faster).\n\n"
        "| case | verdict | executable | time scale needed |\n| --- | --- | --- | --- |\n";
  const char* names[] = {"location only", "slower", "faster"};
  for (size_t i = 0; i < exec.size(); ++i) {
    md << "| " << names[i] << " | " << exec[i].verdict << " | "
       << (exec[i].executable ? "yes" : "no") << " | "
       << (std::isfinite(exec[i].time_scale) ? fmt(exec[i].time_scale, 2) : "none") << " |\n";
    table << "        " << names[i] << ": " << exec[i].verdict << " (time scale needed "
          << (std::isfinite(exec[i].time_scale) ? fmt(exec[i].time_scale, 2) : "none") << ")\n";
  }
  cx.write("report.md", md.str());
  cx.write("results.json", r.dump(2) + "\n");
  return table.str();
}

}  // namespace isoemp
