#include "help_text.h"

#include <map>
#include <string>

namespace isoemp::cli {
namespace {

// One example per command, by its path ("bench ik"); shipped files by their assets name.
const std::map<std::string, std::string>& examples() {
  static const std::map<std::string, std::string> table = {
      {"run", "isoemp run scenes/golf_lwr4.json --png"},
      {"render", "isoemp render scenes/golf_lwr4.json --png golf.png --ghosts 4"},
      {"edit", "isoemp edit scenes/letter_a_planar3r.json"},
      {"check", "isoemp check results/golf_lwr4"},
      {"export", "isoemp export results/golf_lwr4 --format ros-yaml --rate 250"},
      {"import", "isoemp import demos/golf_swing.csv --resample 180 --origin first --out demo.csv"},
      {"experiment", "isoemp experiment letter-a --quick"},
      {"batch", "isoemp batch batches/golf_robots.json --jobs 2"},
      {"fk", "isoemp fk robots/lwr4.urdf --q 0,0.5,0,-1,0,0.5,0"},
      {"ik", "isoemp ik robots/lwr4.urdf --position 0.5,0,0.6 --rpy 0,3.1416,0"},
      {"bench", "isoemp bench ik robots/lwr4.urdf --count 200"},
      {"bench ik", "isoemp bench ik robots/lwr4.urdf --mode pose --count 200"},
      {"bench run", "isoemp bench run scenes/letter_a_planar3r.json --updates 20"},
      {"bench edit", "isoemp bench edit scenes/letter_a_planar3r.json --frames 30"},
      {"bench scaling", "isoemp bench scaling --quick --out /tmp"},
      {"bench batch", "isoemp bench batch batches/golf_robots.json --updates 5 --resume-jobs 50"},
  };
  return table;
}

void complete(CLI::App& cmd, const std::string& path) {
  for (CLI::Option* o : cmd.get_options()) {
    if (o->get_name() == "--help" || o->get_name() == "-h" || o->get_positional()) continue;
    const std::string& description = o->get_description();
    if (!o->get_default_str().empty() || description.find("default") != std::string::npos ||
        o->get_required())
      continue;
    if (o->get_expected_max() == 0) {  // a flag: absent means off
      o->description(description + " (default: off)");
      continue;
    }
    o->capture_default_str();  // the value the option is bound to
    if (!o->get_default_str().empty()) continue;
    const bool overrides = description.find("overrides optimizer.") != std::string::npos ||
                           description.find("overrides the scene") != std::string::npos;
    o->description(description + (overrides ? " (default: the scene's)" : " (default: none)"));
  }
  const auto example = examples().find(path);
  if (cmd.get_footer().empty() && example != examples().end())
    cmd.footer("Example: " + example->second);
  for (CLI::App* sub : cmd.get_subcommands([](CLI::App*) { return true; }))
    complete(*sub, path.empty() ? sub->get_name() : path + " " + sub->get_name());
}

}  // namespace

void complete_help(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    complete(*sub, sub->get_name());
}

}  // namespace isoemp::cli
