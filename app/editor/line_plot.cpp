#include "line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <imgui.h>

namespace isoemp::editor {
namespace {
// A whole number of pixels: ImGui then draws an anti-aliased line from its font texture, two
// triangles a segment, where a fractional width takes six (llvmpipe pays per triangle).
constexpr float kLineWidth = 2.0f;
}  // namespace

void line_plot(const char* id, const std::vector<PlotSeries>& series, float height, bool log_y,
               const char* x_label) {
  ImGui::PushID(id);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  ImGui::InvisibleButton("plot", ImVec2(width, height));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImU32 frame = ImGui::GetColorU32(ImGuiCol_FrameBg);
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  const ImU32 grid = ImGui::GetColorU32(ImGuiCol_Border);
  draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), frame, 3.0f);

  const auto value = [&](double v) { return log_y ? std::log10(v) : v; };
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const PlotSeries& s : series) {
    for (size_t i = 0; i < s.y.size(); ++i) {
      if (log_y && !(s.y[i] > 0)) continue;
      if (!std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, value(s.y[i]));
      y1 = std::max(y1, value(s.y[i]));
    }
  }
  const float left = 52.0f, right = 6.0f, top = 6.0f, bottom = 18.0f;
  const ImVec2 a(origin.x + left, origin.y + top);
  const ImVec2 b(origin.x + width - right, origin.y + height - bottom);
  if (!(x1 >= x0) || !(y1 >= y0)) {
    draw->AddText(ImVec2(a.x, a.y + 4), text, "no data yet");
    ImGui::PopID();
    return;
  }
  if (x1 - x0 < 1e-12) x1 = x0 + 1.0;
  if (y1 - y0 < 1e-12) {
    y0 -= log_y ? 0.5 : std::max(1e-6, std::abs(y0) * 0.1);
    y1 += log_y ? 0.5 : std::max(1e-6, std::abs(y1) * 0.1);
  }
  const auto to_screen = [&](double x, double y) {
    return ImVec2(static_cast<float>(a.x + (x - x0) / (x1 - x0) * (b.x - a.x)),
                  static_cast<float>(b.y - (value(y) - y0) / (y1 - y0) * (b.y - a.y)));
  };
  draw->AddRect(a, b, grid);
  char label[48];
  std::snprintf(label, sizeof label, "%.3g", log_y ? std::pow(10.0, y1) : y1);
  draw->AddText(ImVec2(origin.x + 2, a.y - 2), text, label);
  std::snprintf(label, sizeof label, "%.3g", log_y ? std::pow(10.0, y0) : y0);
  draw->AddText(ImVec2(origin.x + 2, b.y - 12), text, label);
  std::snprintf(label, sizeof label, "%.4g", x0);
  draw->AddText(ImVec2(a.x, b.y + 2), text, label);
  std::snprintf(label, sizeof label, "%s %.4g", x_label, x1);
  const float w = ImGui::CalcTextSize(label).x;
  draw->AddText(ImVec2(b.x - w, b.y + 2), text, label);

  draw->PushClipRect(a, b, true);
  for (const PlotSeries& s : series) {
    std::vector<ImVec2> points;
    for (size_t i = 0; i < s.y.size(); ++i) {
      if ((log_y && !(s.y[i] > 0)) || !std::isfinite(s.y[i])) {
        if (points.size() > 1)
          draw->AddPolyline(points.data(), points.size(), s.color, 0, kLineWidth);
        points.clear();
        continue;
      }
      points.push_back(to_screen(s.x[i], s.y[i]));
    }
    if (points.size() == 1) draw->AddCircleFilled(points[0], 2.0f, s.color);
    if (points.size() > 1) draw->AddPolyline(points.data(), points.size(), s.color, 0, kLineWidth);
  }
  draw->PopClipRect();

  // Legend, one row under the plot.
  bool first = true;
  for (const PlotSeries& s : series) {
    if (!first) ImGui::SameLine();
    first = false;
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(s.color), "- %s", s.name.c_str());
  }
  ImGui::PopID();
}

}  // namespace isoemp::editor
