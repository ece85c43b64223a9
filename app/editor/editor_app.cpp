#include "editor_app.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>

#include <imgui.h>

#include "camera_control.h"
#include "capture_picker_panel.h"
#include "click_targets.h"
#include "common/error.h"
#include "demonstration/demonstration_loader.h"
#include "placement.h"
#include "render/headless_picture.h"
#include "render/png_image.h"
#include "render/renderer.h"
#include "report/result_writer.h"
#include "scene_panel.h"
#include "via_point_phase.h"

namespace isoemp::editor {
namespace fs = std::filesystem;
namespace {

constexpr float kLeftWidth = 350.0f;
constexpr float kRightWidth = 390.0f;
constexpr double kAutosaveSeconds = 5.0;
const std::vector<std::string> kDemonstrationExtensions = {".csv", ".trc", ".c3d", ".bvh"};

int search_threads(int requested) {
  if (requested > 0) return requested;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, cores - 1);
}

bool has_extension(const std::string& path, const std::vector<std::string>& extensions) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

const ImGuiWindowFlags kPanel = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

}  // namespace

EditorApp::EditorApp(const EditorOptions& options, UserFiles files)
    : options_(options), files_(std::move(files)), session_(search_threads(options.threads)) {
  if (options_.interactive) {
    try {
      recovery_ = files_.read_recovery();
      recovery_open_ = recovery_.has_value();
    } catch (const std::exception& e) {
      status_ = std::string("the recovery file could not be read: ") + e.what();
    }
  }
  // Read once: the welcome screen and the menu draw them every frame.
  recent_ = files_.recent();
  file_dialog_.set_recent_folders(files_.recent_folders());
  std::error_code ec;
  const std::string dir = options_.assets_dir + "/scenes";
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".json") shipped_.push_back(it->path().string());
  }
  std::sort(shipped_.begin(), shipped_.end());
  if (!options_.scene.empty()) open_scene(options_.scene);
  if (!options_.interactive) {  // a script or a screenshot: the motion's end, standing still
    playback_ = Playback{};
    playback_.playing = false;
    playback_.follow_end = true;
  }
}

EditorApp::~EditorApp() = default;

bool EditorApp::caught_up() const { return view_ && view_->scene_revision == document_.revision(); }

void EditorApp::remember(const std::string& scene_path) {
  files_.add_recent(scene_path);
  recent_ = files_.recent();
}

void EditorApp::show_error(const std::string& message) {
  error_ = message;
  error_open_ = true;
  status_ = message;
}

void EditorApp::open_scene(const std::string& path) {
  try {
    document_.open(path);
    if (options_.interactive) remember(path);
    status_ = "opened " + fs::path(path).filename().string();
    framed_for_revision_ = -1;
  } catch (const std::exception& e) {
    show_error(e.what());
  }
}

namespace {

// The status bar's note on via-points that moved with a capture of another duration.
std::string via_points_moved_text(int moved) {
  if (moved <= 0) return "";
  return "; " + std::to_string(moved) + (moved == 1 ? " via-point" : " via-points") +
         " moved to the same phase of the new capture";
}

}  // namespace

void EditorApp::import_demonstration(const std::string& path) {
  // The duration the via-points were placed on: the current capture's, or, while a dropped
  // capture still waits for its pick, the one before it.
  if (!picker_open_ || !via_points_placed_on_) {
    via_points_placed_on_ =
        document_.has_scene() ? capture_duration(document_.scene()) : std::nullopt;
  }
  const int moved = document_.import_demonstration(path, via_points_placed_on_);
  status_ = "demonstration " + fs::path(path).filename().string() + " placed at frame D" +
            via_points_moved_text(moved);
  if (moved >= 0) via_points_placed_on_.reset();
  picker_open_ = false;
  framed_for_revision_ = -1;  // the new path framed in its first picture
  try {  // several markers or joints: the user picks before the search can start
    if (needs_picker(inspect_capture(path))) open_picker();
  } catch (const std::exception&) {
    // the session reports the unreadable file in the view
  }
}

