// Every button and menu item a script can click, pressed with the mouse through ImGui's input
// (widget_click.h) as a person does, changes the editor as its shortcut does (the key, or the
// call the widget stands for); and the capture picker's Use, clicked so, applies the choice.
#include <cstdio>
#include <filesystem>
#include <functional>

#include <gtest/gtest.h>
#include <imgui.h>

#include "capture_files.h"
#include "click_targets.h"
#include "common/error.h"
#include "editor_host.h"
#include "editor_script.h"
#include "headless_platform.h"
#include "optimization_session.h"
#include "render/render_frame.h"
#include "scene/scene.h"
#include "scene_view.h"
#include "support/test_paths.h"
#include "widget_click.h"

namespace isoemp::editor {
namespace {

namespace fs = std::filesystem;

using test::right_hand_bvh;
using test::wrist_markers_c3d;

std::string scene_path() { return test::asset("scenes/letter_a_planar3r.json"); }

// One editor on OSMesa, driven frame by frame.
class Editor {
 public:
  explicit Editor(const std::string& scene = scene_path()) {
    setenv("ISOEMP_CONFIG_DIR", test::temp_path("editor_click_config").c_str(), 1);
    EditorOptions options;
    options.scene = scene;
    options.interactive = false;
    options.threads = 1;
    options.assets_dir = fs::path(scene_path()).parent_path().parent_path().string();
    host_ = std::make_unique<EditorHost>(options, true, 1100, 720);
    settle();
  }
  EditorApp& app() { return host_->app(); }
  EditorHost& host() { return *host_; }

  // A frame; then, unless a search is meant to run on, the search finishes what was queued.
  void frame(const std::function<void()>& input = nullptr) {
    host_->frame(1.0 / 60.0, input);
    if (wait) app().session().wait_idle();
  }
  void settle(int frames = 3) {
    for (int i = 0; i < frames; ++i) frame();
  }
  void click(const std::string& label) {
    click_widget(label, [this](const std::function<void()>& input) { frame(input); });
  }
  // A click on the status bar, which closes any menu.
  void click_nowhere() {
    for (bool down : {false, true, true, false}) {
      frame([&] {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y - 4);
        io.MouseDown[0] = down;
      });
    }
  }
  // A key pressed for a frame and let go in the next.
  void key(int code, bool ctrl = false, bool shift = false) {
    for (bool down : {true, false}) {
      frame([&] {
        ImGuiIO& io = ImGui::GetIO();
        io.KeyCtrl = ctrl && down;
        io.KeyShift = shift && down;
        io.KeysDown[code] = down;
      });
    }
  }
  void edit(const std::function<void(Scene&)>& change) {
    Scene s = app().document().scene();
    change(s);
    app().document().edit(s, "test edit");
    app().document().end_drag();
    settle();
  }

  // What a click or a shortcut can change, as text: the scene, its history and selection,
  // the camera, the dialogs, the picker, the search and the status.
  std::string state(bool with_updates = true) {
    EditorApp& a = app();
    std::string s;
    char line[256];
    if (a.document().has_scene()) {
      EditorDocument& d = a.document();
      s += scene_to_json(d.scene()) + "\n";
      s += "dirty " + std::to_string(d.dirty()) + " undo '" + d.history().undo_label() +
           "' redo '" + d.history().redo_label() + "'\n";
      s += "selection " + std::to_string(static_cast<int>(d.selection.kind)) + " " +
           std::to_string(d.selection.index) + "\n";
    }
    const OrbitCamera& c = a.camera();
    std::snprintf(line, sizeof line, "camera %.6f %.6f %.6f %.6f %.6f %.6f\n", c.azimuth,
                  c.elevation, c.distance, c.target.x(), c.target.y(), c.target.z());
    s += line;
    const FileDialog& f = a.file_dialog();
    if (f.is_open())
      s += "dialog " + f.purpose() + " in " + f.folder() + " name " + f.name() + "\n";
    if (a.picker_open()) {
      s += "picker";
      for (const std::string& l : a.picker().chosen_labels()) s += " " + l;
      s += "\n";
    }
    s += "unsaved " + std::to_string(a.asking_unsaved()) + " quit " + std::to_string(a.quit()) +
         "\n";
    const auto v = a.session().view();
    s += "running " + std::to_string(v->running);
    if (with_updates)
      s += " update " + std::to_string(v->latest() ? v->latest()->update : -1) + " done " +
           std::to_string(v->done);
    // The status names how far the robot misses, which moves with the updates too.
    if (with_updates) s += "\nstatus " + a.status_text() + "\n";
    return s;
  }

