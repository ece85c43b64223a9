#include "demonstration/demonstration_preparation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

#include "common/error.h"

namespace isoemp {
namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Value of a piecewise-linear track at time `tau` (t ascending).
struct Interpolator {
  const Eigen::VectorXd& t;
  int segment(double tau) const {
    const double* begin = t.data();
    const double* at = std::upper_bound(begin, begin + t.size(), tau);
    return std::clamp(static_cast<int>(at - begin) - 1, 0, static_cast<int>(t.size()) - 2);
  }
  double weight(int j, double tau) const {
    return std::clamp((tau - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0);
  }
};

}  // namespace

void check_capture_track(const CaptureTrack& track) {
  const std::string& file = track.source;
  const int T = static_cast<int>(track.t.size());
  if (track.position.rows() != T || track.position.cols() != 3 ||
      (!track.valid.empty() && static_cast<int>(track.valid.size()) != T) ||
      (!track.orientation.empty() && static_cast<int>(track.orientation.size()) != T)) {
    throw Error(file + ": the reader returned inconsistent sizes");  // a reader's bug
  }
  for (int i = 0; i < T; ++i) {
    const std::string frame = file + ": frame " + std::to_string(i + 1) + ": ";
    if (!std::isfinite(track.t[i])) throw Error(frame + "the time is not a finite number");
    if (i > 0 && !(track.t[i] > track.t[i - 1])) {
      throw Error(frame + "the time " + number_text(track.t[i]) +
                  " s does not increase (expected times after " + number_text(track.t[i - 1]) +
                  " s)");
    }
    const bool valid = track.valid.empty() || track.valid[i];
    if (valid && !track.position.row(i).allFinite()) {
      throw Error(frame + "a coordinate is not a finite number");
    }
    if (!track.orientation.empty() && !track.orientation[i].coeffs().allFinite()) {
      throw Error(frame + "the orientation is not a finite quaternion");
    }
  }
}

double metres_per_unit(const std::string& units, const std::string& where) {
  std::string u;
  for (char c : units) u += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (u == "m" || u == "meter" || u == "meters" || u == "metre" || u == "metres") return 1.0;
  if (u == "cm" || u == "centimeter" || u == "centimeters" || u == "centimetre" ||
      u == "centimetres")
    return 0.01;
  if (u == "mm" || u == "millimeter" || u == "millimeters" || u == "millimetre" ||
      u == "millimetres")
    return 0.001;
  throw Error(where + ": units '" + units + "' are not known (expected m, cm or mm)");
}

Eigen::Matrix3d up_axis_rotation(const std::string& axis, const std::string& where) {
  if (axis == "z") return Eigen::Matrix3d::Identity();
  if (axis == "y") return Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  if (axis == "x") return Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  throw Error(where + ": up axis '" + axis + "' (expected x, y or z)");
}

Demonstration prepare_demonstration(const CaptureTrack& track, const DemonstrationOptions& o) {
  const std::string& file = track.source;
  const int T0 = static_cast<int>(track.t.size());
  check_capture_track(track);
  const bool oriented = !track.orientation.empty();

  // Units and axes.
  const std::string units = o.units.empty() ? track.units : o.units;
  const double scale =
      metres_per_unit(units, file + (o.units.empty() ? " (units stated by the file)" : ""));
  Eigen::Matrix3d R = up_axis_rotation(o.up_axis, file);
  // Exact signs: AngleAxis leaves 6e-17 where 0 belongs.
  R = R.array().round().matrix();
  Eigen::MatrixXd position = track.position * (scale * R.transpose());
  std::vector<Eigen::Quaterniond> orientation;
  const Eigen::Quaterniond Rq(R);
  for (const auto& q : track.orientation) orientation.push_back(Rq * q);

  // Trim: [first, last] inclusive, 0-based.
  int first = 0, last = T0 - 1;
  const auto& trim = o.trim;
  if ((trim.start || trim.end) && (trim.first_frame || trim.last_frame)) {
    throw Error(file + ": trim by time or by frames, not both");
  }
  const double tol = 1e-9;
  if (trim.start) {
    while (first < T0 && track.t[first] < *trim.start - tol) ++first;
  }
  if (trim.end) {
    while (last >= 0 && track.t[last] > *trim.end + tol) --last;
  }
  if (trim.first_frame) {
    if (*trim.first_frame < 1 || *trim.first_frame > T0) {
      throw Error(file + ": trim first_frame " + std::to_string(*trim.first_frame) +
                  " is outside the file's frames 1.." + std::to_string(T0));
    }
    first = *trim.first_frame - 1;
  }
  if (trim.last_frame) {
    if (*trim.last_frame < 1 || *trim.last_frame > T0) {
      throw Error(file + ": trim last_frame " + std::to_string(*trim.last_frame) +
                  " is outside the file's frames 1.." + std::to_string(T0));
    }
    last = *trim.last_frame - 1;
  }
  const int T = last - first + 1;
  if (T < 2) {
    throw Error(file + ": the trim leaves " + std::to_string(std::max(T, 0)) + " samples of " +
                std::to_string(T0) + " (at least 2 needed)");
  }
  Eigen::VectorXd t = track.t.segment(first, T).array() - track.t[first];
  position = position.middleRows(first, T).eval();
  if (oriented) orientation = {orientation.begin() + first, orientation.begin() + last + 1};
  std::vector<bool> valid(T, true);
  if (static_cast<int>(track.valid.size()) == T0) {
    valid.assign(track.valid.begin() + first, track.valid.begin() + last + 1);
  }

  // Gaps: runs of invalid samples, filled when no longer than max_gap.
  const double dt = t[T - 1] / (T - 1);
  int filled = 0;
  for (int i = 0; i < T;) {
    if (valid[i]) {
      ++i;
      continue;
    }
    int j = i;
    while (j < T && !valid[j]) ++j;  // [i, j) invalid
    const int run = j - i;
    if (run == T) {
      throw Error(file + ": no valid sample of the chosen point in the " + std::to_string(T) +
                  " frames used");
    }
    if (run * dt > o.max_gap + 1e-12) {
      throw Error(file + ": a gap of " + std::to_string(run) + " invalid samples (" +
                  number_text(run * dt) + " s, frames " + std::to_string(first + i + 1) + ".." +
                  std::to_string(first + j) + ") is longer than max_gap " + number_text(o.max_gap) +
                  " s");
    }
    for (int k = i; k < j; ++k) {
      // Held at the ends, linear inside.
      const int a = i > 0 ? i - 1 : j, b = j < T ? j : i - 1;
      const double s = a == b ? 0.0 : (t[k] - t[a]) / (t[b] - t[a]);
      position.row(k) = (1 - s) * position.row(a) + s * position.row(b);
      if (oriented) orientation[k] = orientation[a].slerp(s, orientation[b]);
    }
    filled += run;
    i = j;
  }

  // Smoothing: positions only.
  if (o.smooth > 1) {
    if (o.smooth % 2 == 0) throw Error(file + ": smooth window must be odd");
    const int h = o.smooth / 2;
    const Eigen::MatrixXd raw = position;
    for (int i = 0; i < T; ++i) {
      const int k = std::min({h, i, T - 1 - i});
      position.row(i) = raw.middleRows(i - k, 2 * k + 1).colwise().mean();
    }
  }

  Demonstration d;
  d.source = file;
  d.rate = track.rate;
  d.units = units;
  d.filled_samples = filled;
  // Resampling over the same time span.
  const auto& rs = o.resample;
  if (rs.rate && rs.samples) throw Error(file + ": resample to a rate or a sample count, not both");
  int N = T;
  Eigen::VectorXd tau = t;
  if (rs.rate) {
    if (!(*rs.rate > 0)) throw Error(file + ": resample rate must be positive");
    const double samples = std::floor(t[T - 1] * *rs.rate + 1e-9) + 1;
    if (!(samples <= kMaxDemonstrationSamples)) {
      throw Error(file + ": resampling at " + number_text(*rs.rate) + " Hz gives " +
                  number_text(samples) + " samples (at most " +
                  std::to_string(kMaxDemonstrationSamples) + " allowed)");
    }
    N = static_cast<int>(samples);
    tau = Eigen::VectorXd::LinSpaced(N, 0.0, (N - 1) / *rs.rate);
  } else if (rs.samples) {
    N = *rs.samples;
    if (N > kMaxDemonstrationSamples) {
      throw Error(file + ": " + std::to_string(N) + " samples after resampling (at most " +
                  std::to_string(kMaxDemonstrationSamples) + " allowed)");
    }
    tau = Eigen::VectorXd::LinSpaced(N, 0.0, t[T - 1]);
  }
  if (N < 2) {
    throw Error(file + ": resampling leaves " + std::to_string(N) + " samples (at least 2 needed)");
  }
  if (rs.rate || rs.samples) {
    const Interpolator in{t};
    d.position.resize(N, 3);
    for (int k = 0; k < N; ++k) {
      const int j = in.segment(tau[k]);
      const double s = in.weight(j, tau[k]);
      d.position.row(k) = (1 - s) * position.row(j) + s * position.row(j + 1);
      if (oriented) d.orientation.push_back(orientation[j].slerp(s, orientation[j + 1]));
    }
    d.t = tau;
  } else {
    d.t = t;
    d.position = position;
    d.orientation = orientation;
  }
  if (d.samples() > kMaxDemonstrationSamples) {
    throw Error(file + ": " + std::to_string(d.samples()) + " samples (at most " +
                std::to_string(kMaxDemonstrationSamples) + " allowed; resample to fewer)");
  }
  if (!d.position.allFinite()) throw Error(file + ": a coordinate overflows in metres");
  // Lab coordinates sit metres from anything: put the chosen point at D's origin.
  if (o.origin == "first") {
    d.position.rowwise() -= Eigen::RowVector3d(d.position.row(0));
  } else if (o.origin == "centroid") {
    d.position.rowwise() -= Eigen::RowVector3d(d.position.colwise().mean());
  } else if (o.origin != "file") {
    throw Error(file + ": origin '" + o.origin + "' (expected file, first or centroid)");
  }
  return d;
}

}  // namespace isoemp