void EditorApp::open_picker() {
  if (!document_.has_scene()) return;
  try {
    picker_.load(document_.scene());
    if (picker_.info().format == "csv") {  // its columns are one point, nothing to pick
      status_ = "a CSV demonstration holds one point: no marker or joint to pick";
      return;
    }
    picker_open_ = true;
  } catch (const std::exception& e) {
    show_error(e.what());
  }
}

void EditorApp::use_picker() {
  if (!picker_open_ || !picker_.loaded()) return;
  const std::vector<std::string> labels = picker_.chosen_labels();
  std::string names;
  for (const std::string& l : labels) names += (names.empty() ? "" : ", ") + l;
  Scene picked = picker_.applied(document_.scene());
  // A capture of another duration: via-points given by time keep their phase, in this step.
  int moved = 0;
  if (via_points_placed_on_ && !picked.via_points.empty()) {
    const std::optional<double> duration = capture_duration(picked);
    if (duration) moved = keep_via_point_phase(picked, *via_points_placed_on_, *duration);
  }
  via_points_placed_on_.reset();
  document_.edit(picked, std::string(picker_.joints() ? "pick joint " : "pick markers ") + names);
  status_ = (picker_.joints()    ? "following joint "
             : labels.size() > 1 ? "following the mean of "
                                 : "following marker ") +
            names + via_points_moved_text(moved);
  picker_open_ = false;
  framed_for_revision_ = -1;
}

void EditorApp::place_near_robot() {
  const Scene& scene = document_.scene();
  if (!view_ || !view_->problem || !view_->scene ||
      view_->scene->demonstration.file != scene.demonstration.file ||
      view_->scene->demonstration.scale != scene.demonstration.scale) {
    status_ = "place near the robot: the robot and the demonstration are not loaded yet";
    return;
  }
  document_.edit(placed_near_robot(scene, *view_->problem), "place near the robot");
  document_.end_drag();
  status_ =
      "frame D placed near the robot: its demonstration is centred in the reachable "
      "workspace";
}

void EditorApp::guard_unsaved(std::function<void()> then) {
  if (document_.has_scene() && document_.dirty()) {
    after_confirm_ = std::move(then);
    confirm_open_ = true;
  } else {
    then();
  }
}

std::string EditorApp::status_text() const {
  std::string text = status_;
  if (view_) {
    if (!view_->message.empty()) text += "\n" + view_->message;
    if (!view_->error.empty()) text += "\nThe scene cannot be searched: " + view_->error;
    if (const Snapshot* s = view_->latest(); s && s->e.mean() > 0.05)
      text += "\nThe robot misses the trajectory";
  }
  if (!error_.empty()) text += "\n" + error_;
  if (file_dialog_.is_open() && !file_dialog_.message().empty())
    text += "\n" + file_dialog_.message();
  return text;
}

void EditorApp::answer_unsaved(const std::string& choice) {
  auto then = std::move(after_confirm_);
  after_confirm_ = nullptr;
  if (choice == "save as" || (choice == "save" && document_.path().empty())) {
    // Choose a path; the pending quit or open follows once the scene is saved there.
    after_save_ = std::move(then);
    save(true);
  } else if (choice == "save") {
    save(false);
    if (!document_.dirty() && then) then();
  } else if (choice == "discard") {
    files_.clear_recovery();
    if (then) then();
  }
}

void EditorApp::save(bool choose_path) {
  if (!document_.has_scene()) return;
  if (choose_path || document_.path().empty()) {
    file_dialog_.open("Save scene as", "save", {".json"}, document_.path(), true);
    return;
  }
  try {
    document_.save();
    remember(document_.path());
    files_.clear_recovery();
    status_ = "saved " + document_.path();
  } catch (const std::exception& e) {
    show_error(e.what());
  }
}

