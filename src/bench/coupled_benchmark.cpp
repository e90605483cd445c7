// coupled_benchmark: the reference bed and gas set-up, the DEM-only and coupled timings, the report.
#include "bench/coupled_benchmark.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>

#include <cmath>

#include "run/case_to_dem.hpp"
#include "run/simulation.hpp"
#include "core/build_info.hpp"
#include "core/error.hpp"
#include "core/wall_clock.hpp"

namespace freeboard::bench {

namespace {

constexpr int warm_up_flow_steps = 3;

// The reference case: every default (the case files' default boundary set is the reference bed's),
// the settled bed, and the jet ramped in over 5 ms so that the timed steps are not its start-up shock.
casefile::CaseConfig reference_case(const std::filesystem::path& bed) {
  FREEBOARD_CHECK(!bed.empty() && std::filesystem::exists(bed), CaseError,
                  "command line: --bed '" << bed.string()
                                          << "': a settled bed file is required; make one with "
                                             "'freeboard bench dem --particles 250000 --bed FILE'");
  casefile::CaseConfig config =
      casefile::read_case_text("[particles]\ninitial_bed = \"" + bed.string() + "\"\n", "bench coupled reference case");
  config.boundaries.at(Axis::y, flow::Side::low).segments.at(1).ramp_time = 5e-3;
  return config;
}

casefile::CaseConfig benchmark_case(const CoupledBenchmarkOptions& options) {
  FREEBOARD_CHECK(options.case_file.empty() != options.bed.empty(), CaseError,
                  "command line: bench coupled needs exactly one of --case FILE and --bed FILE");
  if (options.bed.empty()) {
    casefile::CaseConfig config = casefile::read_case_file(options.case_file.string());
    FREEBOARD_CHECK(config.run.model == casefile::Model::cfd_dem, CaseError,
                    options.case_file.string() << ": [run] model = '" << casefile::name(config.run.model)
                                               << "': bench coupled needs a 'cfd-dem' case");
    return config;
  }
  return reference_case(options.bed);
}

}  // namespace

int run_coupled_benchmark(const CoupledBenchmarkOptions& options) {
  omp_set_num_threads(options.threads);
  const casefile::CaseConfig config = benchmark_case(options);
  const int dem_steps_per_flow_step = int(std::lround(config.flow.time_step / config.run.time_step));
  const std::int64_t dem_steps = options.flow_steps * dem_steps_per_flow_step;

  // 1. DEM alone on a copy of the initial particles: the reference rate of this run.
  double dem_only_seconds = 0.0;
  double n = 0.0;
  {
    dem::DemSolver alone(run::dem_settings_from(config), run::initial_particles(config));
    n = double(alone.particles().size());
    for (int k = 0; k < warm_up_flow_steps * dem_steps_per_flow_step; ++k) alone.step();
    const auto start = std::chrono::steady_clock::now();
    for (std::int64_t k = 0; k < dem_steps; ++k) alone.step();
    dem_only_seconds = seconds_since(start);
  }
  if (!options.quiet) std::fprintf(stderr, "bench coupled: DEM alone %.2f s\n", dem_only_seconds);

  // 2. The coupled steps.
  run::Simulation simulation(config, run::initial_particles(config));
  for (int k = 0; k < warm_up_flow_steps; ++k) simulation.step();
  double dem_seconds = 0.0, coupling_seconds = 0.0, gas_seconds = 0.0, tracer_seconds = 0.0, outer = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < options.flow_steps; ++k) {
    const run::LoopStepReport step = simulation.step();
    const run::CoupledStepReport& report = *step.coupled;
    tracer_seconds += step.tracer_seconds;
    dem_seconds += report.dem_seconds;
    coupling_seconds += report.coupling_seconds;
    gas_seconds += report.gas_seconds;
    outer += report.flow.outer_iterations;
  }
  const double coupled_seconds = seconds_since(start);

  const double dem_only_rate = n * double(dem_steps) / dem_only_seconds;
  const double coupled_rate = n * double(dem_steps) / coupled_seconds;
  std::printf("benchmark=coupled\ngit_hash=%s\nbuild_flags=%s\n", build_info().git_hash.c_str(),
              build_info().build_flags.c_str());
  std::printf("case=%s\n", config.source_path.c_str());
  std::printf("particles=%.0f\ncells=%ld\nthreads=%d\nflow_steps=%lld\ndem_steps_per_flow_step=%d\n", n,
              run::gas_grid_from(config).n_cells_total(), options.threads, static_cast<long long>(options.flow_steps),
              dem_steps_per_flow_step);
  std::printf("dem_only_particle_steps_per_second=%.5g\ncoupled_particle_steps_per_second=%.5g\n", dem_only_rate,
              coupled_rate);
  std::printf("coupled_over_dem_only=%.3f\n", coupled_rate / dem_only_rate);
  std::printf("share_dem=%.3f\nshare_coupling=%.3f\nshare_gas=%.3f\nshare_tracers=%.3f\nshare_output=0\n",
              dem_seconds / coupled_seconds, coupling_seconds / coupled_seconds, gas_seconds / coupled_seconds,
              tracer_seconds / coupled_seconds);
  const double per_step = 1e3 / double(options.flow_steps);
  std::printf("ms_dem_per_flow_step=%.2f\nms_coupling_per_flow_step=%.2f\nms_gas_per_flow_step=%.2f\n",
              dem_seconds * per_step, coupling_seconds * per_step, gas_seconds * per_step);
  std::printf("outer_iterations_per_flow_step=%.2f\n", outer / double(options.flow_steps));
  return 0;
}

}  // namespace freeboard::bench
