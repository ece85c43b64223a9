#include "commands.h"

namespace isoemp::cli {

void add_bench_command(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Benchmarks against a peer, printed side by side");
  bench->require_subcommand(1);
  add_bench_ik_command(*bench);
  add_bench_run_command(*bench);
  add_bench_edit_command(*bench);
  add_bench_batch_command(*bench);
  add_bench_scaling_command(*bench);
  add_bench_retime_command(*bench);
}

}  // namespace isoemp::cli
