#include "support/cli_runner.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "support/test_paths.h"

namespace isoemp::test {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int run_isoemp(const std::string& args, std::string* err, std::string* out) {
  const std::string base = temp_path("isoemp_cli");
  const std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(ISOEMP_CLI) + " " +
                              args + " >" + base + "_out.txt 2>" + base + "_err.txt";
  const int status = std::system(command.c_str());
  if (err) *err = read_text_file(base + "_err.txt");
  if (out) *out = read_text_file(base + "_out.txt");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace isoemp::test
