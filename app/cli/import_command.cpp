// isoemp import: a motion-capture file (C3D, TRC, BVH, CSV) to the project's demonstration CSV.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.h"
#include "common/error.h"
#include "demonstration/demonstration_loader.h"
#include "demonstration/demonstration_preparation.h"
#include "number_list.h"
#include "report/atomic_file.h"
#include "report/output_folder.h"

namespace isoemp::cli {
namespace {

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const auto a = item.find_first_not_of(" \t");
    const auto b = item.find_last_not_of(" \t");
    if (a == std::string::npos) throw Error("--markers: an empty label in '" + text + "'");
    names.push_back(item.substr(a, b - a + 1));
  }
  return names;
}

std::string demonstration_csv(const Demonstration& d) {
  std::string out = d.has_orientation() ? "t,x,y,z,qw,qx,qy,qz\n" : "t,x,y,z\n";
  char line[256];
  for (int i = 0; i < d.samples(); ++i) {
    std::snprintf(line, sizeof line, "%.9f,%.12g,%.12g,%.12g", d.t[i], d.position(i, 0),
                  d.position(i, 1), d.position(i, 2));
    out += line;
    if (d.has_orientation()) {
      const Eigen::Quaterniond& q = d.orientation[i];
      std::snprintf(line, sizeof line, ",%.12g,%.12g,%.12g,%.12g", q.w(), q.x(), q.y(), q.z());
      out += line;
    }
    out += "\n";
  }
  return out;
}

// Per point: its label, the fraction of frames where it is valid and its description, so
// that a user can pick one; then what the reader renamed.
void print_capture_info(const CaptureInfo& info) {
  std::cout << "file: " << info.source << "\nformat: " << info.format
            << (info.note.empty() ? "" : " (" + info.note + ")") << "\n";
  if (!info.manufacturer.empty()) std::cout << "manufacturer: " << info.manufacturer << "\n";
  std::cout << "rate: " << info.rate << " Hz\nframes: " << info.frames << "\nunits: " << info.units
            << "\n";
  for (const std::string& w : info.warnings) std::cout << "note: " << w << "\n";
  const bool c3d = !info.valid_fraction.empty();
  std::cout << (info.format == "bvh"   ? "joints"
                : info.format == "csv" ? "columns"
                                       : "markers")
            << " (" << info.points.size()
            << "):" << (c3d ? " label, valid frames, description" : "") << "\n";
  size_t width = 0;
  for (const std::string& p : info.points) width = std::max(width, p.size());
  for (size_t i = 0; i < info.points.size(); ++i) {
    if (!c3d) {
      std::cout << "  " << info.points[i] << "\n";
      continue;
    }
    char valid[32];
    std::snprintf(valid, sizeof valid, "%5.1f %%", 100.0 * info.valid_fraction[i]);
    std::string line =
        "  " + info.points[i] + std::string(width - info.points[i].size(), ' ') + "  " + valid;
    if (i < info.descriptions.size() && !info.descriptions[i].empty()) {
      line += "  " + info.descriptions[i];
    }
    if (i < info.label_notes.size() && !info.label_notes[i].empty()) {
      line += "  (" + info.label_notes[i] + ")";
    }
    std::cout << line << "\n";
  }
}

}  // namespace