  bool wait = true;

 private:
  std::unique_ptr<EditorHost> host_;
};

std::string saved_copy(const std::string& name) {
  const std::string path = test::temp_path(name);
  fs::remove(path);
  return path;
}

// A button or menu item, how to get to it, and what its shortcut is.
struct ClickCase {
  std::string name;                       // the test's name
  std::vector<std::string> clicks;        // the labels pressed, in order
  std::function<void(Editor&)> setup;     // before, on both editors
  std::function<void(Editor&)> shortcut;  // the same change by key or by the call
  bool racy_updates = false;              // a running search: its update count varies
  std::string scene = scene_path();
};

void PrintTo(const ClickCase& c, std::ostream* os) { *os << c.name; }

void nothing(Editor&) {}

void run_short(Editor& e) {
  e.edit([](Scene& s) { s.optimizer.updates = 3; });
}
void run_long(Editor& e) {  // a search that runs while the test clicks
  e.edit([](Scene& s) { s.optimizer.updates = 20000; });
  e.wait = false;
  e.app().session().run();
  for (int i = 0; i < 1000 && !e.app().session().view()->running; ++i) e.frame();
  ASSERT_TRUE(e.app().session().view()->running);
}
void pause_then_settle(Editor& e) {
  e.app().session().wait_idle();
  e.wait = true;
}
void select_obstacle(Editor& e) { e.app().document().selection = {Selection::Kind::kObstacle, 0}; }
// The scene's obstacle as a mesh (a tetrahedron the test writes), selected.
void mesh_obstacle(Editor& e) {
  const std::string stl = test::write_temp_file(
      "click_tetrahedron.stl",
      "solid t\n"
      "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0.1 0 0\nvertex 0 0.1 0\n"
      "endloop\nendfacet\n"
      "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 0 0 0.1\nvertex 0.1 0 0\n"
      "endloop\nendfacet\n"
      "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0.1 0\nvertex 0 0 0.1\n"
      "endloop\nendfacet\n"
      "facet normal 1 1 1\nouter loop\nvertex 0.1 0 0\nvertex 0 0 0.1\nvertex 0 0.1 0\n"
      "endloop\nendfacet\n"
      "endsolid t\n");
  e.edit([&](Scene& s) {
    s.obstacles[0].type = Obstacle::Type::kMesh;
    s.obstacles[0].mesh = stl;
  });
  select_obstacle(e);
}
void with_via_point(Editor& e) {
  e.app().document().add_via_point(0.5, e.app().document().scene().location.xyz);
  e.app().document().selection = {Selection::Kind::kViaPoint, 0};
  e.settle();
}
void dirty(Editor& e) {
  e.edit([](Scene& s) { s.weights.v1 = 2; });
}
void saved_and_dirty(Editor& e, const std::string& name) {
  e.app().use_path("save", saved_copy(name));
  dirty(e);
}
void asking_to_quit(Editor& e) {
  dirty(e);
  e.app().request_quit();
  e.settle();
}
void dropped_c3d(Editor& e) {
  e.app().drop_files({wrist_markers_c3d()});
  e.settle();
  ASSERT_TRUE(e.app().picker_open());
}
void picker_closed(Editor& e) {
  dropped_c3d(e);
  e.click("Cancel");
  ASSERT_FALSE(e.app().picker_open());
}
void open_file_dialog(Editor& e) {
  e.app().file_dialog().open("Open scene", "open", {".json"}, scene_path(), false);
  e.settle();
}
int marker(Editor& e, const std::string& label) {
  const auto& points = e.app().picker().info().points;
  return static_cast<int>(std::find(points.begin(), points.end(), label) - points.begin());
}
void export_dialog(Editor& e, const std::string& title, const std::string& purpose,
                   const std::string& start) {
  e.app().file_dialog().open(title, purpose, {}, start, true);
}
void demonstration_dialog(Editor& e) {
  const Scene& s = e.app().document().scene();
  e.app().file_dialog().open("Import demonstration", "demonstration",
                             {".csv", ".trc", ".c3d", ".bvh"}, s.resolve(s.demonstration.file),
                             false);
}
// What the Objects tab's "+ sphere", "+ box" and "+ capsule" stand for: 0.3 m above frame D.
std::function<void(Editor&)> add(Obstacle::Type type) {
  return [type](Editor& e) {
    e.app().document().add_obstacle(
        type, e.app().document().scene().location.xyz + Eigen::Vector3d(0, 0, 0.3));
  };
}

std::vector<ClickCase> cases() {
  const auto key = [](int code, bool ctrl = false, bool shift = false) {
    return [=](Editor& e) { e.key(code, ctrl, shift); };
  };
  const std::string name = "letter_a_planar3r";
  const auto results_dialog = [=](Editor& e) {
    export_dialog(e, "Export results (a folder)", "results", "results/" + name);
  };
  const auto screenshot_dialog = [=](Editor& e) {
    export_dialog(e, "Export screenshot", "screenshot", name + ".png");
  };
  const auto frames_dialog = [=](Editor& e) {
    export_dialog(e, "Export frames (a folder)", "frames", "frames/" + name);
  };
  const auto two_updates = [](Editor& e) {
    e.app().session().step(2);
    e.settle();
  };
  const auto reset = [](Editor& e) { e.app().session().reset(); };
  const auto open_picker = [](Editor& e) { e.app().open_picker(); };
  std::vector<ClickCase> c = {
      // The Search panel.
      {"Run", {"Run"}, run_short, key(' ')},
      {"Continue",
       {"Continue"},
       [](Editor& e) {
         run_short(e);
         e.app().session().step(3);
         e.settle();
       },
       key(' ')},
      {"Pause", {"Pause"}, run_long, key(' '), true},
      {"Step", {"Step"}, nothing, key('N')},
      {"Reset", {"Reset"}, two_updates, reset},
      {"Results", {"Results..."}, nothing, results_dialog},
      {"Screenshot", {"Screenshot..."}, nothing, screenshot_dialog},
      {"Frames", {"Frames..."}, nothing, frames_dialog},
      // The Scene panel.
      {"BrowseUrdf",
       {"URDF ..."},
       nothing,
       [](Editor& e) {
         const Scene& s = e.app().document().scene();
         e.app().file_dialog().open("Choose the robot's URDF", "urdf", {".urdf"},
                                    s.resolve(s.robot.urdf), false);
       }},
      {"BrowseDemonstration", {"file ..."}, nothing, demonstration_dialog},
      {"PickMarkers", {"Pick..."}, picker_closed, open_picker},
      {"PickJoint", {"Pick...##joint"}, picker_closed, open_picker},
      {"PlaceNearTheRobot",
       {"Place near the robot"},
       nothing,
       [](Editor& e) { e.app().place_near_robot(); }},
      {"AddSphere", {"Objects", "+ sphere"}, nothing, add(Obstacle::Type::kSphere)},
      {"AddBox", {"Objects", "+ box"}, nothing, add(Obstacle::Type::kBox)},
      {"AddCapsule", {"Objects", "+ capsule"}, nothing, add(Obstacle::Type::kCapsule)},
      {"SelectObstacle", {"Objects", "forbidden area"}, nothing, select_obstacle},
      {"BrowseMesh",
       {"Objects", "mesh ..."},
       mesh_obstacle,
       [](Editor& e) {
         e.app().file_dialog().open("Choose a mesh", "mesh", {".stl", ".obj", ".dae"}, "", false);
       }},
      {"DeleteObstacle", {"Objects", "Delete obstacle"}, select_obstacle, key(kKeyDelete)},
      {"AddViaPoint",
       {"Objects", "+ via-point"},
       nothing,
       [](Editor& e) {  // at t = 0 (the time slider's start), on the adapted trajectory
         e.app().document().add_via_point(
             0.0, e.app().session().view()->latest()->X_W.row(0).transpose());
       }},
      {"SelectViaPoint",
       {"Objects", "via 1"},
       [](Editor& e) {
         with_via_point(e);
         e.app().document().selection = {};
       },
       [](Editor& e) {
         e.app().document().selection = {Selection::Kind::kViaPoint, 0};
       }},
      {"DeleteViaPoint", {"Objects", "Delete via-point"}, with_via_point, key(kKeyDelete)},
      // The capture picker.
      {"PickerMarker",
       {"RWristTop"},
       dropped_c3d,
       [](Editor& e) { e.app().picker().toggle(marker(e, "RWristTop")); }},
      {"PickerUse",
       {"Use"},
       [](Editor& e) {
         dropped_c3d(e);
         e.app().picker().choose_labels({"LWristTop", "RWristTop"});
         e.settle();
       },
       [](Editor& e) { e.app().use_picker(); }},
      {"PickerJoint",
       {"RightHand"},
       [](Editor& e) {
         e.app().drop_files({right_hand_bvh()});
         e.settle();
       },
       [](Editor& e) { e.app().picker().toggle(marker(e, "RightHand")); }},
      // Dialogs.
      {"UnsavedSave",
       {"Save"},
       [](Editor& e) {
         saved_and_dirty(e, "click_unsaved_save.json");
         e.app().request_quit();
         e.settle();
       },
       [](Editor& e) { e.app().answer_unsaved("save"); }},
      {"UnsavedSaveAs",
       {"Save as..."},
       asking_to_quit,
       [](Editor& e) { e.app().answer_unsaved("save as"); }},
      {"UnsavedDiscard",
       {"Discard"},
       asking_to_quit,
       [](Editor& e) { e.app().answer_unsaved("discard"); }},
      {"UnsavedCancel",
       {"Cancel"},
       asking_to_quit,
       [](Editor& e) { e.app().answer_unsaved("cancel"); }},
      {"DialogOpen", {"Open"}, open_file_dialog, key(kKeyEnter)},
      {"DialogCancel",
       {"Cancel"},
       open_file_dialog,
       [](Editor& e) { e.app().file_dialog().close(); }},
      {"DialogUp",
       {"Up"},
       open_file_dialog,
       [](Editor& e) {
         FileDialog& d = e.app().file_dialog();
         d.list(fs::path(d.folder()).parent_path().string());
       }},
      {"ErrorOk",
       {"OK"},
       [](Editor& e) {
         e.app().drop_files({"/no/such/notes.txt"});
         e.settle();
       },
       key(kKeyEnter)},
      // The menus.
      {"FileOpenScene", {"File/Open scene..."}, nothing, key('O', true)},
      {"FileSave",
       {"File/Save"},
       [](Editor& e) { saved_and_dirty(e, "click_file_save.json"); },
       key('S', true)},
      {"FileSaveAs", {"File/Save as..."}, nothing, key('S', true, true)},
      {"FileImportDemonstration", {"File/Import demonstration..."}, nothing, demonstration_dialog},
      {"FileExportResults", {"File/Export results..."}, nothing, results_dialog},
      {"FileExportScreenshot", {"File/Export screenshot..."}, nothing, screenshot_dialog},
      {"FileExportFrames", {"File/Export frames..."}, nothing, frames_dialog},
      {"FileQuit", {"File/Quit"}, nothing, key('Q', true)},
      {"EditUndo", {"Edit/Undo"}, dirty, key('Z', true)},
      {"EditRedo",
       {"Edit/Redo"},
       [](Editor& e) {
         dirty(e);
         e.app().document().undo();
       },
       key('Y', true)},
      {"EditPlaceNearTheRobot",
       {"Edit/Place near the robot"},
       nothing,
       [](Editor& e) { e.app().place_near_robot(); }},
      {"EditSelectFrameD",
       {"Edit/Select frame D"},
       nothing,
       [](Editor& e) {
         e.app().document().selection = {Selection::Kind::kFrameD, -1};
       }},
      {"EditDeleteSelection", {"Edit/Delete selection"}, select_obstacle, key(kKeyDelete)},
      {"ViewFrameAll", {"View/Frame all"}, key('1'), key('F')},
      {"ViewTop", {"View/Top"}, nothing, key('1')},
      {"ViewFront", {"View/Front"}, nothing, key('2')},
      {"ViewSide", {"View/Side"}, nothing, key('3')},
      {"SearchRun", {"Search/Run"}, run_short, key(' ')},
      {"SearchPause", {"Search/Pause"}, run_long, key(' '), true},
      {"SearchStep", {"Search/Step one update"}, nothing, key('N')},
      {"SearchReset", {"Search/Reset"}, two_updates, reset},
  };
  // The welcome screen's shipped scenes.
  ClickCase welcome{"WelcomeShippedScene", {"letter_a_planar3r.json"}, nothing, [](Editor& e) {
                      e.app().use_path("open", scene_path());
                    }};
  welcome.scene = "";
  c.push_back(welcome);
  return c;
}

class EveryClick : public ::testing::TestWithParam<ClickCase> {};

TEST_P(EveryClick, ChangesTheEditorAsItsShortcutDoes) {
  const ClickCase& c = GetParam();
  std::string before, clicked, expected;
  {
    Editor e(c.scene);
    c.setup(e);
    before = e.state(!c.racy_updates);
    for (const std::string& label : c.clicks) e.click(label);
    if (c.racy_updates) pause_then_settle(e);
    e.settle();
    clicked = e.state(!c.racy_updates);
  }
  {
    Editor e(c.scene);
    c.setup(e);
    c.shortcut(e);
    if (c.racy_updates) pause_then_settle(e);
    e.settle();
    expected = e.state(!c.racy_updates);
  }
  EXPECT_NE(clicked, before) << "clicking " << c.clicks.back() << " changed nothing";
  EXPECT_EQ(clicked, expected);
}

INSTANTIATE_TEST_SUITE_P(EditorClick, EveryClick, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<ClickCase>& info) {
                           return info.param.name;
                         });

