// bench_commands: `freeboard bench dem|flow|coupled|memory` (app/command_line.hpp). The options are bound to
// the members of the bench module's option structs, whose values are the defaults shown in the help.
#include <cstdint>
#include <memory>

#include "app/command_line.hpp"
#include "bench/coupled_benchmark.hpp"
#include "bench/dem_benchmark.hpp"
#include "bench/flow_benchmark.hpp"
#include "bench/memory_benchmark.hpp"

namespace freeboard::app {

namespace {

CLI::Option* add_steps(CLI::App& command, std::int64_t& steps, const char* description) {
  return add_checked_option(command, "--steps", steps, description, "S", integer_in(1, 1000000000))
      ->capture_default_str();
}

CLI::Option* add_threads(CLI::App& command, int& threads) {
  return add_checked_option(command, "--threads", threads, "OpenMP threads", "T", integer_in(1, 1024))
      ->capture_default_str();
}

void add_dem(CLI::App& bench, CommandTable& commands) {
  CLI::App* command = add_command(bench, "dem", "time the DEM engine on a settled slab bed of the reference paper");
  auto options = std::make_shared<bench::DemBenchmarkOptions>();
  add_checked_option(*command, "--particles", options->particles, "particles in the bed", "N", integer_in(1, 100000000))
      ->capture_default_str();
  add_steps(*command, options->steps, "timed DEM steps");
  add_threads(*command, options->threads);
  command->add_option("--bed", options->bed_cache, "the settled bed: read if it exists, else written after settling")
      ->type_name("FILE");
  add_quiet_flag(*command, options->quiet);
  commands.push_back({command, [options] { return bench::run_dem_benchmark(*options); }});
}

void add_flow(CLI::App& bench, CommandTable& commands) {
  CLI::App* command = add_command(bench, "flow", "time the gas solver on the paper's 61 x 148 x 1 grid",
                                  "The void fraction is bed-like and changes every step, the jet is on.");
  auto options = std::make_shared<bench::FlowBenchmarkOptions>();
  add_steps(*command, options->steps, "timed gas steps");
  command
      ->add_option("--linear-solver", options->linear_solver,
                   "the linear solver of the pressure correction (default automatic)")
      ->check(CLI::IsMember({"automatic", "direct", "iterative"}));
  command->add_option("--coupling", options->coupling, "the pressure-velocity coupling (default simplec)")
      ->check(CLI::IsMember({"simple", "simplec"}));
  add_checked_option(*command, "--velocity-relaxation", options->velocity_relaxation,
                     "alpha_u of the momentum predictor (default 0.9)", "A", fraction());
  add_checked_option(*command, "--pressure-relaxation", options->pressure_relaxation,
                     "alpha_p of p = p* + alpha_p p' (default 1)", "A", fraction());
  command
      ->add_option("--freeze-pressure-matrix", options->freeze_pressure_matrix,
                   "factorise the pressure-correction matrix once per step (default on)")
      ->check(CLI::IsMember({"on", "off"}));
  command->add_flag("--log", options->log_steps, "print the outer iterations and residuals of every step");
  add_quiet_flag(*command, options->quiet);
  commands.push_back({command, [options] { return bench::run_flow_benchmark(*options); }});
}

void add_coupled(CLI::App& bench, CommandTable& commands) {
  CLI::App* command =
      add_command(bench, "coupled", "time coupled flow steps against the DEM alone on the same particles",
                  "The steps of a cfd-dem case (--case), or of the reference case on a settled bed (--bed); one of the "
                  "two is "
                  "needed.");
  auto options = std::make_shared<bench::CoupledBenchmarkOptions>();
  CLI::Option* case_file =
      add_checked_option(*command, "--case", options->case_file, "a cfd-dem case", "FILE", existing_file());
  add_checked_option(*command, "--bed", options->bed,
                     "a settled bed file ('bench dem --bed FILE') for the reference case", "FILE", existing_file())
      ->excludes(case_file);
  add_steps(*command, options->flow_steps, "timed flow steps");
  add_threads(*command, options->threads);
  add_quiet_flag(*command, options->quiet);
  commands.push_back({command, [options] { return bench::run_coupled_benchmark(*options); }});
}

void add_memory(CLI::App& bench, CommandTable& commands) {
  CLI::App* command = add_command(bench, "memory", "measure the memory bandwidth (STREAM copy, scale and triad)");
  auto options = std::make_shared<bench::MemoryBenchmarkOptions>();
  add_checked_option(*command, "--megabytes", options->megabytes, "size of each of the three arrays", "M",
                     integer_in(1, 65536))
      ->capture_default_str();
  add_checked_option(*command, "--repeats", options->repeats, "timed runs of each kernel (the best counts)", "R",
                     integer_in(1, 1000))
      ->capture_default_str();
  add_threads(*command, options->threads);
  commands.push_back({command, [options] { return bench::run_memory_benchmark(*options); }});
}

}  // namespace

void add_bench_commands(CLI::App& freeboard, CommandTable& commands, const Invocation&) {
  CLI::App* bench = add_command(freeboard, "bench", "the benchmarks; each prints key=value lines");
  bench->require_subcommand(1);
  add_dem(*bench, commands);
  add_flow(*bench, commands);
  add_coupled(*bench, commands);
  add_memory(*bench, commands);
}

}  // namespace freeboard::app
