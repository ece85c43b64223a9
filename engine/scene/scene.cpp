#include "scene/scene.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/text_file.h"
#include "demonstration/demonstration_loader.h"
#include "ik/ik_solver.h"
#include "policy/location_transform.h"

namespace isoemp {
namespace {

using json = nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string brief(const json& value) {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

// A JSON value with its path in the file, for messages like "scene.json: weights.w: ...".
class Node {
 public:
  Node(const json& value, std::string path, const std::string& file)
      : value_(value), path_(std::move(path)), file_(file) {}

  [[noreturn]] void fail(const std::string& expected) const {
    throw Error(file_ + ": " + (path_.empty() ? "(top level)" : path_) + ": expected " + expected +
                ", got " + brief(value_));
  }
  const std::string& path() const { return path_; }
  const json& value() const { return value_; }

  // An object whose keys must all be in `allowed`.
  void expect_object(std::initializer_list<const char*> allowed) const {
    if (!value_.is_object()) fail("an object");
    for (const auto& [key, v] : value_.items()) {
      bool known = false;
      std::string list;
      for (const char* a : allowed) {
        known = known || key == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!known) {
        throw Error(file_ + ": " + child_path(key) + ": unknown key (expected one of " + list +
                    ")");
      }
    }
  }
  bool has(const char* key) const { return value_.contains(key); }
  Node at(const char* key) const {
    if (!value_.contains(key)) {
      throw Error(file_ + ": " + child_path(key) + ": missing (required)");
    }
    return Node(value_.at(key), child_path(key), file_);
  }
  Node at(size_t index) const {
    return Node(value_.at(index), path_ + "[" + std::to_string(index) + "]", file_);
  }
  size_t array_size() const {
    if (!value_.is_array()) fail("an array");
    return value_.size();
  }

  double number(double lo = -kInf, double hi = kInf) const {
    if (!value_.is_number()) fail(range_text("a number", lo, hi));
    const double v = value_.get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) fail(range_text("a number", lo, hi));
    return v;
  }
  int integer(int lo, int hi) const {
    if (!value_.is_number_integer()) fail(range_text("an integer", lo, hi));
    const long long v = value_.get<long long>();
    if (v < lo || v > hi) fail(range_text("an integer", lo, hi));
    return static_cast<int>(v);
  }
  bool boolean() const {
    if (!value_.is_boolean()) fail("true or false");
    return value_.get<bool>();
  }
  std::string string() const {
    if (!value_.is_string()) fail("a string");
    return value_.get<std::string>();
  }
  Eigen::VectorXd vector(int n, double lo = -kInf, double hi = kInf) const {
    const std::string what = "an array of " + std::to_string(n) + " numbers";
    if (!value_.is_array() || static_cast<int>(value_.size()) != n) fail(what);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = at(i).number(lo, hi);
    return v;
  }
  Eigen::Vector3d vector3(double lo = -kInf, double hi = kInf) const { return vector(3, lo, hi); }

  // Optional members with their defaults.
  double number(const char* key, double fallback, double lo = -kInf, double hi = kInf) const {
    return has(key) ? at(key).number(lo, hi) : fallback;
  }
  int integer(const char* key, int fallback, int lo, int hi) const {
    return has(key) ? at(key).integer(lo, hi) : fallback;
  }
  bool boolean(const char* key, bool fallback) const {
    return has(key) ? at(key).boolean() : fallback;
  }
  std::string string(const char* key, const std::string& fallback) const {
    return has(key) ? at(key).string() : fallback;
  }
  Eigen::Vector3d vector3(const char* key, const Eigen::Vector3d& fallback, double lo = -kInf,
                          double hi = kInf) const {
    return has(key) ? at(key).vector3(lo, hi) : fallback;
  }

 private:
  std::string child_path(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  template <class T>
  static std::string range_text(const std::string& what, T lo, T hi) {
    std::ostringstream s;
    s << what;
    if (lo > -kInf && hi < kInf) {
      s << " in [" << lo << ", " << hi << "]";
    } else if (lo > -kInf) {
      s << " >= " << lo;
    } else if (hi < kInf) {
      s << " <= " << hi;
    }
    return s.str();
  }

  const json& value_;
  std::string path_;
  const std::string& file_;
};

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  LocationParameters p = LocationParameters::Zero();
  p.tail<3>() = rpy;
  return location_to_transform(p).linear();
}

Eigen::Vector3d matrix_rpy(const Eigen::Matrix3d& R) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  return transform_to_location(T).tail<3>();
}

Obstacle read_obstacle(const Node& n, int index) {
  Obstacle o;
  const std::string type = n.at("type").string();
  o.name = n.string("name", type + " " + std::to_string(index + 1));
  if (type == "sphere") {
    n.expect_object({"type", "name", "center", "radius"});
    o.type = Obstacle::Type::kSphere;
    o.pose.translation() = n.at("center").vector3();
    o.radius = n.at("radius").number(1e-9);
  } else if (type == "box") {
    n.expect_object({"type", "name", "center", "size", "rpy"});
    o.type = Obstacle::Type::kBox;
    o.pose.linear() = rpy_matrix(n.vector3("rpy", Eigen::Vector3d::Zero()));
    o.pose.translation() = n.at("center").vector3();
    o.size = n.at("size").vector3(1e-9);
  } else if (type == "capsule") {
    n.expect_object({"type", "name", "from", "to", "radius"});
    o.type = Obstacle::Type::kCapsule;
    const Eigen::Vector3d a = n.at("from").vector3();
    const Eigen::Vector3d b = n.at("to").vector3();
    o.radius = n.at("radius").number(1e-9);
    o.length = (b - a).norm();
    o.pose.translation() = 0.5 * (a + b);
    if (o.length > 0) {
      o.pose.linear() =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a) / o.length)
              .toRotationMatrix();
    }
  } else if (type == "mesh") {
    n.expect_object({"type", "name", "file", "center", "rpy", "scale"});
    o.type = Obstacle::Type::kMesh;
    o.mesh = n.at("file").string();  // as written; resolved against the scene when loaded
    o.pose.linear() = rpy_matrix(n.vector3("rpy", Eigen::Vector3d::Zero()));
    o.pose.translation() = n.vector3("center", Eigen::Vector3d::Zero());
    o.scale = n.vector3("scale", Eigen::Vector3d::Ones(), 1e-9);
  } else if (type == "plane") {
    n.expect_object({"type", "name", "normal", "offset"});
    o.type = Obstacle::Type::kPlane;
    o.normal = n.vector3("normal", Eigen::Vector3d::UnitZ());
    if (!(o.normal.norm() > 1e-9)) n.at("normal").fail("a non-zero vector");
    o.normal.normalize();
    o.offset = n.number("offset", 0.0);
  } else {
    n.at("type").fail("\"sphere\", \"box\", \"capsule\", \"mesh\" or \"plane\"");
  }
  return o;
}