// What the panels and menus draw (menus and tabs lead to the rest) has a case above.
TEST(EditorClick, EveryButtonAndMenuItemHasACase) {
  Editor e;
  std::vector<std::string> tested;
  for (const ClickCase& c : cases()) tested.insert(tested.end(), c.clicks.begin(), c.clicks.end());
  int items = 0;
  const auto check = [&](const std::string& prefix) {
    for (const ClickTarget& t : last_click_targets()) {
      if (t.label.rfind(prefix, 0) != 0 || t.label.back() == '/' || t.label == "Scene" ||
          t.label == "Objects" || t.label == "Search")
        continue;
      ++items;
      EXPECT_NE(std::find(tested.begin(), tested.end(), t.label), tested.end())
          << t.label << " has no case in EveryClick";
    }
  };
  check("");  // the Scene tab and the Search panel
  e.click("Objects");
  e.settle();
  check("");
  for (const char* menu : {"File/", "Edit/", "View/", "Search/"}) {
    e.click(menu);
    e.settle();
    check(menu);
    e.click_nowhere();
  }
  EXPECT_GE(items, 40);
}

TEST(EditorClick, ClickingWhatIsNotThereOrDisabledSaysSo) {
  Editor e;
  try {
    e.click("Launch rockets");
    FAIL();
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("no button or menu item 'Launch rockets' on screen"),
              std::string::npos)
        << err.what();
    EXPECT_NE(std::string(err.what()).find("Place near the robot"), std::string::npos)
        << "it lists what is on screen: " << err.what();
  }
  try {
    e.click("Edit/Redo");  // nothing to redo
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(std::string(err.what()), "'Edit/Redo' is disabled");
  }
}