void add_import_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "import", "Convert a motion capture (C3D, TRC, BVH, CSV) to a demonstration CSV (t,x,y,z)");
  struct Options {
    std::string file, out, marker, markers, joint, format, up = "z", units, trim, origin = "file";
    std::optional<int> resample;
    std::optional<double> rate, max_gap;
    int smooth = 0;
    bool list = false;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("file", opt->file, "capture file (.c3d, .trc, .bvh, .csv)")->required();
  cmd->add_option("--out", opt->out, "demonstration CSV to write (t,x,y,z; m, s)");
  cmd->add_flag(
      "--list", opt->list,
      "print the rate, units, frames and markers (label, valid %, description) or joints");
  auto* marker = cmd->add_option("--marker", opt->marker, "C3D/TRC marker label to follow");
  auto* markers =
      cmd->add_option("--markers", opt->markers,
                      "labels or patterns A,B,S:*WRIST*: follow the mean of all matches");
  auto* joint = cmd->add_option("--joint", opt->joint, "BVH joint to follow");
  marker->excludes(markers)->excludes(joint);
  markers->excludes(joint);
  cmd->add_option("--format", opt->format, "csv, trc, c3d or bvh (default: from the extension)");
  cmd->add_option("--up", opt->up, "the capture's up axis x, y or z, turned onto +z (default z)");
  cmd->add_option("--units", opt->units, "m, cm or mm: overrides the file's (BVH: cm assumed)");
  auto* resample =
      cmd->add_option("--resample", opt->resample, "resample to N samples over the same time");
  auto* rate =
      cmd->add_option("--rate", opt->rate, "resample to this rate [Hz]")->check(finite_number());
  resample->excludes(rate);
  cmd->add_option("--trim", opt->trim, "keep the times a,b [s from the first frame]");
  cmd->add_option("--max-gap", opt->max_gap,
                  "longest run of invalid samples to fill by interpolation [s] (default 0.1)")
      ->check(finite_number());
  cmd->add_option("--smooth", opt->smooth, "centred moving average over W samples (odd)");
  cmd->add_option(
         "--origin", opt->origin,
         "file (as recorded), first (first sample at 0) or centroid (the path's mean at 0)")
      ->check(CLI::IsMember({"file", "first", "centroid"}));
  cmd->callback([opt] {
    DemonstrationOptions o;
    o.format = opt->format;
    if (!opt->marker.empty()) o.markers = {opt->marker};
    if (!opt->markers.empty()) o.markers = split_names(opt->markers);
    o.joint = opt->joint;
    if (opt->list) {
      print_capture_info(inspect_capture(opt->file, o));
      return;
    }
    if (opt->out.empty()) throw Error("import: --out FILE is required (or --list)");
    up_axis_rotation(opt->up, "--up");
    o.up_axis = opt->up;
    if (!opt->units.empty()) {
      metres_per_unit(opt->units, "--units");
      o.units = opt->units;
    }
    if (opt->resample) {
      if (*opt->resample < 2) throw Error("--resample: expected at least 2 samples");
      o.resample.samples = *opt->resample;
    }
    if (opt->rate) {
      if (!(*opt->rate > 0)) throw Error("--rate: expected a positive rate");
      o.resample.rate = *opt->rate;
    }
    if (!opt->trim.empty()) {
      const std::vector<double> ab = parse_number_list(opt->trim, "--trim", 2);
      if (!(ab[1] > ab[0]) || ab[0] < 0) throw Error("--trim: expected 0 <= a < b");
      o.trim.start = ab[0];
      o.trim.end = ab[1];
    }
    if (opt->max_gap) {
      if (!(*opt->max_gap >= 0)) throw Error("--max-gap: expected seconds >= 0");
      o.max_gap = *opt->max_gap;
    }
    if (opt->smooth < 0 || (opt->smooth > 1 && opt->smooth % 2 == 0)) {
      throw Error("--smooth: expected an odd window of samples, or 0");
    }
    o.smooth = opt->smooth;
    o.origin = opt->origin;
    const CaptureTrack track = read_capture_track(opt->file, o);
    // What --list prints as notes: the data read is not what the file claims.
    for (const std::string& w : track.warnings) {
      std::fprintf(stderr, "%s: warning: %s\n", opt->file.c_str(), w.c_str());
    }
    const Demonstration d = prepare_demonstration(track, o);
    check_output_file(opt->out, "--out");
    write_file_atomically(opt->out, demonstration_csv(d));
    // Several markers, or a pattern: say which were followed.
    bool pattern = false;
    for (const std::string& m : o.markers) pattern = pattern || m.find_first_of("*?") != m.npos;
    if (track.points.size() > 1 || pattern) {
      std::string names;
      for (const std::string& p : track.points) names += (names.empty() ? "" : ", ") + p;
      std::printf("%s %zu marker%s: %s\n", track.points.size() > 1 ? "the mean of" : "following",
                  track.points.size(), track.points.size() > 1 ? "s" : "", names.c_str());
    }
    std::printf("%s: %d samples over %.6g s (file rate %.6g Hz, units %s), %d invalid filled\n",
                opt->out.c_str(), d.samples(), d.duration(), d.rate, d.units.c_str(),
                d.filled_samples);
  });
}

}  // namespace isoemp::cli