void EditorApp::request_quit() {
  guard_unsaved([this] { quit_ = true; });
}

void EditorApp::drop_files(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    if (has_extension(p, {".json"})) {
      guard_unsaved([this, p] { open_scene(p); });
    } else if (has_extension(p, kDemonstrationExtensions)) {
      if (!document_.has_scene()) {
        show_error(p + ": open a scene first, then drop the demonstration on it");
        continue;
      }
      import_demonstration(p);
    } else {
      show_error(p + ": expected a scene (.json) or a demonstration (.csv, .trc, .c3d, .bvh)");
    }
  }
}

void EditorApp::use_path(const std::string& purpose, const std::string& path) {
  try {
    if (purpose == "open") {
      guard_unsaved([this, path] { open_scene(path); });
    } else if (purpose == "save") {
      document_.save_as(path);
      remember(path);
      files_.clear_recovery();
      status_ = "saved " + path;
      if (auto then = std::move(after_save_)) {  // the quit or open that asked for the save
        after_save_ = nullptr;
        then();
      }
    } else if (purpose == "demonstration") {
      import_demonstration(path);
    } else if (purpose == "urdf" || purpose == "mesh") {
      Scene s = document_.scene();
      const std::string base = fs::absolute(s.path.empty() ? "." : s.path).parent_path().string();
      const std::string stored =
          s.path.empty() ? path : fs::path(path).lexically_relative(base).string();
      if (purpose == "urdf") {
        s.robot.urdf = stored;
      } else if (document_.selection.kind == Selection::Kind::kObstacle) {
        Obstacle& o = s.obstacles.at(document_.selection.index);
        o.type = Obstacle::Type::kMesh;
        o.mesh = stored;
      }
      document_.edit(s, "choose " + purpose);
    } else if (purpose == "results") {
      if (!view_ || !view_->problem || !view_->result) throw Error("nothing to export yet");
      write_results(path, {*view_->scene, *view_->problem, view_->history, *view_->result,
                           view_->history.back()->seconds});
      status_ = "results written to " + path + "/";
    } else if (purpose == "screenshot") {
      pending_screenshot_ = path;
    } else if (purpose == "frames") {
      pending_frames_ = path;
    }
  } catch (const std::exception& e) {
    show_error(e.what());
  }
}

void EditorApp::choose_export(const RunRequests& run) {
  const std::string name = document_.scene().name;
  if (run.export_results)
    file_dialog_.open("Export results (a folder)", "results", {}, "results/" + name, true);
  if (run.export_screenshot)
    file_dialog_.open("Export screenshot", "screenshot", {".png"}, name + ".png", true);
  if (run.export_frames)
    file_dialog_.open("Export frames (a folder)", "frames", {}, "frames/" + name, true);
}

void EditorApp::shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  const bool ctrl = io.KeyCtrl;
  if (ctrl && ImGui::IsKeyPressed('Z', false)) {
    if (io.KeyShift)
      document_.redo();
    else
      document_.undo();
  }
  if (ctrl && ImGui::IsKeyPressed('Y', false)) document_.redo();
  if (ctrl && ImGui::IsKeyPressed('S', false)) save(io.KeyShift);
  if (ctrl && ImGui::IsKeyPressed('O', false))
    file_dialog_.open("Open scene", "open", {".json"}, document_.path(), false);
  if (ctrl && ImGui::IsKeyPressed('Q', false)) request_quit();
  if (ctrl || !document_.has_scene()) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false)) document_.delete_selected();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) document_.selection = {};
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false) && view_) {
    if (view_->running)
      session_.pause();
    else
      session_.run();
  }
  if (ImGui::IsKeyPressed('N', false)) session_.step();
  if (ImGui::IsKeyPressed('F', false)) scene_view_.frame_all(document_, *view_, view_rect_);
  if (ImGui::IsKeyPressed('1', false))
    scene_view_.camera = preset_view(scene_view_.camera, ViewPreset::kTop);
  if (ImGui::IsKeyPressed('2', false))
    scene_view_.camera = preset_view(scene_view_.camera, ViewPreset::kFront);
  if (ImGui::IsKeyPressed('3', false))
    scene_view_.camera = preset_view(scene_view_.camera, ViewPreset::kSide);
}

