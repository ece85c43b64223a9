#include "scene_panel.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include <imgui.h>

#include "click_targets.h"
#include "editor_document.h"
#include "optimization_session.h"
#include "policy/location_transform.h"
#include "property_widgets.h"

namespace isoemp::editor {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ",") + s;
  return out;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  for (char c : text + ",") {
    if (c == ',') {
      const auto b = item.find_first_not_of(' '), e = item.find_last_not_of(' ');
      if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
      item.clear();
    } else {
      item += c;
    }
  }
  return out;
}

// Roll, pitch, yaw about fixed x, y, z (URDF's convention), and back.
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpy_of(const Eigen::Matrix3d& rotation) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation;
  return transform_to_location(T).tail<3>();  // yaw in (-pi, pi], as the user typed it
}

int index_of(const char* const items[], int count, const std::string& value) {
  for (int i = 0; i < count; ++i) {
    if (value == items[i]) return i;
  }
  return 0;
}

void scene_tab(PropertyEditor& p, SceneRequests& requests) {
  Scene& s = p.scene();
  if (ImGui::CollapsingHeader("Robot", ImGuiTreeNodeFlags_DefaultOpen)) {
    p.text("URDF", s.robot.urdf, "The robot's URDF, relative to the scene file.");
    ImGui::SameLine();
    if (clickable(ImGui::SmallButton("...##urdf"), "URDF ...")) requests.browse_urdf = true;
    p.text("base link", s.robot.base_link, "Where the chain starts; empty: the URDF's root.");
    p.text("tip link", s.robot.tip_link,
           "Where the chain ends; empty: the leaf with the longest movable chain.");
    p.vector3("tool xyz", s.robot.tool_xyz, 0.001, "%.3f m",
              "The tool frame (e.g. the club head) in the tip link's frame.");
  }
  if (ImGui::CollapsingHeader("Demonstration", ImGuiTreeNodeFlags_DefaultOpen)) {
    DemonstrationOptions& d = s.demonstration.options;
    p.text("file", s.demonstration.file,
           "CSV, TRC, C3D or BVH; drop a file on the window to replace it.");
    ImGui::SameLine();
    if (clickable(ImGui::SmallButton("...##demo"), "file ..."))
      requests.browse_demonstration = true;
    static const char* formats[] = {"auto", "csv", "trc", "c3d", "bvh"};
    int format = index_of(formats, 5, d.format.empty() ? "auto" : d.format);
    if (p.choice("format", format, formats, 5, "auto: from the file's extension."))
      d.format = format == 0 ? "" : formats[format];
    std::string markers = join(d.markers);
    // Room for the Pick... button after the label.
    const float pick_width = ImGui::CalcTextSize("Pick...").x +
                             2 * ImGui::GetStyle().FramePadding.x + ImGui::GetStyle().ItemSpacing.x;
    ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - pick_width);
    if (p.text("markers", markers,
               "C3D/TRC: the marker to follow, or several separated by commas for their mean."))
      d.markers = split(markers);
    ImGui::SameLine();
    if (clickable(ImGui::SmallButton("Pick...##markers"), "Pick...")) requests.pick_points = true;
    help_tooltip("Lists the file's markers (label, valid %, description) or joints (a tree).");
    ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - pick_width);
    p.text("joint", d.joint, "BVH: the joint to follow.");
    ImGui::SameLine();
    if (clickable(ImGui::SmallButton("Pick...##joint"), "Pick...##joint"))
      requests.pick_points = true;
    static const char* axes[] = {"x", "y", "z"};
    int up = index_of(axes, 3, d.up_axis);
    if (p.choice("up axis", up, axes, 3, "The file's up axis, turned onto +z."))
      d.up_axis = axes[up];
    static const char* units[] = {"as file", "m", "cm", "mm"};
    int unit = index_of(units, 4, d.units.empty() ? "as file" : d.units);
    if (p.choice("units", unit, units, 4, "Overrides the units the file states."))
      d.units = unit == 0 ? "" : units[unit];
    p.vector3("scale", s.demonstration.scale, 0.01, "%.2f",
              "Scales X_H per axis in D before the search (e.g. 3 to make a swing larger).");
    p.integer("smooth", d.smooth, 0, 101, "Centred moving average over this many samples; 0: off.");
    p.number("time scale", s.demonstration.time_scale, 0.01, 0.05, 100.0, "%.2fx",
             "Plays the prepared capture this many times slower (2: half the speed). Via-point "
             "times stretch with it and their speeds shrink by it.");
  }
  if (ImGui::CollapsingHeader("Frame D (placement)", ImGuiTreeNodeFlags_DefaultOpen)) {
    p.vector3("xyz", s.location.xyz, 0.005, "%.3f m",
              "The initial guess of where the demonstration's frame D sits in W. Drag the "
              "handles in the view, or type. Changing it restarts the search.");
    p.angles3("rpy", s.location.rpy, "Roll, pitch, yaw of D in W (the initial guess).");
    if (clickable(ImGui::Button("Place near the robot"), "Place near the robot"))
      requests.place_near_robot = true;
    help_tooltip(
        "Moves D so that the demonstration's bounding box is centred in the robot's reachable "
        "workspace (sampled by forward kinematics). One undo step.");
    ImGui::TextUnformatted("locked / sigma (m, rad)");
    help_tooltip(
        "sigma_L: the exploration std-dev of each placement component per update. A locked "
        "component never moves.");
    static const char* names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
    for (int i = 0; i < 6; ++i) {
      ImGui::PushID(i);
      bool locked = s.location.locked[i];
      if (p.check(names[i], locked, "Keep this component at its initial guess."))
        s.location.locked[i] = locked;
      ImGui::SameLine(90);
      ImGui::SetNextItemWidth(120);
      p.number("##sigma", s.location.sigma[i], 0.001, 0.0, 10.0, "%.3f",
               "sigma_L of this component.");
      ImGui::PopID();
    }
  }
  if (ImGui::CollapsingHeader("Shape", ImGuiTreeNodeFlags_DefaultOpen)) {
    p.integer("basis N", s.shape.basis, 2, 200,
              "Number of Gaussian basis functions of the shape theta_S. More: finer changes, "
              "more to search. Changing it restarts the search.");
    p.number("width", s.shape.width, 0.01, 0.1, 5.0, "%.2f",
             "Width of each basis function relative to their spacing.");
    p.number("sigma_S", s.shape.sigma, 0.001, 0.0, 1.0, "%.3f m",
             "Exploration std-dev of the shape weights; 0 freezes the shape (placement only).");
    p.number("speed sigma", s.shape.speed_sigma, 0.001, 0.0, 1.0, "%.3f m",
             "Extra independent noise on the weights around each via-point with a speed: the "
             "smooth noise alone cannot stretch the path there. 0: none.");
    p.check("clipped", s.shape.clipped,
            "Clipped smooth noise (paper Fig. 3): the ends may move. Off: start and goal are "
            "pinned.");
  }
}

