#include "report/result_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/error.h"

namespace isoemp {
namespace {

// Numeric CSV rows after the header; each row must have `columns` values.
// The first `numeric` columns of every row are read as numbers (the rest are labels).
std::vector<std::vector<double>> read_table(const std::string& path, size_t columns,
                                            size_t numeric = 0) {
  if (numeric == 0) numeric = columns;
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open (not a results folder of isoemp run?)");
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    size_t index = 0;
    while (std::getline(s, cell, ',')) {
      if (index++ >= numeric) {
        row.push_back(0.0);
        continue;
      }
      try {
        size_t used = 0;
        row.push_back(std::stod(cell, &used));
        if (used != cell.size()) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        throw Error(path + ":" + std::to_string(number) + ": '" + cell + "' is not a number");
      }
      if (!std::isfinite(row.back())) {
        throw Error(path + ":" + std::to_string(number) + ": '" + cell +
                    "' is not a finite number");
      }
    }
    if (!line.empty() && line.back() == ',') row.push_back(0.0);  // an empty last label
    if (row.size() != columns) {
      throw Error(path + ":" + std::to_string(number) + ": expected " + std::to_string(columns) +
                  " values, got " + std::to_string(row.size()));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

Snapshot read_results(const std::string& dir, const Problem& problem) {
  const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  const int T = static_cast<int>(problem.X_H.rows());
  const int n = problem.model->dof();
  Snapshot s;
  {
    const std::string path = base + "summary.json";
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open (not a results folder of isoemp run?)");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) s.T_WD.matrix()(r, c) = j.at("T_WD").at(r).at(c).get<double>();
      }
      for (int i = 0; i < 6; ++i) s.theta.theta_L[i] = j.at("theta_L").at(i).get<double>();
      // The files hold the delivered result ("result"; older folders: the last, "final").
      const bool delivered = j.contains("result");
      s.update = j.at(delivered ? "result_update" : "updates").get<int>();
      s.cost.total = j.at(delivered ? "result" : "final").at("total").get<double>();
      s.converged = j.at("converged").get<bool>();
    } catch (const nlohmann::json::exception& e) {
      throw Error(path + ": not a summary written by isoemp run (" + e.what() + ")");
    }
  }
  s.q.resize(T, n);
  s.X_W.resize(T, 3);
  s.e.resize(T);
  if (std::ifstream(base + "path.csv")) {
    // The search's path on the demonstration's clock (joints.csv holds it retimed).
    const auto path = read_table(base + "path.csv", n + 5);
    if (static_cast<int>(path.size()) != T) {
      throw Error(base + "path.csv: expected " + std::to_string(T) +
                  " samples for this scene, got " + std::to_string(path.size()));
    }
    for (int t = 0; t < T; ++t) {
      for (int i = 0; i < n; ++i) s.q(t, i) = path[t][i + 1];
      for (int k = 0; k < 3; ++k) s.X_W(t, k) = path[t][n + 1 + k];
      s.e[t] = path[t][n + 4];
    }
    s.X_D = (s.X_W.rowwise() - s.T_WD.translation().transpose()) * s.T_WD.linear();
    return s;
  }
  // A folder from before the timing: joints.csv and trajectory.csv on the search's clock.
  const auto joints = read_table(base + "joints.csv", n + 1);
  const auto trajectory = read_table(base + "trajectory.csv", 13, 11);
  for (const auto& [name, rows] :
       {std::pair{"joints.csv", joints.size()}, std::pair{"trajectory.csv", trajectory.size()}}) {
    if (static_cast<int>(rows) != T) {
      throw Error(base + name + ": expected " + std::to_string(T) +
                  " samples for this scene, got " + std::to_string(rows));
    }
  }
  for (int t = 0; t < T; ++t) {
    for (int i = 0; i < n; ++i) s.q(t, i) = joints[t][i + 1];
    for (int k = 0; k < 3; ++k) s.X_W(t, k) = trajectory[t][4 + k];
    s.e[t] = trajectory[t][10];
  }
  s.X_D = (s.X_W.rowwise() - s.T_WD.translation().transpose()) * s.T_WD.linear();
  return s;
}

JointPath read_joint_path(const std::string& path, int dof) {
  const auto rows = read_table(path, dof + 1);
  if (rows.size() < 2) {
    throw Error(path + ": expected at least 2 samples, got " + std::to_string(rows.size()));
  }
  JointPath p;
  const Eigen::Index T = static_cast<Eigen::Index>(rows.size());
  p.t.resize(T);
  p.q.resize(T, dof);
  for (Eigen::Index t = 0; t < T; ++t) {
    p.t[t] = rows[t][0];
    for (int i = 0; i < dof; ++i) p.q(t, i) = rows[t][i + 1];
  }
  p.dt = (p.t[T - 1] - p.t[0]) / static_cast<double>(T - 1);
  for (Eigen::Index t = 1; t < T; ++t) {
    if (!(std::abs(p.t[t] - p.t[t - 1] - p.dt) <= 1e-6 * std::max(1.0, p.dt) + 1e-9)) {
      throw Error(path + ":" + std::to_string(t + 2) + ": t: expected evenly spaced times (step " +
                  std::to_string(p.dt) + " s)");
    }
  }
  return p;
}

}  // namespace isoemp
