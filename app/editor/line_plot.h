#pragma once

#include <string>
#include <vector>

namespace isoemp::editor {

struct PlotSeries {
  std::string name;
  unsigned color = 0xffffffff;  // ImGui's ABGR
  std::vector<double> x, y;
};

// Several series on shared axes with a legend and the extreme values on the axes; drawn with
// ImGui's draw list (ImGui 1.86 plots one series only). log_y: decades, values <= 0 left out.
void line_plot(const char* id, const std::vector<PlotSeries>& series, float height, bool log_y,
               const char* x_label);

}  // namespace isoemp::editor
