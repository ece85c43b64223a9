#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "capture_picker.h"
#include "editor_document.h"
#include "file_dialog.h"
#include "optimization_session.h"
#include "run_panel.h"
#include "scene_view.h"
#include "user_files.h"

namespace isoemp {
class Renderer;
}

namespace isoemp::editor {

struct EditorOptions {
  std::string scene;        // opened at start ("" : the welcome screen)
  int threads = 0;          // the search's threads; 0: one per core but one, kept for the UI
  bool interactive = true;  // false (screenshots): no recovery offer, autosave or timings
  std::string assets_dir;   // the shipped scenes, offered on the welcome screen
  bool fast_motion = true;  // a picture that moves is drawn with one sample per pixel
};

// The editor, whatever made its window: the panels, the 3D view, the shortcuts and dialogs,
// over an EditorDocument and an OptimizationSession. Per frame the platform calls build_ui
// between ImGui::NewFrame and ImGui::Render, then draw_view, then renders ImGui's draw data.
class EditorApp {
 public:
  EditorApp(const EditorOptions& options, UserFiles files);
  ~EditorApp();

  void build_ui(double frame_seconds);
  void draw_view(Renderer& renderer, int framebuffer_width, int framebuffer_height);
  void drop_files(const std::vector<std::string>& paths);
  // What a file chosen in a dialog is for: "open", "save", "demonstration", "urdf", "mesh",
  // "results", "screenshot" or "frames" (the last two are written by the next draw_view).
  void use_path(const std::string& purpose, const std::string& path);
  // The window's close button: asks first when there are unsaved changes.
  void request_quit();
  // What "Unsaved changes" does with its buttons, for tests and scripts: "save", "save as",
  // "discard" or "cancel" (the next frame draws the dialog it leads to).
  void answer_unsaved(const std::string& choice);
  bool asking_unsaved() const { return static_cast<bool>(after_confirm_); }
  // The status bar's text and any banner or error message shown, for scripts.
  std::string status_text() const;
  bool quit() const { return quit_; }
  std::string title() const { return document_.title(); }

  EditorDocument& document() { return document_; }
  OptimizationSession& session() { return session_; }
  Playback& playback() { return playback_; }
  const OrbitCamera& camera() const { return scene_view_.camera; }
  const ViewRect& view_rect() const { return view_rect_; }
  // The last view taken from the search reflects the document as it is now.
  bool caught_up() const;
  // The marker or joint picker of the scene's capture (Scene tab "Pick...", and a dropped
  // capture with several markers or joints): open, its state, and its Use button.
  void open_picker();
  bool picker_open() const { return picker_open_; }
  CapturePicker& picker() { return picker_; }
  FileDialog& file_dialog() { return file_dialog_; }
  void use_picker();
  // Edit > Place near the robot: frame D moves so that the demonstration's bounding box is
  // centred in the robot's reachable workspace (sampled by FK); one undo step.
  void place_near_robot();

 private:
  void open_scene(const std::string& path);
  void import_demonstration(const std::string& path);
  void guard_unsaved(std::function<void()> then);
  void save(bool choose_path);
  void show_error(const std::string& message);
  void remember(const std::string& scene_path);  // in the recent files
  void shortcuts();
  void menu_bar();
  void welcome(const ViewRect& rect);
  void status_bar(float y, float height, double frame_seconds);
  void modals();
  void choose_export(const RunRequests& run);
  void autosave();
  ViewRect layout(float& menu_height, float& status_height) const;

  EditorOptions options_;
  UserFiles files_;
  EditorDocument document_;
  OptimizationSession session_;
  std::shared_ptr<const SessionView> view_;
  int posted_revision_ = -1;
  int framed_for_revision_ = -1;
  SceneView scene_view_;
  ViewRect view_rect_;
  Playback playback_;
  FileDialog file_dialog_;
  CapturePicker picker_;
  bool picker_open_ = false;
  // The duration of the capture the via-points were placed on, while a dropped capture of
  // unknown duration waits for its pick.
  std::optional<double> via_points_placed_on_;
  std::vector<std::string> recent_, shipped_;

  std::function<void()> after_confirm_;
  std::function<void()> after_save_;  // what waits for a Save As from "Unsaved changes"
  bool confirm_open_ = false;
  std::optional<UserFiles::Recovery> recovery_;
  bool recovery_open_ = false;
  std::string error_;
  bool error_open_ = false;
  std::string status_;
  bool quit_ = false;

  std::optional<std::string> pending_screenshot_, pending_frames_;
  // What the last 3D picture showed.
  struct ViewKey {
    const SessionView* view = nullptr;
    int revision = -1;
    Selection selection;
    Eigen::Vector4d camera_and_time = Eigen::Vector4d::Zero();
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    Eigen::Vector4i rect = Eigen::Vector4i::Zero();
    const void* simulated = nullptr;  // the Bullet replay shown, if any
    int preview = -1;                 // the picker's preview shown, if any
    bool operator==(const ViewKey& o) const {
      return view == o.view && revision == o.revision && selection == o.selection &&
             preview == o.preview && camera_and_time == o.camera_and_time && target == o.target &&
             rect == o.rect && simulated == o.simulated;
    }
  };
  ViewKey last_view_key_;
  bool view_smooth_ = false;
  double since_autosave_ = 0.0;
  int autosaved_revision_ = -1;
  std::vector<double> frame_times_;
};

}  // namespace isoemp::editor
