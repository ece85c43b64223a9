#pragma once

#include <CLI/CLI.hpp>

namespace isoemp::cli {

// Completes every subcommand's --help: each option states its default (the value it is bound
// to, or what its absence means) and each command ends with an example that runs from any
// folder (shipped files are found by shipped_or_given).
void complete_help(CLI::App& app);

}  // namespace isoemp::cli