void obstacle_fields(PropertyEditor& p, Obstacle& o, SceneRequests& requests) {
  p.text("name", o.name, "Shown in results and lists.");
  static const char* types[] = {"sphere", "box", "capsule", "mesh", "plane"};
  ImGui::Text("type: %s", types[static_cast<int>(o.type)]);
  if (o.type == Obstacle::Type::kPlane) {
    p.vector3("normal", o.normal, 0.01, "%.2f", "The half-space normal . x <= offset is solid.");
    p.number("offset", o.offset, 0.005, -100.0, 100.0, "%.3f m",
             "The plane's height along its normal.");
    return;
  }
  Eigen::Vector3d xyz = o.pose.translation();
  if (p.vector3("position", xyz, 0.005, "%.3f m", "The centre in W; drag the handles in the view."))
    o.pose.translation() = xyz;
  Eigen::Vector3d rpy = rpy_of(o.pose.rotation());
  if (o.type != Obstacle::Type::kSphere &&
      p.angles3("rpy", rpy, "Orientation: roll, pitch, yaw in W.")) {
    o.pose.linear() = rotation_from_rpy(rpy);
  }
  switch (o.type) {
    case Obstacle::Type::kSphere:
      p.number("radius", o.radius, 0.002, 0.001, 10.0, "%.3f m", "");
      break;
    case Obstacle::Type::kBox:
      p.vector3("size", o.size, 0.005, "%.3f m", "Full edge lengths along the box's axes.");
      o.size = o.size.cwiseMax(0.001);
      break;
    case Obstacle::Type::kCapsule:
      p.number("radius", o.radius, 0.002, 0.001, 10.0, "%.3f m", "");
      p.number("length", o.length, 0.005, 0.0, 10.0, "%.3f m",
               "Distance between the two sphere centres, along the local z axis.");
      break;
    case Obstacle::Type::kMesh:
      p.text("mesh", o.mesh, "STL, OBJ or DAE; collides as its convex hull.");
      ImGui::SameLine();
      if (clickable(ImGui::SmallButton("...##mesh"), "mesh ...")) requests.browse_mesh = true;
      p.vector3("scale", o.scale, 0.01, "%.3f", "");
      break;
    default:
      break;
  }
}

