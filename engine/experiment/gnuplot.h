#pragma once

#include <map>
#include <string>

namespace isoemp {

// Draws a PNG with gnuplot (Debian package gnuplot-nox), run as a child process: `data` maps
// file names to their text, written into a scratch folder in which `commands` run. The PNG
// appears atomically. Throws Error when gnuplot is missing or refuses the script.
void plot_png(const std::string& png, const std::string& commands,
              const std::map<std::string, std::string>& data, int width = 800, int height = 500);

}  // namespace isoemp