// The session, with the mouse: a dropped 38-marker capture opens the picker, "WristTop"
// typed in its filter leaves two, both ticked, "Use (mean of 2)": the markers field fills, the
// banner goes, and Edit's undo names the pick. The robot stays in the view meanwhile.
TEST(EditorClick, TheCapturePickersUseAppliesTheMeanOfTwoWristMarkers) {
  Editor e;
  EditorApp& app = e.app();
  app.drop_files({wrist_markers_c3d()});
  e.settle();
  ASSERT_TRUE(app.picker_open());
  EXPECT_EQ(app.picker().info().points.size(), 38u);
  const auto waiting = app.session().view();
  EXPECT_NE(waiting->error.find("marker"), std::string::npos) << waiting->error;
  // The robot stands in the view while the capture waits for its markers.
  ASSERT_TRUE(waiting->robot);
  const RenderFrame picture = SceneView{}.frame(app.document(), *waiting, 0.0);
  EXPECT_EQ(picture.robot, waiting->robot);
  ASSERT_EQ(picture.poses.size(), 1u);
  EXPECT_EQ(picture.poses[0].q.size(), 3);

  e.click("filter");
  e.frame([] { ImGui::GetIO().AddInputCharactersUTF8("WristTop"); });
  e.settle();
  EXPECT_EQ(app.picker().filter, "WristTop");
  EXPECT_EQ(app.picker().visible().size(), 2u);
  EXPECT_EQ(find_click_target("LWristBot"), nullptr) << "filtered out";
  e.click("LWristTop");
  e.click("RWristTop");
  EXPECT_EQ(app.picker().chosen_labels(), (std::vector<std::string>{"LWristTop", "RWristTop"}));
  e.click("Use (mean of 2)");
  e.settle();
  EXPECT_FALSE(app.picker_open());
  EXPECT_EQ(app.document().scene().demonstration.options.markers,
            (std::vector<std::string>{"LWristTop", "RWristTop"}));
  EXPECT_TRUE(app.session().view()->error.empty()) << app.session().view()->error;
  EXPECT_EQ(app.status_text().find("cannot be searched"), std::string::npos) << app.status_text();
  EXPECT_EQ(app.document().history().undo_label(), "pick markers LWristTop, RWristTop");
  e.click("Edit/");
  e.settle();
  ASSERT_NE(find_click_target("Edit/Undo pick markers LWristTop, RWristTop"), nullptr);
}

