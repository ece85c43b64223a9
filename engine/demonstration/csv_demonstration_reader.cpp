#include "demonstration/csv_demonstration_reader.h"

#include <cmath>
#include <fstream>
#include <vector>

#include "common/error.h"
#include "demonstration/demonstration_options.h"
#include "demonstration/demonstration_preparation.h"
#include "demonstration/text_table.h"

namespace isoemp {
namespace {

int find_column(const std::vector<std::string>& header, const char* name) {
  for (size_t c = 0; c < header.size(); ++c) {
    if (header[c] == name) return static_cast<int>(c);
  }
  return -1;
}

}  // namespace

CaptureTrack read_csv_track(const std::string& path, std::optional<double> rate) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open demonstration file");
  CaptureTrack track;
  track.source = path;
  track.format = "csv";
  track.units = "m";
  std::string line;
  int line_number = 0;
  // Header: skip blank lines and '#' comments, which may state the units.
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_number;
    if (is_blank(line)) continue;
    if (line[0] == '#') {
      const auto at = line.find("units:");
      const auto words =
          at == std::string::npos ? std::vector<std::string>{} : split_blanks(line.substr(at + 6));
      if (!words.empty()) track.units = words[0];
      continue;
    }
    header = split_cells(line, ',');
    break;
  }
  if (header.empty()) throw Error(path + ": empty file, expected a header row t,x,y,z");
  auto missing = [&](const char* name) {
    return Error(path + ":" + std::to_string(line_number) + ": header has no column '" + name +
                 "' (expected t,x,y,z, or t,x,y for planar data)");
  };
  const int t_column = find_column(header, "t");
  if (t_column < 0 && !rate) throw missing("t");
  if (t_column < 0 && !(*rate > 0)) throw Error(path + ": the sample rate must be positive");
  int xyz[3];
  for (int k = 0; k < 3; ++k) {
    const char* names[3] = {"x", "y", "z"};
    xyz[k] = find_column(header, names[k]);
    // x,y without z: planar data (tablet, pen) at z = 0.
    if (xyz[k] < 0 && !(k == 2 && xyz[0] >= 0 && xyz[1] >= 0)) throw missing(names[k]);
  }
  // Orientation: all four quaternion columns, or all three rotation-vector ones.
  std::vector<int> q_columns, r_columns;
  for (const char* name : {"qw", "qx", "qy", "qz"}) {
    if (find_column(header, name) >= 0) q_columns.push_back(find_column(header, name));
  }
  for (const char* name : {"rx", "ry", "rz"}) {
    if (find_column(header, name) >= 0) r_columns.push_back(find_column(header, name));
  }
  if ((!q_columns.empty() && q_columns.size() != 4) ||
      (!r_columns.empty() && r_columns.size() != 3) || (!q_columns.empty() && !r_columns.empty())) {
    throw Error(path + ":" + std::to_string(line_number) +
                ": an orientation needs the columns qw,qx,qy,qz or rx,ry,rz (one set, whole)");
  }

  std::vector<double> times;
  std::vector<Eigen::Vector3d> points;
  std::vector<bool> valid;
  std::vector<Eigen::Quaterniond> orientation;
  while (std::getline(in, line)) {
    ++line_number;
    if (is_blank(line) || line[0] == '#') continue;
    const std::vector<std::string> cells = split_cells(line, ',');
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (cells.size() != header.size()) {
      throw Error(where + "expected " + std::to_string(header.size()) + " values, got " +
                  std::to_string(cells.size()));
    }
    auto number = [&](int column, bool may_miss, bool* lost) {
      const std::string& text = cells[column];
      double v = 0;
      if (may_miss && is_missing(text)) {
        *lost = true;
        return 0.0;
      }
      if (!parse_number(text, &v)) {
        throw Error(where + "column '" + header[column] + "': '" + text + "' is not a number");
      }
      return v;
    };
    bool lost = false;
    if (t_column >= 0) times.push_back(number(t_column, false, &lost));
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p[k] = xyz[k] < 0 ? 0.0 : number(xyz[k], true, &lost);
    if (!q_columns.empty()) {
      Eigen::Quaterniond q(number(q_columns[0], true, &lost), number(q_columns[1], true, &lost),
                           number(q_columns[2], true, &lost), number(q_columns[3], true, &lost));
      if (!lost && q.norm() < 1e-9) throw Error(where + "a zero quaternion");
      orientation.push_back(lost ? Eigen::Quaterniond::Identity() : q.normalized());
    } else if (!r_columns.empty()) {
      Eigen::Vector3d r;
      for (int k = 0; k < 3; ++k) r[k] = number(r_columns[k], true, &lost);
      const double angle = r.norm();
      orientation.push_back(angle < 1e-300
                                ? Eigen::Quaterniond::Identity()
                                : Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle)));
    }
    points.push_back(p);
    valid.push_back(!lost);
  }
  const int T = static_cast<int>(points.size());
  if (T < 2) throw Error(path + ": expected at least 2 samples, got " + std::to_string(T));
  track.t.resize(T);
  track.position.resize(T, 3);
  for (int i = 0; i < T; ++i) {
    track.t[i] = t_column >= 0 ? times[i] - times[0] : i / *rate;
    track.position.row(i) = points[i].transpose();
  }
  track.valid = valid;
  track.orientation = orientation;
  const double dt = track.t[T - 1] / (T - 1);
  for (int i = 1; i < T; ++i) {
    const double step = track.t[i] - track.t[i - 1];
    if (!(step > 0.0) || std::abs(step - dt) > 0.01 * dt) {
      throw Error(path + ": sample " + std::to_string(i + 1) +
                  ": times must rise in uniform steps (mean step " + std::to_string(dt) +
                  " s, this one " + std::to_string(step) + " s)");
    }
  }
  track.rate = 1.0 / dt;
  return track;
}

CaptureInfo read_csv_info(const std::string& path, std::optional<double> rate) {
  const CaptureTrack track = read_csv_track(path, rate);
  CaptureInfo info;
  info.source = path;
  info.format = "csv";
  info.units = track.units;
  info.rate = track.rate;
  info.frames = static_cast<int>(track.t.size());
  info.points = {track.orientation.empty() ? "x,y,z" : "x,y,z with orientation"};
  return info;
}

Demonstration read_csv_demonstration(const std::string& path) {
  return prepare_demonstration(read_csv_track(path), DemonstrationOptions{});
}

}  // namespace isoemp
