#include "report/ros_joint_trajectory.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string_view>

namespace isoemp {

std::string yaml_float(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (v == 0.0) return std::signbit(v) ? "-0.0" : "0.0";
  // The fewest significant digits that read back to v (std::to_chars' shortest form: a
  // printf-and-strtod search per number was most of the time of writing a result), then
  // Python's layout: fixed for decimal exponents -4 .. 15, else d.ddde+XX; PyYAML wants a
  // point in either.
  char buffer[40];
  const char* end =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::scientific).ptr;
  const std::string_view e(buffer, static_cast<size_t>(end - buffer));
  const size_t epos = e.find('e');
  int exponent = 0;
  std::from_chars(e.data() + epos + (e[epos + 1] == '+' ? 2 : 1), e.data() + e.size(), exponent);
  std::string mantissa(e.substr(0, epos));  // [-]d[.ddd]
  const size_t point = mantissa.find('.');
  const int digits = static_cast<int>(point == std::string::npos ? 1 : epos - point);
  if (exponent >= -4 && exponent < 16) {
    const int decimals = std::max(digits - 1 - exponent, 1);
    end = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals).ptr;
    return std::string(static_cast<const char*>(buffer), end);
  }
  if (point == std::string::npos) mantissa += ".0";
  std::snprintf(buffer, sizeof buffer, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
  return mantissa + buffer;
}

namespace {

void write_list(std::ostringstream& out, const char* key, const Eigen::MatrixXd& m,
                Eigen::Index t) {
  out << "  " << key << ":\n";
  for (Eigen::Index j = 0; j < m.cols(); ++j) out << "  - " << yaml_float(m(t, j)) << "\n";
}

}  // namespace

std::string ros_joint_trajectory_yaml(const JointTrajectory& tr) {
  std::ostringstream out;
  out << "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: ''\njoint_names:\n";
  for (const std::string& name : tr.joint_names) out << "- " << name << "\n";
  out << "points:\n";
  for (Eigen::Index t = 0; t < tr.positions.rows(); ++t) {
    // builtin_interfaces/Duration: whole seconds and the nanoseconds below them.
    const long long ns = std::llround(tr.time_from_start[t] * 1e9);
    out << "- positions:\n";
    for (Eigen::Index j = 0; j < tr.positions.cols(); ++j)
      out << "  - " << yaml_float(tr.positions(t, j)) << "\n";
    write_list(out, "velocities", tr.velocities, t);
    write_list(out, "accelerations", tr.accelerations, t);
    out << "  effort: []\n  time_from_start:\n    sec: " << ns / 1000000000LL
        << "\n    nanosec: " << ns % 1000000000LL << "\n";
  }
  return out.str();
}

}  // namespace isoemp
