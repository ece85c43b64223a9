#include "editor_script.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include <imgui.h>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "editor_host.h"
#include "headless_platform.h"
#include "render/png_image.h"
#include "widget_click.h"

namespace isoemp::editor {
namespace {

using nlohmann::json;

// Words of a line: blanks separate, double quotes group (\" and \\ inside them), '#'
// at a word's start comments out the rest.
std::vector<std::string> words(const std::string& line, const std::string& where,
                               std::vector<size_t>* starts = nullptr, size_t* end = nullptr) {
  if (end) *end = line.size();
  std::vector<std::string> out;
  std::string word;
  bool quoted = false, any = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '\\' && i + 1 < line.size()) {
        word += line[++i];
      } else if (c == '"') {
        quoted = false;
      } else {
        word += c;
      }
    } else if (c == '#' && !any) {
      if (end) *end = i;
      break;  // a comment to the end of the line
    } else if (c == '"') {
      if (!any && starts) starts->push_back(i);
      quoted = any = true;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      if (any) out.push_back(word);
      word.clear();
      any = false;
    } else {
      if (!any && starts) starts->push_back(i);
      word += c;
      any = true;
    }
  }
  if (quoted) throw ScriptFailure{where + "a quote is not closed"};
  if (any) out.push_back(word);
  return out;
}

// "weights.v1", "obstacles[0].radius", "location.xyz[2]" as a JSON pointer into the scene.
json::json_pointer pointer(const std::string& path, const std::string& where) {
  std::string p;
  std::string part;
  const auto flush = [&] {
    if (!part.empty()) p += "/" + part;
    part.clear();
  };
  for (size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      flush();
    } else if (c == '[') {
      flush();
      const size_t close = path.find(']', i);
      if (close == std::string::npos) throw ScriptFailure{where + "a '[' without ']' in " + path};
      p += "/" + path.substr(i + 1, close - i - 1);
      i = close;
    } else {
      part += c;
    }
  }
  flush();
  if (p.empty()) throw ScriptFailure{where + "expected a JSON path such as weights.v1"};
  return json::json_pointer(p);
}

// VALUE as written after the path: JSON ("text", [1, 2], 0.5, true), else a bare word as text.
json value_of(const std::string& text, const std::string& where) {
  try {
    return json::parse(text);
  } catch (const std::exception&) {
    const bool bare = !text.empty() && text.find_first_of(" \t\"[]{},") == std::string::npos &&
                      !std::isdigit(static_cast<unsigned char>(text[0])) && text[0] != '-';
    if (bare) return json(text);
    throw ScriptFailure{where + "expected a JSON value (a number, true, \"text\", [1, 2]), got " +
                        text};
  }
}

bool same(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    return std::abs(x - y) <= 1e-9 * std::max({1.0, std::abs(x), std::abs(y)});
  }
  if (a.is_array() && b.is_array()) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
      if (!same(a[i], b[i])) return false;
    }
    return true;
  }
  return a == b;
}

struct Runner {
  EditorHost& host;
  bool headless;
  std::string where;
  std::string text;            // the line as written
  std::vector<size_t> starts;  // where each word starts in it
  size_t end = 0;              // where a comment starts, else its length

  // The line from word k on, as written (a JSON value keeps its quotes).
  std::string rest(size_t k) const {
    if (k >= starts.size()) return "";
    std::string r = text.substr(starts[k], end - starts[k]);
    while (!r.empty() && (r.back() == ' ' || r.back() == '\t' || r.back() == '\r')) r.pop_back();
    return r;
  }
  static std::string joined(const std::vector<std::string>& w, size_t from) {
    std::string out;
    for (size_t i = from; i < w.size(); ++i) out += (i > from ? " " : "") + w[i];
    return out;
  }

  EditorApp& app() { return host.app(); }