json obstacle_json(const Obstacle& o) {
  auto vec = [](const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
  json j;
  j["name"] = o.name;
  switch (o.type) {
    case Obstacle::Type::kSphere:
      j["type"] = "sphere";
      j["center"] = vec(o.pose.translation());
      j["radius"] = o.radius;
      break;
    case Obstacle::Type::kBox:
      j["type"] = "box";
      j["center"] = vec(o.pose.translation());
      j["size"] = vec(o.size);
      j["rpy"] = vec(matrix_rpy(o.pose.linear()));
      break;
    case Obstacle::Type::kCapsule: {
      j["type"] = "capsule";
      const Eigen::Vector3d half = 0.5 * o.length * o.pose.linear().col(2);
      j["from"] = vec(o.pose.translation() - half);
      j["to"] = vec(o.pose.translation() + half);
      j["radius"] = o.radius;
      break;
    }
    case Obstacle::Type::kMesh:
      j["type"] = "mesh";
      j["file"] = o.mesh;
      j["center"] = vec(o.pose.translation());
      j["rpy"] = vec(matrix_rpy(o.pose.linear()));
      j["scale"] = vec(o.scale);
      break;
    case Obstacle::Type::kPlane:
      j["type"] = "plane";
      j["normal"] = vec(o.normal);
      j["offset"] = o.offset;
      break;
  }
  return j;
}

// Follows the parse through a SAX pass to say where the first error is: its byte and
// the JSON path of the value being read (nlohmann names neither for a number overflow).
class JsonPathFinder : public nlohmann::json_sax<json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    stack_.back().key = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception&) override {
    position_ = position;
    token_size_ = last_token.size();
    for (const Frame& f : stack_) {
      if (f.array) {
        path_ += "[" + std::to_string(f.index) + "]";
      } else if (!f.key.empty()) {
        path_ += (path_.empty() ? "" : ".") + f.key;
      }
    }
    return false;
  }
  std::size_t position() const { return position_; }  // just after the last token read
  std::size_t token_size() const { return token_size_; }
  const std::string& path() const { return path_; }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;
    std::string key;
  };
  bool value() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
    return true;
  }
  bool open(bool array) {
    stack_.push_back({array, 0, ""});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return value();
  }
  std::vector<Frame> stack_;
  std::size_t position_ = 0;
  std::size_t token_size_ = 0;
  std::string path_;
};

}  // namespace

