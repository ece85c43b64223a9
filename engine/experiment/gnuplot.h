#pragma once

#include <map>
#include <string>

namespace isoemp {

// Draws a PNG with gnuplot (Debian package gnuplot-nox), run as a child process: `data` maps
// file names to their text, written into a scratch folder in which `commands` run. The PNG
// appears atomically. Throws Error when gnuplot is missing or refuses the script.
void plot_png(const std::string& png, const std::string& commands,
              const std::map<std::string, std::string>& data, int width = 800, int height = 500);

// Two bar charts, ik_normalized.png and deviation.png in `dir`, of ours beside the paper's:
// `rows` holds per line "label ik_ours ik_paper deviation_ours deviation_paper".
void plot_paper_bars(const std::string& dir, const std::string& rows,
                     const std::string& key_position);

}  // namespace isoemp
