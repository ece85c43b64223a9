#include "capture_picker.h"

#include <algorithm>
#include <cctype>

#include "common/error.h"
#include "demonstration/demonstration_loader.h"
#include "demonstration/demonstration_preparation.h"
#include "policy/location_transform.h"

namespace isoemp::editor {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

bool needs_picker(const CaptureInfo& info) {
  return info.format == "bvh" ||
         ((info.format == "c3d" || info.format == "trc") && info.points.size() > 1);
}

void CapturePicker::load(const Scene& scene) {
  DemonstrationOptions o;
  o.format = scene.demonstration.options.format;
  CaptureInfo info = inspect_capture(scene.resolve(scene.demonstration.file), o);
  scene_ = scene;
  file_ = scene.demonstration.file;
  info_ = std::move(info);
  chosen_.clear();
  filter.clear();
  const DemonstrationOptions& d = scene.demonstration.options;
  for (int i = 0; i < static_cast<int>(info_.points.size()); ++i) {
    const std::string& p = info_.points[i];
    const bool picked = joints()
                            ? p == d.joint
                            : std::find(d.markers.begin(), d.markers.end(), p) != d.markers.end();
    if (picked) chosen_.insert(i);
  }
  update_preview();
}

std::vector<int> CapturePicker::children(int joint) const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(info_.parents.size()); ++i) {
    if (info_.parents[i] == joint) out.push_back(i);
  }
  return out;
}

std::vector<int> CapturePicker::visible() const {
  const std::string f = lower(filter);
  const int n = static_cast<int>(info_.points.size());
  std::vector<bool> shown(n, false);
  for (int i = 0; i < n; ++i) {
    const std::string description =
        i < static_cast<int>(info_.descriptions.size()) ? info_.descriptions[i] : std::string();
    if (f.empty() || lower(info_.points[i]).find(f) != std::string::npos ||
        lower(description).find(f) != std::string::npos) {
      // A matching joint shows its ancestors too.
      for (int j = i; j >= 0 && !shown[j];
           j = j < static_cast<int>(info_.parents.size()) ? info_.parents[j] : -1)
        shown[j] = true;
    }
  }
  std::vector<int> out;
  for (int i = 0; i < n; ++i) {
    if (shown[i]) out.push_back(i);
  }
  return out;
}

void CapturePicker::toggle(int entry) {
  if (entry < 0 || entry >= static_cast<int>(info_.points.size())) return;
  if (joints()) {
    chosen_ = {entry};
  } else if (!chosen_.erase(entry)) {
    chosen_.insert(entry);
  }
  update_preview();
}

void CapturePicker::choose_labels(const std::vector<std::string>& labels) {
  std::set<int> chosen;
  for (const std::string& label : labels) {
    const auto it = std::find(info_.points.begin(), info_.points.end(), label);
    if (it == info_.points.end()) {
      throw Error(info_.source + ": no " + (joints() ? "joint" : "marker") + " '" + label + "'");
    }
    chosen.insert(static_cast<int>(it - info_.points.begin()));
  }
  if (joints() && chosen.size() > 1) throw Error(info_.source + ": choose one joint");
  chosen_ = chosen;
  update_preview();
}

std::vector<std::string> CapturePicker::chosen_labels() const {
  std::vector<std::string> out;
  for (int i : chosen_) out.push_back(info_.points[i]);
  return out;
}

Scene CapturePicker::applied(const Scene& scene) const {
  Scene s = scene;
  DemonstrationOptions& d = s.demonstration.options;
  if (joints()) {
    d.joint = chosen_.empty() ? "" : info_.points[*chosen_.begin()];
    d.markers.clear();
  } else {
    d.markers = chosen_labels();
    d.joint.clear();
  }
  return s;
}

void CapturePicker::update_preview() {
  ++revision_;
  preview_ = {};
  if (chosen_.empty()) {
    preview_.error = std::string("choose ") + (joints() ? "a joint" : "one or more markers");
    return;
  }
  try {
    const Scene s = applied(scene_);
    DemonstrationOptions o = s.demonstration.options;
    o.trim = {};  // one prepared sample per frame of the file, so that validity maps 1:1
    o.resample = {};
    const CaptureTrack track = read_capture_track(s.resolve(s.demonstration.file), o);
    const Demonstration d = prepare_demonstration(track, o);
    LocationParameters theta_L;
    theta_L << s.location.xyz, s.location.rpy;
    const Eigen::Isometry3d T_WD = location_to_transform(theta_L);
    for (int i = 0; i < d.samples(); ++i) {
      const Eigen::Vector3d x = d.position.row(i).transpose().cwiseProduct(s.demonstration.scale);
      preview_.points.push_back(T_WD * x);
      const bool filled = i < static_cast<int>(track.valid.size()) && !track.valid[i];
      preview_.filled.push_back(filled);
      preview_.filled_count += filled ? 1 : 0;
    }
  } catch (const std::exception& e) {
    preview_.points.clear();
    preview_.filled.clear();
    preview_.error = e.what();
  }
}

}  // namespace isoemp::editor