std::string json_error_text(const std::string& file, const std::string& content,
                            const std::exception& error) {
  JsonPathFinder finder;
  json::sax_parse(content, &finder);
  std::string why = error.what();
  const bool overflow = why.find("number overflow") != std::string::npos;
  // Name the line and column of the byte the parse stopped at (of a number: its first).
  const size_t stop = finder.position() > 0 ? finder.position() - 1 : 0;
  const size_t start = overflow && finder.position() >= finder.token_size()
                           ? finder.position() - finder.token_size()
                           : stop;
  const size_t at = std::min(start, content.size());
  const size_t line = 1 + std::count(content.begin(), content.begin() + at, '\n');
  const size_t line_start = at == 0 ? std::string::npos : content.rfind('\n', at - 1);
  const size_t column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
  const auto colon = why.rfind(overflow ? "] " : ": ");
  if (colon != std::string::npos) why = why.substr(colon + 2);
  const std::string where = file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  if (overflow) {
    return where + (finder.path().empty() ? "(top level)" : finder.path()) +
           ": expected a finite number (" + why + ")";
  }
  return where + (finder.path().empty() ? "" : finder.path() + ": ") + "not valid JSON (" + why +
         ")";
}

std::string Scene::resolve(const std::string& relative) const {
  if (relative.empty() || relative[0] == '/' || path.empty()) return relative;
  return (std::filesystem::path(path).parent_path() / relative).lexically_normal().string();
}

Scene relocated(const Scene& scene, const std::string& new_path) {
  namespace fs = std::filesystem;
  const fs::path to = fs::absolute(fs::path(new_path)).lexically_normal().parent_path();
  const auto move = [&](std::string& file) {
    if (file.empty() || file[0] == '/') return;
    file = fs::absolute(scene.resolve(file)).lexically_normal().lexically_relative(to).string();
  };
  Scene out = scene;
  out.path = new_path;
  move(out.robot.urdf);
  move(out.demonstration.file);
  for (Obstacle& o : out.obstacles) {
    if (o.type == Obstacle::Type::kMesh) move(o.mesh);
  }
  return out;
}

namespace {
// `path` resolves relative paths; `file` starts the messages.
Scene scene_from_json(const json& root, const std::string& path, const std::string& file);
}  // namespace

Scene load_scene(const std::string& file) {
  return parse_scene(read_file_text(file, "scene file"), file);
}

Scene parse_scene(const std::string& content, const std::string& path, const std::string& label) {
  const std::string& file = label.empty() ? path : label;
  json root;
  try {
    root = json::parse(content);
  } catch (const json::exception& e) {
    throw Error(json_error_text(file, content, e));
  }

  try {
    return scene_from_json(root, path, file);
  } catch (const json::exception& e) {
    // Our reading checks every type first; whatever nlohmann still finds is the file's fault.
    throw Error(file + ": " + e.what());
  }
}