void objects_tab(PropertyEditor& p, EditorDocument& document, double duration,
                 SceneRequests& requests, int& add_obstacle, bool& remove) {
  Scene& s = p.scene();
  Selection& sel = document.selection;
  ImGui::TextUnformatted("Obstacles");
  if (clickable(ImGui::Button("+ sphere"), "+ sphere")) add_obstacle = 0;
  ImGui::SameLine();
  if (clickable(ImGui::Button("+ box"), "+ box")) add_obstacle = 1;
  ImGui::SameLine();
  if (clickable(ImGui::Button("+ capsule"), "+ capsule")) add_obstacle = 2;
  help_tooltip("Adds an obstacle in front of the robot; then drag it in the view.");
  if (ImGui::BeginListBox("##obstacles", ImVec2(-1, 5 * ImGui::GetTextLineHeightWithSpacing()))) {
    for (int i = 0; i < static_cast<int>(s.obstacles.size()); ++i) {
      const std::string name =
          s.obstacles[i].name.empty() ? "obstacle " + std::to_string(i + 1) : s.obstacles[i].name;
      const bool selected = sel.kind == Selection::Kind::kObstacle && sel.index == i;
      if (clickable(ImGui::Selectable((name + "##o" + std::to_string(i)).c_str(), selected), name))
        sel = {Selection::Kind::kObstacle, i};
    }
    ImGui::EndListBox();
  }
  if (sel.kind == Selection::Kind::kObstacle && sel.index < static_cast<int>(s.obstacles.size())) {
    ImGui::PushID("obstacle");
    obstacle_fields(p, s.obstacles[sel.index], requests);
    if (clickable(ImGui::Button("Delete obstacle"), "Delete obstacle")) remove = true;
    ImGui::PopID();
  }

  ImGui::Separator();
  ImGui::TextUnformatted("Via-points");
  static double pick = 0.0;
  pick = std::clamp(pick, 0.0, duration);
  ImGui::SetNextItemWidth(160);
  const double zero = 0.0;
  ImGui::SliderScalar("##time", ImGuiDataType_Double, &pick, &zero, &duration, "t = %.3f s");
  help_tooltip("Where on the demonstration the new via-point goes (its time).");
  ImGui::SameLine();
  if (clickable(ImGui::Button("+ via-point"), "+ via-point")) {
    requests.add_via_point = true;
    requests.via_time = pick;
  }
  if (ImGui::BeginListBox("##vias", ImVec2(-1, 4 * ImGui::GetTextLineHeightWithSpacing()))) {
    for (int i = 0; i < static_cast<int>(s.via_points.size()); ++i) {
      char name[64];
      const ViaPoint& v = s.via_points[i];
      if (v.phase) {
        std::snprintf(name, sizeof name, "via %d at phase %.3f##v%d", i + 1, *v.phase, i);
      } else {
        std::snprintf(name, sizeof name, "via %d at t = %.3f s##v%d", i + 1, v.time, i);
      }
      const bool selected = sel.kind == Selection::Kind::kViaPoint && sel.index == i;
      if (clickable(ImGui::Selectable(name, selected), "via " + std::to_string(i + 1)))
        sel = {Selection::Kind::kViaPoint, i};
    }
    ImGui::EndListBox();
  }
  if (sel.kind == Selection::Kind::kViaPoint && sel.index < static_cast<int>(s.via_points.size())) {
    ImGui::PushID("via");
    ViaPoint& v = s.via_points[sel.index];
    if (v.phase) {
      p.number("phase", *v.phase, 0.001, 0.0, 1.0, "%.3f",
               "When the trajectory must pass the point, as a fraction of the demonstration's "
               "duration: it keeps its place when the capture changes.");
    } else {
      p.number("time", v.time, 0.002, 0.0, duration, "%.3f s",
               "When the trajectory must pass the point, from the demonstration's start.");
    }
    p.number("tolerance", v.tolerance, 0.0005, 1e-6, 1.0, "%.4f m",
             "Met when the robot's path (FK) passes within this distance.");
    p.vector3("position", v.position, 0.005, "%.3f m", "In W; drag the handles in the view.");
    bool has_speed = v.speed.has_value();
    if (p.check("speed", has_speed, "Also ask for a horizontal speed there (x-y plane)."))
      v.speed = has_speed ? std::optional<double>(1.0) : std::nullopt;
    if (v.speed) {
      ImGui::SameLine();
      ImGui::SetNextItemWidth(120);
      p.number("m/s", *v.speed, 0.01, 0.0, 100.0, "%.2f", "The horizontal speed asked for.");
    }
    bool has_orientation = v.orientation.has_value();
    if (p.check("orientation", has_orientation,
                "Also ask for the end frame's orientation there (pose-mode IK)."))
      v.orientation = has_orientation ? std::optional<Eigen::Matrix3d>(Eigen::Matrix3d::Identity())
                                      : std::nullopt;
    if (v.orientation) {
      Eigen::Vector3d rpy = rpy_of(*v.orientation);
      if (p.angles3("rpy", rpy, "The end frame's roll, pitch, yaw in W."))
        v.orientation = rotation_from_rpy(rpy);
    }
    if (clickable(ImGui::Button("Delete via-point"), "Delete via-point")) remove = true;
    ImGui::PopID();
  }
}

