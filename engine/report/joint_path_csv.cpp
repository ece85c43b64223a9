#include "report/joint_path_csv.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "common/error.h"
#include "common/text_file.h"

namespace isoemp {
namespace {

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) {
    const size_t a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string joint_list(const RobotModel& model) {
  std::string list;
  for (const Joint& j : model.joints()) list += (list.empty() ? "" : ", ") + j.name;
  return list;
}

}  // namespace

TimedJointPath parse_joint_path_csv(const std::string& text, const std::string& source,
                                    const RobotModel& model) {
  std::stringstream in(text);
  std::string line;
  int number = 0;
  // The header: t, then each chain joint once.
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") != std::string::npos) break;
  }
  const std::vector<std::string> header = cells(line);
  const std::string at_header = source + ":" + std::to_string(std::max(number, 1)) + ": ";
  if (header.empty() || header[0] != "t") {
    throw Error(at_header + "expected a header 't," + joint_list(model) +
                "' (t, then one column per joint)");
  }
  const int n = model.dof();
  std::vector<int> column_joint(header.size(), -1);
  std::vector<int> joint_column(n, -1);
  for (size_t c = 1; c < header.size(); ++c) {
    int found = -1;
    for (int j = 0; j < n; ++j) found = model.joints()[j].name == header[c] ? j : found;
    if (found < 0) {
      throw Error(at_header + "column '" + header[c] + "': not a joint of the chain " +
                  model.base_link() + " -> " + model.tip_link() + " (" + joint_list(model) + ")");
    }
    if (joint_column[found] >= 0) throw Error(at_header + "column '" + header[c] + "' twice");
    joint_column[found] = static_cast<int>(c);
    column_joint[c] = found;
  }
  for (int j = 0; j < n; ++j) {
    if (joint_column[j] < 0)
      throw Error(at_header + "no column for joint '" + model.joints()[j].name + "'");
  }
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string at = source + ":" + std::to_string(number) + ": ";
    const std::vector<std::string> row = cells(line);
    if (row.size() != header.size()) {
      throw Error(at + "expected " + std::to_string(header.size()) + " values, got " +
                  std::to_string(row.size()));
    }
    Eigen::VectorXd values(n);
    double time = 0.0;
    for (size_t c = 0; c < row.size(); ++c) {
      double v = 0.0;
      try {
        size_t used = 0;
        v = std::stod(row[c], &used);
        if (used != row[c].size()) throw std::invalid_argument(row[c]);
      } catch (const std::exception&) {
        throw Error(at + header[c] + ": '" + row[c] + "' is not a number");
      }
      if (!std::isfinite(v)) throw Error(at + header[c] + ": '" + row[c] + "' is not finite");
      if (c == 0) {
        time = v;
      } else {
        values[column_joint[c]] = v;
      }
    }
    if (!t.empty() && !(time > t.back())) {
      throw Error(at + "t: expected a time after the previous " + std::to_string(t.back()) +
                  " s, got " + row[0]);
    }
    t.push_back(time);
    q.push_back(values);
  }
  if (t.size() < 2) {
    throw Error(source + ": expected at least 2 samples, got " + std::to_string(t.size()));
  }
  TimedJointPath p;
  p.t = Eigen::Map<const Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size()));
  p.q.resize(static_cast<Eigen::Index>(q.size()), n);
  for (size_t k = 0; k < q.size(); ++k) p.q.row(static_cast<Eigen::Index>(k)) = q[k].transpose();
  return p;
}

TimedJointPath read_joint_path_csv(const std::string& path, const RobotModel& model) {
  return parse_joint_path_csv(read_file_text(path), path, model);
}

Eigen::MatrixXd TimedJointPath::uniform(double& dt) const {
  const Eigen::Index T = t.size();
  dt = (t[T - 1] - t[0]) / static_cast<double>(T - 1);
  bool even = true;
  for (Eigen::Index k = 1; k < T && even; ++k) even = std::abs(t[k] - t[k - 1] - dt) <= 1e-9;
  if (even) return q;
  Eigen::MatrixXd out(T, q.cols());
  Eigen::Index i = 0;
  for (Eigen::Index k = 0; k < T; ++k) {
    const double time = t[0] + k * dt;
    while (i + 2 < T && t[i + 1] <= time) ++i;
    const double w = std::clamp((time - t[i]) / (t[i + 1] - t[i]), 0.0, 1.0);
    out.row(k) = (1.0 - w) * q.row(i) + w * q.row(i + 1);
  }
  return out;
}

}  // namespace isoemp