namespace {

// One number > 0, or a non-empty array of them (a limit for every joint, or one per joint).
std::vector<double> positive_numbers(const Node& a, const char* what) {
  if (a.value().is_number()) {
    if (!(a.value().get<double>() > 0.0)) a.fail(what);
    return {a.number(0.0)};
  }
  if (!a.value().is_array() || a.value().empty()) a.fail(what);
  std::vector<double> values;
  for (size_t i = 0; i < a.array_size(); ++i) {
    const Node e = a.at(i);
    if (!e.value().is_number() || !(e.value().get<double>() > 0.0)) e.fail("a number > 0");
    values.push_back(e.number(0.0));
  }
  return values;
}

Scene scene_from_json(const json& root, const std::string& path, const std::string& file) {
  Scene s;
  s.path = path;
  const Node top(root, "", file);
  top.expect_object({"name", "robot", "demonstration", "location", "shape", "ik", "weights",
                     "collision", "obstacles", "via_points", "optimizer", "limits", "timing"});
  s.name = top.string("name", std::filesystem::path(path).stem().string());

  {
    const Node n = top.at("robot");
    n.expect_object({"urdf", "base_link", "tip_link", "tool"});
    s.robot.urdf = n.at("urdf").string();
    s.robot.base_link = n.string("base_link", "");
    s.robot.tip_link = n.string("tip_link", "");
    if (n.has("tool")) {
      const Node t = n.at("tool");
      t.expect_object({"xyz", "rpy"});
      s.robot.tool_xyz = t.vector3("xyz", Eigen::Vector3d::Zero());
      s.robot.tool_rpy = t.vector3("rpy", Eigen::Vector3d::Zero());
    }
  }
  {
    const Node n = top.at("demonstration");
    n.expect_object({"file", "scale", "format", "marker", "markers", "joint", "up_axis", "units",
                     "rate", "trim", "resample", "max_gap", "smooth", "origin", "time_scale"});
    s.demonstration.time_scale = n.number("time_scale", 1.0, 1e-3, 1e3);
    s.demonstration.file = n.at("file").string();
    s.demonstration.scale = n.vector3("scale", Eigen::Vector3d::Ones());
    DemonstrationOptions& o = s.demonstration.options;
    if (n.has("format")) {
      o.format = n.at("format").string();
      if (o.format != "csv" && o.format != "trc" && o.format != "c3d" && o.format != "bvh") {
        n.at("format").fail("\"csv\", \"trc\", \"c3d\" or \"bvh\"");
      }
    } else {
      o.format = demonstration_format(s.demonstration.file, "", file + ": demonstration.format");
    }
    if (n.has("marker") + n.has("markers") + n.has("joint") > 1) {
      throw Error(file + ": demonstration: give one of marker, markers or joint");
    }
    if (n.has("marker")) o.markers = {n.at("marker").string()};
    if (n.has("markers")) {
      const Node list = n.at("markers");
      if (list.array_size() == 0) list.fail("a list of marker labels");
      for (size_t i = 0; i < list.array_size(); ++i) o.markers.push_back(list.at(i).string());
    }
    o.joint = n.string("joint", "");
    o.up_axis = n.string("up_axis", "z");
    if (o.up_axis != "x" && o.up_axis != "y" && o.up_axis != "z") {
      n.at("up_axis").fail("\"x\", \"y\" or \"z\"");
    }
    o.units = n.string("units", "");
    if (n.has("units") && o.units != "m" && o.units != "cm" && o.units != "mm") {
      n.at("units").fail("\"m\", \"cm\" or \"mm\"");
    }
    if (n.has("rate")) o.rate = n.at("rate").number(1e-9);
    if (n.has("trim")) {
      const Node t = n.at("trim");
      t.expect_object({"start", "end", "first_frame", "last_frame"});
      if ((t.has("start") || t.has("end")) && (t.has("first_frame") || t.has("last_frame"))) {
        t.fail("times (start, end) or frames (first_frame, last_frame), not both");
      }
      if (t.has("start")) o.trim.start = t.at("start").number(0.0);
      if (t.has("end")) o.trim.end = t.at("end").number(0.0);
      if (t.has("first_frame")) o.trim.first_frame = t.at("first_frame").integer(1, 1 << 30);
      if (t.has("last_frame")) o.trim.last_frame = t.at("last_frame").integer(1, 1 << 30);
      if ((o.trim.start && o.trim.end && *o.trim.end <= *o.trim.start) ||
          (o.trim.first_frame && o.trim.last_frame && *o.trim.last_frame <= *o.trim.first_frame)) {
        t.fail("an end after the start");
      }
    }
    if (n.has("resample")) {
      const Node r = n.at("resample");
      r.expect_object({"rate", "samples"});
      if (r.has("rate") == r.has("samples")) r.fail("{\"rate\": Hz} or {\"samples\": N}");
      if (r.has("rate")) o.resample.rate = r.at("rate").number(1e-9);
      if (r.has("samples")) o.resample.samples = r.at("samples").integer(2, 100000000);
    }
    o.origin = n.string("origin", "file");
    if (o.origin != "file" && o.origin != "first" && o.origin != "centroid") {
      n.at("origin").fail("\"file\", \"first\" or \"centroid\"");
    }
    o.max_gap = n.number("max_gap", o.max_gap, 0.0);
    o.smooth = n.integer("smooth", 0, 0, 100001);
    if (o.smooth > 1 && o.smooth % 2 == 0) n.at("smooth").fail("an odd window (samples), or 0");
  }
  if (top.has("location")) {
    const Node n = top.at("location");
    n.expect_object({"xyz", "rpy", "sigma", "locked"});
    s.location.xyz = n.vector3("xyz", Eigen::Vector3d::Zero());
    s.location.rpy = n.vector3("rpy", Eigen::Vector3d::Zero());
    if (n.has("sigma")) s.location.sigma = n.at("sigma").vector(6, 0.0);
    if (n.has("locked")) {
      const Node locked = n.at("locked");
      for (size_t i = 0; i < locked.array_size(); ++i) {
        const int c = location_component(locked.at(i).string());
        if (c < 0) locked.at(i).fail("one of \"x\", \"y\", \"z\", \"roll\", \"pitch\", \"yaw\"");
        s.location.locked[c] = true;
      }
    }
  }
  if (top.has("shape")) {
    const Node n = top.at("shape");
    n.expect_object({"basis", "width", "sigma", "clipped", "speed_sigma"});
    s.shape.basis = n.integer("basis", s.shape.basis, 1, 10000);
    s.shape.width = n.number("width", s.shape.width, 1e-6);
    s.shape.sigma = n.number("sigma", s.shape.sigma, 0.0);
    s.shape.clipped = n.boolean("clipped", s.shape.clipped);
    s.shape.speed_sigma = n.number("speed_sigma", s.shape.speed_sigma, 0.0);
  }
  if (top.has("ik")) {
    const Node n = top.at("ik");
    n.expect_object({"mode", "method", "max_iterations", "tolerance", "orientation_weight",
                     "restarts", "q0", "orientation_rpy"});
    const std::string mode = n.string("mode", "position");
    if (mode == "position") {
      s.ik.mode = IkMode::kPosition;
    } else if (mode == "pose") {
      s.ik.mode = IkMode::kPose;
    } else {
      n.at("mode").fail("\"position\" or \"pose\"");
    }
    if (n.has("method"))
      s.ik.method = ik_method_from_name(n.at("method").string(), file + ": ik.method");
    s.ik.max_iterations = n.integer("max_iterations", s.ik.max_iterations, 1, 100000);
    s.ik.tolerance = n.number("tolerance", s.ik.tolerance, 1e-15);
    s.ik.orientation_weight = n.number("orientation_weight", s.ik.orientation_weight, 1e-9);
    s.ik.restarts = n.integer("restarts", s.ik.restarts, 0, 100000);
    if (n.has("q0")) {
      const Node q0 = n.at("q0");
      s.ik.q0 = q0.vector(static_cast<int>(q0.array_size()));
    }
    s.ik.orientation_rpy = n.vector3("orientation_rpy", Eigen::Vector3d::Zero());
  }
  if (top.has("weights")) {
    const Node n = top.at("weights");
    n.expect_object({"w", "v1", "v2", "v3", "v4", "joint_acceleration"});
    s.v4_given = n.has("v4");
    s.weights.v4 = n.number("v4", s.weights.v4, 0.0);
    s.weights.w = n.number("w", s.weights.w, 0.0);
    s.weights.v1 = n.number("v1", s.weights.v1, 0.0);
    s.weights.v2 = n.number("v2", s.weights.v2, 0.0);
    s.weights.v3 = n.number("v3", s.weights.v3, 0.0);
    s.weights.joint_acceleration =
        n.number("joint_acceleration", s.weights.joint_acceleration, 0.0);
  }
  if (top.has("limits")) {
    const Node n = top.at("limits");
    n.expect_object(
        {"enabled", "velocity_scale", "acceleration", "effort_scale", "charge_from", "jerk"});
    LimitSettings& l = s.limits;
    l.enabled = n.boolean("enabled", l.enabled);
    l.velocity_scale = n.number("velocity_scale", l.velocity_scale, 1e-6);
    l.effort_scale = n.number("effort_scale", l.effort_scale, 1e-6);
    l.charge_from = n.number("charge_from", l.charge_from, 0.5, 1.0);
    if (n.has("acceleration")) {
      const Node a = n.at("acceleration");
      if (a.value().is_string() && a.value().get<std::string>() == "none") {
        l.acceleration_none = true;
      } else {
        l.acceleration = positive_numbers(
            a, "a number > 0 [rad/s^2 or m/s^2], an array of one per joint, or \"none\"");
      }
    }
    if (n.has("jerk")) {
      l.jerk = positive_numbers(n.at("jerk"),
                                "a number > 0 [rad/s^3 or m/s^3], or an array of one per joint");
    }
  }
  if (top.has("timing")) {
    const Node n = top.at("timing");
    n.expect_object({"mode", "rate", "grid", "torque"});
    const std::string mode = n.string("mode", "follow");
    if (mode == "follow") {
      s.timing.mode = TimingMode::kFollow;
    } else if (mode == "fastest") {
      s.timing.mode = TimingMode::kFastest;
    } else if (mode == "fixed") {
      s.timing.mode = TimingMode::kFixed;
    } else {
      n.at("mode").fail("\"follow\", \"fastest\" or \"fixed\"");
    }
    if (n.has("rate")) s.timing.rate = n.at("rate").number(1e-3, 1e6);
    s.timing.grid = n.integer("grid", s.timing.grid, 10, 1000000);
    s.timing.torque = n.boolean("torque", s.timing.torque);
  }
  if (top.has("collision")) {
    const Node n = top.at("collision");
    n.expect_object({"mode", "margin", "link_shapes", "self_collision"});
    const std::string mode = n.string("mode", "path");
    if (mode == "path") {
      s.collision.mode = Scene::Collision::Mode::kPath;
    } else if (mode == "arm") {
      s.collision.mode = Scene::Collision::Mode::kArm;
    } else {
      n.at("mode").fail("\"path\" (the end-effector path) or \"arm\" (every link)");
    }
    s.collision.margin = n.number("margin", s.collision.margin, 0.0);
    const std::string shapes = n.string("link_shapes", "urdf");
    if (shapes != "urdf" && shapes != "capsules")
      n.at("link_shapes").fail("\"urdf\" or \"capsules\"");
    s.collision.capsules = shapes == "capsules";
    s.collision.self_collision = n.boolean("self_collision", false);
  }
  if (top.has("obstacles")) {
    const Node list = top.at("obstacles");
    for (size_t i = 0; i < list.array_size(); ++i) {
      const Node o = list.at(i);
      if (!o.value().is_object()) o.fail("an object");
      s.obstacles.push_back(read_obstacle(o, static_cast<int>(i)));
    }
  }
  if (top.has("via_points")) {
    const Node list = top.at("via_points");
    for (size_t i = 0; i < list.array_size(); ++i) {
      const Node n = list.at(i);
      n.expect_object({"time", "phase", "position", "rpy", "speed", "tolerance"});
      ViaPoint v;
      if (n.has("time") == n.has("phase")) n.fail("an object with either \"time\" or \"phase\"");
      if (n.has("phase")) {
        v.phase = n.at("phase").number(0.0, 1.0);
      } else {
        v.time = n.at("time").number(0.0);
      }
      v.tolerance = n.number("tolerance", v.tolerance, 1e-6);
      v.position = n.at("position").vector3();
      if (n.has("rpy")) v.orientation = rpy_matrix(n.at("rpy").vector3());
      if (n.has("speed")) v.speed = n.at("speed").number(0.0);
      s.via_points.push_back(v);
    }
  }
  if (top.has("optimizer")) {
    const Node n = top.at("optimizer");
    n.expect_object({"method", "epsilon", "h", "rollouts", "updates", "seed", "min_total_cost",
                     "deliver", "decay", "min_sigma_fraction", "covariance", "covariance_rate",
                     "tolerance", "patience", "via_points"});
    const std::string via_points = n.string("via_points", "constrain");
    if (via_points == "constrain" || via_points == "cost") {
      s.optimizer.via_points =
          via_points == "cost" ? ViaPointHandling::kCost : ViaPointHandling::kConstrain;
    } else {
      n.at("via_points").fail("\"constrain\" or \"cost\"");
    }
    const std::string method = n.string("method", "reps");
    if (method == "reps") {
      s.optimizer.method = UpdaterMethod::kReps;
    } else if (method == "pi2") {
      s.optimizer.method = UpdaterMethod::kPi2;
    } else if (method == "cma-es") {
      s.optimizer.method = UpdaterMethod::kCmaes;
    } else {
      n.at("method").fail("\"reps\", \"pi2\" or \"cma-es\"");
    }
    const std::string deliver = n.string("deliver", "best");
    if (deliver == "best" || deliver == "last") {
      s.optimizer.deliver = deliver == "best" ? Delivery::kBest : Delivery::kLast;
    } else {
      n.at("deliver").fail("\"best\" or \"last\"");
    }
    if (n.has("decay")) {
      const Node d = n.at("decay");
      const double decay = d.value().is_number() ? d.value().get<double>() : 0.0;
      if (!(decay > 0.0 && decay <= 1.0)) d.fail("a number in (0, 1]");
      s.optimizer.decay = decay;
    }
    s.optimizer.min_sigma_fraction =
        n.number("min_sigma_fraction", s.optimizer.min_sigma_fraction, 0.0, 1.0);
    const std::string covariance = n.string("covariance", "fixed");
    if (covariance == "fixed" || covariance == "adapted") {
      s.optimizer.covariance =
          covariance == "fixed" ? CovarianceUpdate::kFixed : CovarianceUpdate::kAdapted;
    } else {
      n.at("covariance").fail("\"fixed\" or \"adapted\"");
    }
    s.optimizer.covariance_rate =
        n.number("covariance_rate", s.optimizer.covariance_rate, 0.0, 1.0);
    s.optimizer.tolerance = n.number("tolerance", s.optimizer.tolerance, 0.0);
    s.optimizer.patience = n.integer("patience", s.optimizer.patience, 1, 1000000);
    s.optimizer.epsilon = n.number("epsilon", s.optimizer.epsilon, 1e-9);
    s.optimizer.h = n.number("h", s.optimizer.h, 1e-9);
    s.optimizer.rollouts = n.integer("rollouts", s.optimizer.rollouts, 2, 100000);
    s.optimizer.updates = n.integer("updates", s.optimizer.updates, 0, 1000000);
    if (n.has("seed")) {
      const Node seed = n.at("seed");
      if (!seed.value().is_number_unsigned()) seed.fail("an integer >= 0");
      s.optimizer.seed = seed.value().get<std::uint64_t>();
    }
    s.optimizer.min_total_cost = n.number("min_total_cost", s.optimizer.min_total_cost);
  }
  return s;
}

}  // namespace

