#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace isoemp::cli {

// Each adds its subcommand to `app`; the callback runs the command and may throw Error.
void add_fk_command(CLI::App& app);
void add_ik_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_import_command(CLI::App& app);
void add_experiment_command(CLI::App& app);
void add_edit_command(CLI::App& app);
void add_batch_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_retime_command(CLI::App& app);
// The check command's work: replay RESULT_DIR in Bullet, print the dynamics line.
void check_dynamics_of(const std::string& dir, double rate, const std::string& out);
// Subcommands of `bench`.
void add_bench_ik_command(CLI::App& bench);
void add_bench_run_command(CLI::App& bench);
void add_bench_edit_command(CLI::App& bench);
void add_bench_batch_command(CLI::App& bench);
void add_bench_scaling_command(CLI::App& bench);
void add_bench_retime_command(CLI::App& bench);

}  // namespace isoemp::cli