void search_tab(PropertyEditor& p) {
  Scene& s = p.scene();
  if (ImGui::CollapsingHeader("Weights", ImGuiTreeNodeFlags_DefaultOpen)) {
    p.number("w", s.weights.w, 1.0, 0.0, 1e9, "%.4g",
             "Weight of the IK residual C_IK: how much the robot must be able to follow X_W.");
    p.number("v1", s.weights.v1, 0.1, 0.0, 1e9, "%.4g",
             "Dissimilarity to the demonstration: high keeps the shape, low lets it bend.");
    p.number("v2", s.weights.v2, 10.0, 0.0, 1e9, "%.4g",
             "Collision: penetration plus clearance below the margin.");
    p.number("v3", s.weights.v3, 1.0, 0.0, 1e9, "%.4g",
             "Via-points: distance (and speed, orientation) at their times.");
    p.number("joint accel.", s.weights.joint_acceleration, 0.001, 0.0, 1e9, "%.4g",
             "Squared joint accelerations: smoother robot motion.");
    // What the search charges: unless the scene sets v4, 0 where the timing keeps the limits.
    double v4 = s.v4_given || s.timing.mode == TimingMode::kFixed ? s.weights.v4 : 0.0;
    if (p.number("v4 (limits)", v4, 1.0, 0.0, 1e9, "%.4g",
                 "The robot's limits: the fraction by which |qd| and |qdd| exceed them, summed "
                 "over steps and joints. Off (0) under follow and fastest timing, which keep "
                 "the limits, unless set here; 100 under fixed.")) {
      s.weights.v4 = v4;
      s.v4_given = true;
    }
  }
  if (ImGui::CollapsingHeader("Limits", ImGuiTreeNodeFlags_DefaultOpen)) {
    p.check("enabled", s.limits.enabled,
            "Charge the URDF's joint velocity and acceleration limits (v4) and judge the "
            "result against them.");
    p.number("velocity scale", s.limits.velocity_scale, 0.01, 0.01, 10.0, "%.2f",
             "A safety fraction of the URDF velocity limits.");
    p.number("effort scale", s.limits.effort_scale, 0.01, 0.01, 10.0, "%.2f",
             "A fraction of the URDF effort limits (torque verdict and the Bullet replay).");
    p.number("charge from", s.limits.charge_from, 0.01, 0.5, 1.0, "%.2f",
             "The v4 term charges a joint rate from this fraction of its limit on, so that the "
             "search aims just inside the limit the verdict checks.");
    p.check("no acceleration limit", s.limits.acceleration_none,
            "Drop the 5 x velocity acceleration rule (ours, not a manufacturer's); velocity "
            "and torque still hold.");
    if (s.limits.jerk.size() <= 1) {
      double jerk = s.limits.jerk.empty() ? 0.0 : s.limits.jerk[0];
      if (p.number("jerk", jerk, 1.0, 0.0, 1e9, jerk > 0.0 ? "%.4g /s^3" : "none",
                   "A jerk limit for every joint [rad/s^3]; 0: none. The timing then averages "
                   "the time-optimal motion until the delivered samples keep it."))
        s.limits.jerk = jerk > 0.0 ? std::vector<double>{jerk} : std::vector<double>{};
    } else {
      ImGui::TextDisabled("jerk: one per joint (from the scene file)");
    }
  }
  if (ImGui::CollapsingHeader("Timing", ImGuiTreeNodeFlags_DefaultOpen)) {
    TimingSettings& t = s.timing;
    static const char* modes[] = {"follow", "fastest", "fixed"};
    int mode = static_cast<int>(t.mode);
    if (p.choice("timing mode", mode, modes, 3,
                 "follow: the demonstrated pace, slowed only where a limit binds. fastest: "
                 "time-optimal along the path. fixed: the demonstrated clock as is (the v4 term "
                 "then keeps the limits)."))
      t.mode = static_cast<TimingMode>(mode);
    p.number("rate", t.rate, 1.0, 0.0, 1e5, t.rate > 0.0 ? "%.4g Hz" : "the demonstration's",
             "Sample rate of the delivered trajectory [Hz]; 0: the demonstration's.");
    p.integer("grid", t.grid, 0, 1000000, "Grid intervals of the timing; 0: max(1000, 2 (T - 1)).");
    p.check("torque limits", t.torque,
            "Keep the URDF efforts through inverse dynamics (where the URDF has inertials).");
  }
  if (ImGui::CollapsingHeader("Collision", ImGuiTreeNodeFlags_DefaultOpen)) {
    static const char* modes[] = {"path", "arm"};
    int mode = static_cast<int>(s.collision.mode);
    if (p.choice("mode", mode, modes, 2,
                 "path: the end-effector path (the paper's). arm: every link of the robot."))
      s.collision.mode = static_cast<Scene::Collision::Mode>(mode);
    p.number("margin", s.collision.margin, 0.001, 0.0, 1.0, "%.3f m",
             "Clearance below which the collision cost starts.");
    if (s.collision.mode == Scene::Collision::Mode::kArm) {
      p.check("capsules", s.collision.capsules, "Cylinders of the links collide as capsules.");
      p.check("self-collision", s.collision.self_collision, "Links that share no joint.");
    }
  }
  if (ImGui::CollapsingHeader("IK", ImGuiTreeNodeFlags_DefaultOpen)) {
    static const char* modes[] = {"position", "pose"};
    int mode = static_cast<int>(s.ik.mode);
    if (p.choice("IK mode", mode, modes, 2,
                 "position: 3D end-effector path. pose: also the end frame's orientation."))
      s.ik.mode = static_cast<IkMode>(mode);
    static const char* methods[] = {"ours (LM)", "paper Alg. 1", "KDL NR_JL", "KDL LMA"};
    int method = static_cast<int>(s.ik.method);
    if (p.choice("IK method", method, methods, 4,
                 "ours: damped least squares with limits; the others for comparison."))
      s.ik.method = static_cast<IkMethod>(method);
    p.integer("iterations", s.ik.max_iterations, 1, 10000, "Per time step.");
    p.number("tolerance", s.ik.tolerance, 1e-5, 1e-9, 1.0, "%.1e",
             "Residual at which a step is solved.");
    p.integer("restarts", s.ik.restarts, 0, 1000, "Random restarts of the first step only.");
  }
  if (ImGui::CollapsingHeader("Optimizer", ImGuiTreeNodeFlags_DefaultOpen)) {
    static const char* methods[] = {"REPS", "PI^2"};
    int method = static_cast<int>(s.optimizer.method);
    if (p.choice("updater", method, methods, 2,
                 "REPS: KL-bounded weights (epsilon). PI^2: exponentiated costs (h)."))
      s.optimizer.method = static_cast<UpdaterMethod>(method);
    if (s.optimizer.method == UpdaterMethod::kReps)
      p.number("epsilon", s.optimizer.epsilon, 0.01, 0.01, 10.0, "%.2f",
               "REPS: the KL bound per update; larger moves faster, less safely.");
    else
      p.number("h", s.optimizer.h, 0.1, 0.1, 100.0, "%.1f", "PI^2: eliteness of the weighting.");
    p.integer("roll-outs", s.optimizer.rollouts, 2, 1000, "Noisy roll-outs per update.");
    p.integer("updates", s.optimizer.updates, 0, 100000, "K: number of updates.");
    int seed = static_cast<int>(s.optimizer.seed);
    if (p.integer("seed", seed, 0, 1 << 30, "The random seed; changing it restarts the search."))
      s.optimizer.seed = static_cast<std::uint64_t>(seed);
  }
}

}  // namespace