void EditorApp::menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  const bool scene = document_.has_scene();
  if (clickable_menu("File", "File/")) {
    if (clickable(ImGui::MenuItem("Open scene...", "Ctrl+O"), "File/Open scene..."))
      file_dialog_.open("Open scene", "open", {".json"}, document_.path(), false);
    if (clickable_menu("Open recent", "File/Open recent/")) {
      if (recent_.empty()) ImGui::TextDisabled("(none yet)");
      for (const std::string& p : recent_) {
        if (clickable(ImGui::MenuItem(p.c_str()), "File/Open recent/" + p))
          guard_unsaved([this, p] { open_scene(p); });
      }
      ImGui::EndMenu();
    }
    if (clickable(ImGui::MenuItem("Save", "Ctrl+S", false, scene), "File/Save")) save(false);
    if (clickable(ImGui::MenuItem("Save as...", "Ctrl+Shift+S", false, scene), "File/Save as..."))
      save(true);
    ImGui::Separator();
    if (clickable(ImGui::MenuItem("Import demonstration...", nullptr, false, scene),
                  "File/Import demonstration..."))
      file_dialog_.open("Import demonstration", "demonstration", kDemonstrationExtensions,
                        document_.scene().resolve(document_.scene().demonstration.file), false);
    ImGui::Separator();
    const bool result = view_ && view_->latest();
    RunRequests run;
    run.export_results = clickable(ImGui::MenuItem("Export results...", nullptr, false, result),
                                   "File/Export results...");
    run.export_screenshot =
        clickable(ImGui::MenuItem("Export screenshot...", nullptr, false, result),
                  "File/Export screenshot...");
    run.export_frames = clickable(ImGui::MenuItem("Export frames...", nullptr, false, result),
                                  "File/Export frames...");
    choose_export(run);
    ImGui::Separator();
    if (clickable(ImGui::MenuItem("Quit", "Ctrl+Q"), "File/Quit")) request_quit();
    ImGui::EndMenu();
  }
  if (clickable_menu("Edit", "Edit/")) {
    const auto& h = document_.history();
    const std::string undo = "Undo " + h.undo_label(), redo = "Redo " + h.redo_label();
    if (clickable(ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, h.can_undo()), "Edit/Undo",
                  "Edit/" + undo))
      document_.undo();
    if (clickable(ImGui::MenuItem(redo.c_str(), "Ctrl+Y", false, h.can_redo()), "Edit/Redo",
                  "Edit/" + redo))
      document_.redo();
    ImGui::Separator();
    if (clickable(ImGui::MenuItem("Place near the robot", nullptr, false, scene),
                  "Edit/Place near the robot"))
      place_near_robot();
    if (clickable(ImGui::MenuItem("Select frame D", nullptr, false, scene), "Edit/Select frame D"))
      document_.selection = {Selection::Kind::kFrameD, -1};
    if (clickable(ImGui::MenuItem("Delete selection", "Del", false,
                                  document_.selection.kind == Selection::Kind::kObstacle ||
                                      document_.selection.kind == Selection::Kind::kViaPoint),
                  "Edit/Delete selection"))
      document_.delete_selected();
    ImGui::EndMenu();
  }
  if (clickable_menu("View", "View/")) {
    if (clickable(ImGui::MenuItem("Frame all", "F", false, scene), "View/Frame all"))
      scene_view_.frame_all(document_, *view_, view_rect_);
    if (clickable(ImGui::MenuItem("Top", "1"), "View/Top"))
      scene_view_.camera = preset_view(scene_view_.camera, ViewPreset::kTop);
    if (clickable(ImGui::MenuItem("Front", "2"), "View/Front"))
      scene_view_.camera = preset_view(scene_view_.camera, ViewPreset::kFront);
    if (clickable(ImGui::MenuItem("Side", "3"), "View/Side"))
      scene_view_.camera = preset_view(scene_view_.camera, ViewPreset::kSide);
    ImGui::EndMenu();
  }
  if (clickable_menu("Search", "Search/")) {
    const bool ready = view_ && view_->problem;
    const std::string run = view_ && view_->running ? "Pause" : "Run";
    if (clickable(ImGui::MenuItem(run.c_str(), "Space", false, ready), "Search/" + run)) {
      if (view_->running)
        session_.pause();
      else
        session_.run();
    }
    if (clickable(ImGui::MenuItem("Step one update", "N", false, ready), "Search/Step one update"))
      session_.step();
    if (clickable(ImGui::MenuItem("Reset", nullptr, false, ready), "Search/Reset"))
      session_.reset();
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

ViewRect EditorApp::layout(float& menu_height, float& status_height) const {
  const ImGuiIO& io = ImGui::GetIO();
  menu_height = ImGui::GetFrameHeight();
  status_height = ImGui::GetFrameHeight() + 4.0f;
  const bool panels = document_.has_scene();
  ViewRect r;
  r.x = panels ? kLeftWidth : 0.0f;
  r.y = menu_height;
  r.width = std::max(1.0f, io.DisplaySize.x - (panels ? kLeftWidth + kRightWidth : 0.0f));
  r.height = std::max(1.0f, io.DisplaySize.y - menu_height - status_height);
  return r;
}

void EditorApp::welcome(const ViewRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x + rect.width * 0.5f, rect.y + rect.height * 0.4f),
                          ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::Begin("Welcome to isoemp", nullptr, kPanel | ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextUnformatted(
      "Open a scene: File > Open, drop a .json file on this window,\nor pick one below. Then "
      "drop a demonstration (.csv, .trc, .c3d, .bvh)\nonto it, place frame D, and press Run.");
  ImGui::Separator();
  if (!recent_.empty()) ImGui::TextDisabled("Recent");
  for (const std::string& p : recent_) {
    if (clickable(ImGui::Selectable(p.c_str()), p)) open_scene(p);
  }
  if (!shipped_.empty()) ImGui::TextDisabled("Shipped scenes");
  for (const std::string& p : shipped_) {
    const std::string name = fs::path(p).filename().string();
    if (clickable(ImGui::Selectable(name.c_str()), name)) open_scene(p);
  }
  ImGui::End();
}

void EditorApp::status_bar(float y, float height, double frame_seconds) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, y));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 2));
  ImGui::Begin("##status", nullptr,
               kPanel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  std::string text = status_;
  if (view_ && !view_->message.empty()) text = view_->message;
  if (view_ && view_->running) text = "searching...";
  ImGui::TextUnformatted(text.c_str());
  ImGui::End();
  ImGui::PopStyleVar();
  if (!options_.interactive) return;  // screenshots do not depend on the machine's speed

  // The frame time overlay, in the view's top-right corner.
  frame_times_.push_back(frame_seconds);
  if (frame_times_.size() > 60) frame_times_.erase(frame_times_.begin());
  std::vector<double> sorted = frame_times_;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  ImGui::SetNextWindowPos(ImVec2(view_rect_.x + view_rect_.width - 8, view_rect_.y + 8),
                          ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.55f);
  ImGui::Begin("##timing", nullptr,
               kPanel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::Text("%.1f ms  %.0f fps", 1000.0 * median, median > 0 ? 1.0 / median : 0.0);
  if (view_ && view_->running) ImGui::Text("%.1f updates/s", view_->updates_per_second);
  ImGui::End();
}

void EditorApp::modals() {
  if (auto chosen = file_dialog_.draw()) {
    if (options_.interactive) files_.add_recent_folder(fs::path(*chosen).parent_path().string());
    use_path(file_dialog_.purpose(), *chosen);
  }
  if (after_save_ && !file_dialog_.is_open()) after_save_ = nullptr;  // the Save As was cancelled

  if (confirm_open_) {
    ImGui::OpenPopup("Unsaved changes");
    confirm_open_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Save the changes to %s first?", document_.title().c_str());
    std::string choice;
    if (clickable(ImGui::Button("Save", ImVec2(90, 0)), "Save")) choice = "save";
    ImGui::SameLine();
    if (clickable(ImGui::Button("Save as...", ImVec2(90, 0)), "Save as...")) choice = "save as";
    ImGui::SameLine();
    if (clickable(ImGui::Button("Discard", ImVec2(90, 0)), "Discard")) choice = "discard";
    ImGui::SameLine();
    if (clickable(ImGui::Button("Cancel", ImVec2(90, 0)), "Cancel")) choice = "cancel";
    if (!choice.empty()) answer_unsaved(choice);
    if (!after_confirm_) ImGui::CloseCurrentPopup();  // answered (here or by a script)
    ImGui::EndPopup();
  }

  if (recovery_open_) {
    ImGui::OpenPopup("Recover unsaved scene?");
    recovery_open_ = false;
  }
  if (ImGui::BeginPopupModal("Recover unsaved scene?", nullptr,
                             ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The editor stopped with unsaved changes to %s (autosaved %s).",
                recovery_->original_path.empty() ? "a new scene" : recovery_->original_path.c_str(),
                recovery_->saved_at.c_str());
    if (clickable(ImGui::Button("Recover", ImVec2(110, 0)), "Recover")) {
      document_.adopt_recovered(recovery_->scene, recovery_->original_path);
      framed_for_revision_ = -1;
      status_ = "recovered the autosave: save it to keep it";
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (clickable(ImGui::Button("Discard it", ImVec2(110, 0)), "Discard it")) {
      files_.clear_recovery();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  if (error_open_) {
    ImGui::OpenPopup("Error");
    error_open_ = false;
  }
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
    ImGui::TextUnformatted(error_.c_str());
    ImGui::PopTextWrapPos();
    if (clickable(ImGui::Button("OK", ImVec2(90, 0)), "OK") ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false))
      error_.clear();
    if (error_.empty()) ImGui::CloseCurrentPopup();  // answered (here or by a script)
    ImGui::EndPopup();
  }
}

void EditorApp::autosave() {
  if (!options_.interactive || !document_.has_scene()) return;
  if (!document_.dirty() || document_.revision() == autosaved_revision_) return;
  if (since_autosave_ < kAutosaveSeconds) return;
  since_autosave_ = 0.0;
  try {
    files_.write_recovery(document_.scene(), document_.path());
    autosaved_revision_ = document_.revision();
  } catch (const std::exception& e) {
    status_ = std::string("autosave failed: ") + e.what();
  }
}

void EditorApp::build_ui(double frame_seconds) {
  begin_click_frame();
  since_autosave_ += frame_seconds;
  if (document_.has_scene() && document_.revision() != posted_revision_) {
    session_.set_scene(document_.scene(), document_.revision());
    posted_revision_ = document_.revision();
  }
  view_ = session_.view();
  const SessionView& view = *view_;

  float menu_height = 0, status_height = 0;
  view_rect_ = layout(menu_height, status_height);
  // A newly opened scene is framed once its first picture exists.
  if (document_.has_scene() && framed_for_revision_ < 0 && view.latest() &&
      view.scene_revision == document_.revision()) {
    scene_view_.frame_all(document_, view, view_rect_);
    framed_for_revision_ = document_.revision();
  }
  if (view.problem) {
    // Playback runs on the delivered timing of the result (what export writes).
    const double duration = std::max(
        playback_.timing.of(view.problem, view.result).timing.duration, view.problem->dt);
    if (playback_.follow_end) {
      playback_.time = duration;
    } else if (playback_.playing) {
      playback_.time = std::fmod(playback_.time + frame_seconds * playback_.speed, duration);
    }
    playback_.time = std::clamp(playback_.time, 0.0, duration);
  }

  shortcuts();
  menu_bar();
  const ImGuiIO& io = ImGui::GetIO();
  if (document_.has_scene()) {
    const float panel_height = io.DisplaySize.y - menu_height - status_height;
    ImGui::SetNextWindowPos(ImVec2(0, menu_height));
    ImGui::SetNextWindowSize(ImVec2(kLeftWidth, panel_height));
    ImGui::Begin("Scene", nullptr, kPanel);
    SceneRequests requests;
    draw_scene_panel(document_, view, requests);
    ImGui::End();
    if (requests.browse_urdf)
      file_dialog_.open("Choose the robot's URDF", "urdf", {".urdf"},
                        document_.scene().resolve(document_.scene().robot.urdf), false);
    if (requests.browse_demonstration)
      file_dialog_.open("Import demonstration", "demonstration", kDemonstrationExtensions,
                        document_.scene().resolve(document_.scene().demonstration.file), false);
    if (requests.pick_points) open_picker();
    if (requests.place_near_robot) place_near_robot();
    if (requests.browse_mesh)
      file_dialog_.open("Choose a mesh", "mesh", {".stl", ".obj", ".dae"}, "", false);
    if (requests.add_via_point) {
      // On the adapted trajectory at that time, where the user will most likely refine it.
      Eigen::Vector3d at = document_.scene().location.xyz;
      if (view.latest() && view.problem) {
        const int T = static_cast<int>(view.latest()->X_W.rows());
        const int t = std::clamp(
            static_cast<int>(std::lround(requests.via_time / view.problem->dt)), 0, T - 1);
        at = view.latest()->X_W.row(t).transpose();
      }
      document_.add_via_point(requests.via_time, at);
    }

    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - kRightWidth, menu_height));
    ImGui::SetNextWindowSize(ImVec2(kRightWidth, panel_height));
    ImGui::Begin("Search", nullptr, kPanel);
    RunRequests run;
    draw_run_panel(session_, view, playback_, run);
    ImGui::End();
    choose_export(run);

    // While the picker is open its choice is the answer to "choose a marker": no banner.
    if (!view.error.empty() && view.scene_revision == document_.revision() && !picker_open_) {
      ImGui::SetNextWindowPos(ImVec2(view_rect_.x + 10, view_rect_.y + 10));
      ImGui::SetNextWindowSize(ImVec2(view_rect_.width - 20, 0));
      ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(150, 30, 30, 235));
      ImGui::Begin("##error", nullptr, kPanel | ImGuiWindowFlags_NoTitleBar);
      ImGui::TextWrapped("The scene cannot be searched: %s", view.error.c_str());
      ImGui::End();
      ImGui::PopStyleColor();
    } else if (const Snapshot* s = view.latest(); s && s->e.mean() > 0.05) {
      ImGui::SetNextWindowPos(ImVec2(view_rect_.x + 10, view_rect_.y + 10));
      ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(120, 90, 20, 220));
      ImGui::Begin("##reach", nullptr,
                   kPanel | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_AlwaysAutoResize);
      ImGui::Text(
          "The robot misses the trajectory by %.3f m on average: move frame D\n"
          "closer, or run the search.",
          s->e.mean());
      ImGui::End();
      ImGui::PopStyleColor();
    }
    // The picker belongs to the capture it listed: undoing the drop closes it.
    if (picker_open_ && picker_.file() != document_.scene().demonstration.file)
      picker_open_ = false;
    // Over the Scene panel, so that the preview in the view stays in sight.
    if (draw_capture_picker(picker_, picker_open_, 10, view_rect_.y + 40)) use_picker();
    scene_view_.interact(document_, view_rect_);
  } else {
    welcome(view_rect_);
  }
  status_bar(io.DisplaySize.y - status_height, status_height, frame_seconds);
  modals();
  autosave();
  end_click_frame();
}