  // One frame, in a window at its own pace; headless, then the search is let finish what
  // was queued so that the next line sees its effect.
  void frame(const std::function<void()>& input = nullptr) {
    host.frame(1.0 / 60.0, input);
    if (headless) app().session().wait_idle();
    host.present();
  }
  void settle() {
    for (int i = 0; i < 3; ++i) frame();
  }
  // Until the view reflects the document's last edit (the search read it), at most 10 s.
  void catch_up() {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (app().document().has_scene() && !app().caught_up() &&
           std::chrono::steady_clock::now() < end) {
      frame();
      if (!headless) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  json scene_json() { return json::parse(scene_to_json(app().document().scene())); }

  void set(const std::string& path, const std::string& text) {
    json j = scene_json();
    const json::json_pointer p = pointer(path, where);
    if (!j.contains(p)) throw ScriptFailure{where + "the scene has no field " + path};
    j[p] = value_of(text, where);
    const Scene& now = app().document().scene();
    Scene changed;
    try {
      changed = parse_scene(j.dump(), now.path, "scene");
    } catch (const Error& e) {
      throw ScriptFailure{where + "set " + path + ": " + e.what()};
    }
    app().document().edit(changed, "edit " + path);
    app().document().end_drag();
  }

  void pick(const std::string& path, const std::string& text) {
    if (path != "demonstration.markers" && path != "demonstration.joint")
      throw ScriptFailure{where + "pick: expected demonstration.markers or demonstration.joint"};
    if (!app().picker_open()) click("Pick...");
    if (!app().picker_open())
      throw ScriptFailure{where +
                          "pick: the demonstration cannot be listed: " + app().status_text()};
    std::vector<std::string> labels;
    std::stringstream list(text);
    for (std::string l; std::getline(list, l, ',');) {
      if (!l.empty()) labels.push_back(l);
    }
    try {
      app().picker().choose_labels(labels);
    } catch (const Error& e) {
      throw ScriptFailure{where + "pick: " + e.what()};
    }
    frame();  // the preview is drawn
    click("Use");
  }

  // The widget pressed with the mouse, through ImGui (widget_click.h).
  void click(const std::string& label) {
    try {
      click_widget(label, [this](const std::function<void()>& input) { frame(input); });
    } catch (const Error& e) {
      throw ScriptFailure{where + "click: " + e.what()};
    }
  }

  void key(const std::string& chord) {
    bool ctrl = false, shift = false, alt = false;
    std::string rest = chord;
    for (;;) {
      const size_t plus = rest.find('+');
      if (plus == std::string::npos || plus + 1 == rest.size()) break;
      const std::string mod = rest.substr(0, plus);
      if (mod == "ctrl") {
        ctrl = true;
      } else if (mod == "shift") {
        shift = true;
      } else if (mod == "alt") {
        alt = true;
      } else {
        throw ScriptFailure{where + "key: unknown modifier '" + mod + "' (ctrl, shift, alt)"};
      }
      rest = rest.substr(plus + 1);
    }
    static const std::pair<const char*, int> named[] = {
        {"escape", kKeyEscape},       {"enter", kKeyEnter},   {"tab", kKeyTab},
        {"backspace", kKeyBackspace}, {"delete", kKeyDelete}, {"right", kKeyRight},
        {"left", kKeyLeft},           {"down", kKeyDown},     {"up", kKeyUp},
        {"home", kKeyHome},           {"end", kKeyEnd},       {"space", ' '}};
    int code = -1;
    for (const auto& [name, c] : named) {
      if (rest == name) code = c;
    }
    if (code < 0 && rest.size() == 1 && std::isalnum(static_cast<unsigned char>(rest[0])))
      code = std::toupper(static_cast<unsigned char>(rest[0]));
    if (code < 0)
      throw ScriptFailure{where + "key: expected a chord such as ctrl+z, home or f, got '" + chord +
                          "'"};
    for (bool down : {true, false}) {
      frame([&] {
        ImGuiIO& io = ImGui::GetIO();
        io.KeyCtrl = ctrl && down;
        io.KeyShift = shift && down;
        io.KeyAlt = alt && down;
        io.KeysDown[code] = down;
      });
    }
  }

  void run_updates(int n) {
    const auto view = app().session().view();
    const int start = view->latest() ? view->latest()->update : 0;
    app().session().step(n);
    for (int i = 0; i < 1000000; ++i) {
      frame();
      const auto v = app().session().view();
      if (!v->error.empty()) throw ScriptFailure{where + "run: " + v->error};
      if (app().caught_up() && !v->running && v->latest() &&
          (v->latest()->update >= start + n || v->done))
        break;
      if (!headless) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    settle();
  }

  void line(const std::vector<std::string>& w) {
    const std::string& c = w[0];
    const auto args = [&](size_t n, const char* usage) {
      if (w.size() != n + 1) throw ScriptFailure{where + "expected: " + usage};
    };
    if (c == "open") {
      args(1, "open PATH");
      app().use_path("open", w[1]);
    } else if (c == "drop") {
      if (w.size() < 2) throw ScriptFailure{where + "expected: drop PATH..."};
      app().drop_files({w.begin() + 1, w.end()});
    } else if (c == "set") {
      if (w.size() < 3) throw ScriptFailure{where + "expected: set JSONPATH VALUE"};
      set(w[1], rest(2));
    } else if (c == "pick") {
      args(2, "pick JSONPATH VALUE");
      pick(w[1], w[2]);
    } else if (c == "click") {
      if (w.size() < 2) throw ScriptFailure{where + "expected: click LABEL"};
      click(joined(w, 1));
    } else if (c == "key") {
      args(1, "key CHORD");
      key(w[1]);
    } else if (c == "type") {
      args(1, "type TEXT");
      frame([&] { ImGui::GetIO().AddInputCharactersUTF8(w[1].c_str()); });
    } else if (c == "run") {
      args(1, "run N");
      int n = 0;
      if (std::sscanf(w[1].c_str(), "%d", &n) != 1 || n < 1)
        throw ScriptFailure{where + "run: expected a number of updates >= 1, got " + w[1]};
      run_updates(n);
    } else if (c == "wait") {
      args(1, "wait SECONDS");
      double s = -1;
      if (std::sscanf(w[1].c_str(), "%lf", &s) != 1 || s < 0)
        throw ScriptFailure{where + "wait: expected seconds >= 0, got " + w[1]};
      const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(s);
      for (int i = 0;
           i < static_cast<int>(s * 60) || (!headless && std::chrono::steady_clock::now() < end);
           ++i) {
        host.frame(1.0 / 60.0);
        host.present();
        if (!headless) std::this_thread::sleep_for(std::chrono::milliseconds(16));
      }
    } else if (c == "screenshot") {
      args(1, "screenshot PATH");
      settle();
      try {
        write_png(w[1], host.screenshot());
      } catch (const Error& e) {
        throw ScriptFailure{where + "screenshot: " + e.what()};
      }
    } else if (c == "export") {
      if (w.size() != 3 || w[1] != "results")
        throw ScriptFailure{where + "expected: export results DIR"};
      const auto view = app().session().view();
      if (!view->problem || !view->result)
        throw ScriptFailure{where + "export results: nothing to export yet (run first)"};
      app().use_path("results", w[2]);
      if (app().status_text().find("results written to") == std::string::npos)
        throw ScriptFailure{where + "export results: " + app().status_text()};
    } else if (c == "expect") {
      if (w.size() < 3) throw ScriptFailure{where + "expected: expect JSONPATH VALUE"};
      const json j = scene_json();
      const json::json_pointer p = pointer(w[1], where);
      if (!j.contains(p)) throw ScriptFailure{where + "the scene has no field " + w[1]};
      const json want = value_of(rest(2), where);
      if (!same(j[p], want))
        throw ScriptFailure{where + "expected " + w[1] + " to be " + want.dump() + ", it is " +
                            j[p].dump()};
    } else if (c == "expect-status") {
      if (w.size() < 2) throw ScriptFailure{where + "expected: expect-status TEXT"};
      const std::string want = joined(w, 1);
      catch_up();
      const std::string status = app().status_text();
      if (status.find(want) == std::string::npos)
        throw ScriptFailure{where + "expected the status or a banner to say '" + want +
                            "', it says: " + status};
    } else {
      throw ScriptFailure{where + "unknown command '" + c +
                          "' (expected open, drop, set, pick, click, key, type, run, wait, "
                          "screenshot, export, expect or expect-status)"};
    }
    frame();
  }
};

}  // namespace

void run_editor_script(EditorHost& host, const std::string& file, bool headless) {
  std::ifstream in(file);
  if (!in) throw ScriptFailure{file + ": cannot open the script"};
  Runner runner{host, headless, "", "", {}, 0};
  // The scene's first picture, framed, before the first line.
  for (int i = 0; i < 3; ++i) runner.frame();
  int n = 0;
  for (std::string text; std::getline(in, text);) {
    ++n;
    runner.where = file + ":" + std::to_string(n) + ": ";
    runner.text = text;
    runner.starts.clear();
    const auto w = words(text, runner.where, &runner.starts, &runner.end);
    if (w.empty() || w[0][0] == '#') continue;
    runner.line(w);
  }
}

}  // namespace isoemp::editor