void draw_scene_panel(EditorDocument& document, const SessionView& view, SceneRequests& requests) {
  const double duration =
      view.problem ? view.problem->dt * std::max<Eigen::Index>(view.problem->X_H.rows() - 1, 1)
                   : 10.0;
  int add_obstacle = -1;
  bool remove = false;
  {
    PropertyEditor p(document);
    if (ImGui::BeginTabBar("scene tabs")) {
      if (clickable(ImGui::BeginTabItem("Scene"), "Scene")) {
        scene_tab(p, requests);
        ImGui::EndTabItem();
      }
      if (clickable(ImGui::BeginTabItem("Objects"), "Objects")) {
        objects_tab(p, document, duration, requests, add_obstacle, remove);
        ImGui::EndTabItem();
      }
      if (clickable(ImGui::BeginTabItem("Search"), "Search")) {
        search_tab(p);
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
  }
  // Structural edits after the fields, so that no field writes into a stale copy.
  static const Obstacle::Type kinds[] = {Obstacle::Type::kSphere, Obstacle::Type::kBox,
                                         Obstacle::Type::kCapsule};
  const Eigen::Vector3d ahead = document.scene().location.xyz + Eigen::Vector3d(0, 0, 0.3);
  if (add_obstacle >= 0) document.add_obstacle(kinds[add_obstacle], ahead);
  if (remove) document.delete_selected();
}

}  // namespace isoemp::editor