// A drop-down chosen with the mouse changes the scene and is one undo step: the IK mode, the
// timing's mode (the Search tab's Timing block), the v4 weight a user sets under follow.
TEST(EditorClick, ChoicesFromDropDownsTakeEffectAndUndo) {
  Editor e;
  EditorDocument& d = e.app().document();
  ASSERT_EQ(d.scene().ik.mode, IkMode::kPosition);
  ASSERT_EQ(d.scene().timing.mode, TimingMode::kFollow);
  e.click("Search");
  e.settle();
  e.click("IK mode/");
  e.settle();
  e.click("IK mode/pose");
  e.settle();
  EXPECT_EQ(d.scene().ik.mode, IkMode::kPose);
  EXPECT_EQ(d.history().undo_label(), "edit IK mode");
  e.click("timing mode/");
  e.settle();
  e.click("timing mode/fastest");
  e.settle();
  EXPECT_EQ(d.scene().timing.mode, TimingMode::kFastest);
  EXPECT_EQ(d.history().undo_label(), "edit timing mode");
  ASSERT_TRUE(d.undo());
  EXPECT_EQ(d.scene().timing.mode, TimingMode::kFollow);
  EXPECT_EQ(d.scene().ik.mode, IkMode::kPose);
  ASSERT_TRUE(d.undo());
  EXPECT_EQ(d.scene().ik.mode, IkMode::kPosition);
}

}  // namespace
}  // namespace isoemp::editor

namespace isoemp::editor {
namespace {

// The same session as a script, headless: `click` there is the mouse through ImGui too.
TEST(EditorClick, AScriptPicksTwoMarkersWithTheMouseAndUndoesThePick) {
  Editor e;
  const std::string script = test::wrist_pick_script("click_picker.isoemp");
  try {
    run_editor_script(e.host(), script, true);
  } catch (const ScriptFailure& f) {
    FAIL() << f.message;
  }
  EXPECT_TRUE(e.app().document().scene().demonstration.options.markers.empty());
}

}  // namespace
}  // namespace isoemp::editor
