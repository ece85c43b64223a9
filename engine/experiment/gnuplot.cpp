#include "experiment/gnuplot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"

extern char** environ;

namespace isoemp {

void plot_png(const std::string& png, const std::string& commands,
              const std::map<std::string, std::string>& data, int width, int height) {
  namespace fs = std::filesystem;
  const fs::path target = fs::absolute(png);
  fs::create_directories(target.parent_path());
  const fs::path scratch =
      target.parent_path() / (".plot_" + target.stem().string() + "_" + std::to_string(getpid()));
  fs::create_directories(scratch);
  for (const auto& [name, text] : data) std::ofstream(scratch / name) << text;
  const fs::path partial = target.string() + ".partial";
  {
    std::ofstream script(scratch / "plot.gp");
    script << "set terminal pngcairo size " << width << "," << height
           << " font 'sans,11'\nset output '" << partial.string() << "'\ncd '" << scratch.string()
           << "'\n"
           << commands << "\nunset output\n";
  }
  const std::string script_path = (scratch / "plot.gp").string();
  const std::string log_path = (scratch / "log.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  char arg0[] = "gnuplot";
  std::string arg1 = script_path;
  char* argv[] = {arg0, arg1.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (spawned == 0) waitpid(pid, &status, 0);
  std::string log;
  {
    std::ifstream in(log_path);
    std::getline(in, log, '\0');
  }
  fs::remove_all(scratch);
  const bool missing = spawned != 0 || (WIFEXITED(status) && WEXITSTATUS(status) == 127);
  if (missing) {
    throw Error(png +
                ": gnuplot not found: install the Debian package gnuplot-nox "
                "(scripts/setup.sh does)");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(partial)) {
    fs::remove(partial);
    while (!log.empty() && log.back() == '\n') log.pop_back();
    const auto nl = log.rfind('\n');
    throw Error(png + ": gnuplot failed: " + (nl == std::string::npos ? log : log.substr(nl + 1)));
  }
  fs::rename(partial, target);
}

void plot_paper_bars(const std::string& dir, const std::string& rows,
                     const std::string& key_position) {
  const std::string bars =
      "set style data histogram\nset style histogram cluster gap 1\n"
      "set style fill solid 0.8 border -1\nset yrange [0:*]\nset key " +
      key_position + "\n";
  plot_png(dir + "/ik_normalized.png",
           bars +
               "set title 'IK cost normalized to the largest'\n"
               "plot 'bars.dat' u 2:xtic(1) t 'ours' lc rgb '#1f4e9c', '' u 3 t 'paper' lc rgb "
               "'#999999'",
           {{"bars.dat", rows}});
  plot_png(dir + "/deviation.png",
           bars +
               "set title 'mean deviation from the demonstration [cm]'\n"
               "plot 'bars.dat' u 4:xtic(1) t 'ours' lc rgb '#1f4e9c', '' u 5 t 'paper' lc rgb "
               "'#999999'",
           {{"bars.dat", rows}});
}

}  // namespace isoemp