void EditorApp::draw_view(Renderer& renderer, int framebuffer_width, int framebuffer_height) {
  const ImGuiIO& io = ImGui::GetIO();
  const float sx = io.DisplaySize.x > 0 ? framebuffer_width / io.DisplaySize.x : 1.0f;
  const float sy = io.DisplaySize.y > 0 ? framebuffer_height / io.DisplaySize.y : 1.0f;
  const int w = std::max(1, static_cast<int>(view_rect_.width * sx));
  const int h = std::max(1, static_cast<int>(view_rect_.height * sy));
  const int x = static_cast<int>(view_rect_.x * sx);
  const int y = framebuffer_height - static_cast<int>((view_rect_.y + view_rect_.height) * sy);
  if (!view_) return;
  // The 3D picture is drawn again only when something in it changed: while things move it is
  // drawn with one sample per pixel, straight into the window (llvmpipe spends most of a frame
  // on multisampling), and once they stop, once more smoothly into the renderer's buffer,
  // then copied from there.
  const Eigen::Vector4d pose(scene_view_.camera.azimuth, scene_view_.camera.elevation,
                             scene_view_.camera.distance, playback_.time);
  const DynamicsPlayback* simulated =
      playback_.simulate && playback_.dynamics.simulated ? &playback_.dynamics : nullptr;
  ViewKey key{view_.get(),
              document_.revision(),
              document_.selection,
              pose,
              scene_view_.camera.target,
              {w, h, x, y},
              simulated ? simulated->simulated.get() : nullptr,
              picker_open_ ? picker_.revision() : -1};
  const bool changed = !(key == last_view_key_);
  const bool smooth = !options_.fast_motion || !changed;
  RenderFrame frame;
  if (changed || (smooth && !view_smooth_) || pending_screenshot_ || pending_frames_) {
    const double path_time =
        view_->result ? playback_.timing.of(view_->problem, view_->result).timing.clock.path_time(
                            playback_.time)
                      : playback_.time;
    frame = scene_view_.frame(document_, *view_, path_time, simulated);
    if (picker_open_ && !picker_.preview().points.empty()) {
      // The chosen path before any search: thin teal where the file has it, magenta where
      // preparation filled a lost sample.
      const CapturePicker::Preview& p = picker_.preview();
      RenderFrame::Polyline line{p.points, {}, 2.0f};
      for (bool filled : p.filled)
        line.colors.push_back(filled ? Eigen::Vector4f(0.9f, 0.1f, 0.8f, 1.0f)
                                     : Eigen::Vector4f(0.0f, 0.6f, 0.6f, 1.0f));
      frame.lines.push_back(std::move(line));
    }
  }
  if (!changed && view_smooth_ && renderer.redraw(x, y)) {
    // nothing moved since the smooth picture
  } else {
    renderer.set_samples(smooth ? 4 : 0);
    renderer.draw(frame, scene_view_.camera, w, h, x, y);
    view_smooth_ = smooth;
  }
  last_view_key_ = key;
  try {
    if (pending_screenshot_) {
      view_smooth_ = false;  // render_image used the renderer's buffers
      write_png(*pending_screenshot_, renderer.render_image(frame, scene_view_.camera, w, h));
      status_ = "screenshot written to " + *pending_screenshot_;
    }
    if (pending_frames_ && view_->problem && view_->result) {
      view_smooth_ = false;  // the frames show the delivered result, as Export results does
      write_frames(renderer, *view_->problem, *view_->result, scene_view_.camera, w, h,
                   FrameOptions{}, 60, *pending_frames_);
      status_ = "60 frames written to " + *pending_frames_ + "/";
    }
  } catch (const std::exception& e) {
    show_error(e.what());
  }
  pending_screenshot_.reset();
  pending_frames_.reset();
}

}  // namespace isoemp::editor
