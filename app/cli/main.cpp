// isoemp: the command-line front-end. Thin: parses options and calls the engine.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "common/error.h"
#include "help_text.h"
#include "shipped_assets.h"

int main(int argc, char** argv) {
  CLI::App app{"isoemp: maps a human demonstration onto a robot arm (ISOEMP, Maeda et al. 2016)"};
  app.require_subcommand(1);
  isoemp::cli::add_run_command(app);
  isoemp::cli::add_render_command(app);
  isoemp::cli::add_edit_command(app);
  isoemp::cli::add_check_command(app);
  isoemp::cli::add_export_command(app);
  isoemp::cli::add_retime_command(app);
  isoemp::cli::add_import_command(app);
  isoemp::cli::add_experiment_command(app);
  isoemp::cli::add_batch_command(app);
  isoemp::cli::add_fk_command(app);
  isoemp::cli::add_ik_command(app);
  isoemp::cli::add_bench_command(app);
  isoemp::cli::complete_help(app);
  app.set_version_flag("--version", "isoemp " ISOEMP_VERSION);
  // CLI11 would only say "a subcommand is required" for a mistyped command.
  bool known = argc < 2 || argv[1][0] == '-';
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    known = known || sub->get_name() == argv[1];
  }
  if (!known) {
    std::cerr << "isoemp: unknown command '" << argv[1] << "' (see isoemp --help)\n";
    return 2;
  }
  try {
    // A file argument that is not there is looked up among the shipped assets
    // (`isoemp run scenes/golf_lwr4.json` from any folder); CLI11 takes the words reversed.
    std::vector<std::string> args;
    // Never a file to be written: a shipped one would be overwritten.
    for (int i = argc - 1; i >= 1; --i) {
      const std::string before = argv[i - 1];
      const bool output = before == "--out" || before == "--png" || before == "--work";
      args.push_back(output ? std::string(argv[i]) : isoemp::cli::shipped_or_given(argv[i]));
    }
    app.name("isoemp");
    app.parse(args);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that ran and says how it went (batch: a job failed)
  } catch (const CLI::ParseError& e) {
    std::cerr << "isoemp: " << e.what() << " (see isoemp --help)\n";
    return 2;
  } catch (const isoemp::Error& e) {
    std::cerr << "isoemp: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "isoemp: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
