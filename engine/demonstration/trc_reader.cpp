#include "demonstration/trc_reader.h"

#include <cmath>
#include <fstream>
#include <map>

#include "common/error.h"
#include "demonstration/marker_selection.h"
#include "demonstration/text_table.h"

namespace isoemp {
namespace {

std::vector<std::string> cells_of(const std::string& line) {
  return line.find('\t') != std::string::npos ? split_cells(line, '\t') : split_blanks(line);
}

struct Trc {
  double rate = 0;
  std::string units;
  int declared_frames = 0;
  std::vector<std::string> markers;
  std::vector<std::vector<std::string>> rows;  // cells of each data row
  std::vector<int> row_lines;
};

Trc parse(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open TRC file");
  Trc trc;
  std::string line;
  int n = 0;
  auto next = [&](const char* what) {
    if (!std::getline(in, line)) {
      throw Error(path + ":" + std::to_string(n + 1) + ": file ends before " + what);
    }
    ++n;
  };
  next("the PathFileType line");
  if (line.rfind("PathFileType", 0) != 0) {
    throw Error(path + ":1: expected a TRC file starting with 'PathFileType'");
  }
  next("the header keys");
  const std::vector<std::string> keys = cells_of(line);
  next("the header values");
  const std::vector<std::string> values = cells_of(line);
  std::map<std::string, std::string> header;
  for (size_t i = 0; i < keys.size() && i < values.size(); ++i) header[keys[i]] = values[i];
  auto value = [&](const char* key) -> double {
    double v = 0;
    if (!header.count(key) || !parse_number(header[key], &v)) {
      throw Error(path + ":3: header " + key + ": expected a number, got '" +
                  (header.count(key) ? header[key] : std::string("nothing")) + "'");
    }
    return v;
  };
  trc.rate = value("DataRate");
  if (!(trc.rate > 0)) throw Error(path + ":3: DataRate must be positive");
  // Counts: whole numbers an int holds (found by fuzzing: NumFrames 2.4e11 overflowed the
  // conversion).
  auto count = [&](const char* key) {
    const double v = value(key);
    if (!(v >= 0 && v <= 1e9) || v != std::floor(v)) {
      throw Error(path + ":3: header " + key + ": expected a whole number in [0, 1e9], got '" +
                  header[key] + "'");
    }
    return static_cast<int>(v);
  };
  trc.declared_frames = count("NumFrames");
  const int marker_count = count("NumMarkers");
  trc.units = header.count("Units") ? header["Units"] : "";
  if (trc.units.empty()) throw Error(path + ":3: header has no Units");

  next("the marker names");
  const std::vector<std::string> names = cells_of(line);
  if (names.size() < 2 || names[0] != "Frame#") {
    throw Error(path + ":4: expected 'Frame#', 'Time' and the marker names");
  }
  for (size_t i = 2; i < names.size(); ++i) {
    if (!names[i].empty()) trc.markers.push_back(names[i]);
  }
  if (static_cast<int>(trc.markers.size()) != marker_count) {
    throw Error(path + ":4: " + std::to_string(trc.markers.size()) +
                " marker names, but NumMarkers is " + std::to_string(marker_count));
  }
  next("the X1 Y1 Z1 line");
  while (std::getline(in, line)) {
    ++n;
    if (is_blank(line)) continue;
    trc.rows.push_back(cells_of(line));
    trc.row_lines.push_back(n);
  }
  if (static_cast<int>(trc.rows.size()) < trc.declared_frames) {
    throw Error(path + ":" + std::to_string(n + 1) + ": file ends after " +
                std::to_string(trc.rows.size()) + " frames, but NumFrames is " +
                std::to_string(trc.declared_frames) + " (truncated?)");
  }
  if (trc.rows.size() < 2) {
    throw Error(path + ": expected at least 2 frames, got " + std::to_string(trc.rows.size()));
  }
  return trc;
}

}  // namespace

CaptureInfo read_trc_info(const std::string& path) {
  const Trc trc = parse(path);
  CaptureInfo info;
  info.source = path;
  info.format = "trc";
  info.units = trc.units;
  info.rate = trc.rate;
  info.frames = static_cast<int>(trc.rows.size());
  info.points = trc.markers;
  // A marker is lost in a frame when any of its cells is empty (rows may stop early).
  for (size_t m = 0; m < trc.markers.size(); ++m) {
    int valid = 0;
    for (const auto& cells : trc.rows) {
      bool ok = true;
      for (size_t k = 0; k < 3; ++k) {
        const size_t c = 2 + 3 * m + k;
        ok = ok && c < cells.size() && !is_missing(cells[c]);
      }
      valid += ok ? 1 : 0;
    }
    info.valid_fraction.push_back(trc.rows.empty() ? 0.0 : double(valid) / trc.rows.size());
  }
  return info;
}

CaptureTrack read_trc_track(const std::string& path, const std::vector<std::string>& markers) {
  const Trc trc = parse(path);
  const std::vector<int> chosen = select_markers(trc.markers, markers, path);
  const int T = static_cast<int>(trc.rows.size());
  CaptureTrack track = CaptureTrack::uniform(path, "trc", trc.units, trc.rate, T);
  for (int m : chosen) track.points.push_back(trc.markers[m]);
  for (int f = 0; f < T; ++f) {
    const auto& cells = trc.rows[f];
    const std::string where = path + ":" + std::to_string(trc.row_lines[f]) + ": ";
    double frame = 0;
    if (cells.empty() || !parse_number(cells[0], &frame)) {
      throw Error(where + "expected a frame number, got '" + (cells.empty() ? "" : cells[0]) + "'");
    }
    for (int m : chosen) {
      for (int k = 0; k < 3; ++k) {
        const size_t c = 2 + 3 * static_cast<size_t>(m) + k;
        // Rows may stop early when the last markers are lost.
        const std::string text = c < cells.size() ? cells[c] : "";
        double v = 0;
        if (is_missing(text)) {
          track.valid[f] = false;
        } else if (!parse_number(text, &v)) {
          throw Error(where + "marker '" + trc.markers[m] + "' " + "XYZ"[k] + ": '" + text +
                      "' is not a number");
        }
        track.position(f, k) += v / static_cast<double>(chosen.size());
      }
    }
  }
  return track;
}

}  // namespace isoemp
