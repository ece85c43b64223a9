#include "report/ros_joint_trajectory.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace isoemp {

std::string yaml_float(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (v == 0.0) return std::signbit(v) ? "-0.0" : "0.0";
  // The fewest significant digits that read back to v, then Python's layout: fixed for
  // decimal exponents -4 .. 15, else d.ddde+XX; PyYAML wants a point in either.
  char buffer[40];
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, v);
  const std::string e = buffer;
  const size_t epos = e.find('e');
  const int exponent = std::atoi(e.c_str() + epos + 1);
  std::string mantissa = e.substr(0, epos);  // [-]d[.ddd]
  if (exponent >= -4 && exponent < 16) {
    const int decimals = std::max(digits - 1 - exponent, 1);
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    return buffer;
  }
  if (mantissa.find('.') == std::string::npos) mantissa += ".0";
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