std::string scene_to_json(const Scene& s) {
  auto vec = [](const Eigen::VectorXd& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  };
  json j;
  j["name"] = s.name;
  j["robot"] = {{"urdf", s.robot.urdf},
                {"base_link", s.robot.base_link},
                {"tip_link", s.robot.tip_link},
                {"tool", {{"xyz", vec(s.robot.tool_xyz)}, {"rpy", vec(s.robot.tool_rpy)}}}};
  {
    const DemonstrationOptions& o = s.demonstration.options;
    json d = {{"file", s.demonstration.file}, {"scale", vec(s.demonstration.scale)},
              {"up_axis", o.up_axis},         {"max_gap", o.max_gap},
              {"smooth", o.smooth},           {"time_scale", s.demonstration.time_scale}};
    if (!o.format.empty()) d["format"] = o.format;
    if (o.markers.size() == 1) d["marker"] = o.markers[0];
    if (o.markers.size() > 1) d["markers"] = o.markers;
    if (!o.joint.empty()) d["joint"] = o.joint;
    if (!o.units.empty()) d["units"] = o.units;
    if (o.origin != "file") d["origin"] = o.origin;
    if (o.rate) d["rate"] = *o.rate;
    json trim = json::object();
    if (o.trim.start) trim["start"] = *o.trim.start;
    if (o.trim.end) trim["end"] = *o.trim.end;
    if (o.trim.first_frame) trim["first_frame"] = *o.trim.first_frame;
    if (o.trim.last_frame) trim["last_frame"] = *o.trim.last_frame;
    if (!trim.empty()) d["trim"] = trim;
    if (o.resample.rate) d["resample"] = {{"rate", *o.resample.rate}};
    if (o.resample.samples) d["resample"] = {{"samples", *o.resample.samples}};
    j["demonstration"] = d;
  }
  json locked = json::array();
  for (int c = 0; c < 6; ++c) {
    if (s.location.locked[c]) locked.push_back(location_component_names()[c]);
  }
  j["location"] = {{"xyz", vec(s.location.xyz)},
                   {"rpy", vec(s.location.rpy)},
                   {"sigma", vec(s.location.sigma)},
                   {"locked", locked}};
  j["shape"] = {{"basis", s.shape.basis},
                {"width", s.shape.width},
                {"sigma", s.shape.sigma},
                {"clipped", s.shape.clipped},
                {"speed_sigma", s.shape.speed_sigma}};
  j["ik"] = {{"mode", s.ik.mode == IkMode::kPose ? "pose" : "position"},
             {"method", ik_method_name(s.ik.method)},
             {"max_iterations", s.ik.max_iterations},
             {"tolerance", s.ik.tolerance},
             {"orientation_weight", s.ik.orientation_weight},
             {"restarts", s.ik.restarts},
             {"orientation_rpy", vec(s.ik.orientation_rpy)}};
  if (s.ik.q0) j["ik"]["q0"] = vec(*s.ik.q0);
  j["weights"] = {{"w", s.weights.w},
                  {"v1", s.weights.v1},
                  {"v2", s.weights.v2},
                  {"v3", s.weights.v3},
                  {"joint_acceleration", s.weights.joint_acceleration}};
  if (s.v4_given) j["weights"]["v4"] = s.weights.v4;
  j["limits"] = {{"enabled", s.limits.enabled},
                 {"velocity_scale", s.limits.velocity_scale},
                 {"effort_scale", s.limits.effort_scale},
                 {"charge_from", s.limits.charge_from}};
  if (s.limits.acceleration.size() == 1) j["limits"]["acceleration"] = s.limits.acceleration[0];
  if (s.limits.acceleration.size() > 1) j["limits"]["acceleration"] = s.limits.acceleration;
  if (s.limits.acceleration_none) j["limits"]["acceleration"] = "none";
  if (s.limits.jerk.size() == 1) j["limits"]["jerk"] = s.limits.jerk[0];
  if (s.limits.jerk.size() > 1) j["limits"]["jerk"] = s.limits.jerk;
  j["timing"] = {{"mode", timing_mode_name(s.timing.mode)}, {"torque", s.timing.torque}};
  if (s.timing.rate > 0.0) j["timing"]["rate"] = s.timing.rate;
  if (s.timing.grid > 0) j["timing"]["grid"] = s.timing.grid;
  j["collision"] = {{"mode", s.collision.mode == Scene::Collision::Mode::kArm ? "arm" : "path"},
                    {"margin", s.collision.margin},
                    {"link_shapes", s.collision.capsules ? "capsules" : "urdf"},
                    {"self_collision", s.collision.self_collision}};
  j["obstacles"] = json::array();
  for (const Obstacle& o : s.obstacles) j["obstacles"].push_back(obstacle_json(o));
  j["via_points"] = json::array();
  for (const ViaPoint& v : s.via_points) {
    json via = {{"position", vec(v.position)}, {"tolerance", v.tolerance}};
    if (v.phase) {
      via["phase"] = *v.phase;
    } else {
      via["time"] = v.time;
    }
    if (v.orientation) via["rpy"] = vec(matrix_rpy(*v.orientation));
    if (v.speed) via["speed"] = *v.speed;
    j["via_points"].push_back(via);
  }
  const char* method = s.optimizer.method == UpdaterMethod::kPi2     ? "pi2"
                       : s.optimizer.method == UpdaterMethod::kCmaes ? "cma-es"
                                                                     : "reps";
  j["optimizer"] = {
      {"method", method},
      {"epsilon", s.optimizer.epsilon},
      {"h", s.optimizer.h},
      {"rollouts", s.optimizer.rollouts},
      {"updates", s.optimizer.updates},
      {"seed", s.optimizer.seed},
      {"min_total_cost", s.optimizer.min_total_cost},
      {"deliver", s.optimizer.deliver == Delivery::kBest ? "best" : "last"},
      {"decay", s.optimizer.decay},
      {"min_sigma_fraction", s.optimizer.min_sigma_fraction},
      {"covariance", s.optimizer.covariance == CovarianceUpdate::kFixed ? "fixed" : "adapted"},
      {"covariance_rate", s.optimizer.covariance_rate},
      {"tolerance", s.optimizer.tolerance},
      {"patience", s.optimizer.patience},
      {"via_points", s.optimizer.via_points == ViaPointHandling::kCost ? "cost" : "constrain"}};
  return j.dump(2) + "\n";
}

}  // namespace isoemp
