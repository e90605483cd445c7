// coupled_benchmark: `freeboard bench coupled`, the full CFD-DEM step of a case against its DEM alone.
//
// The case is a case file (--case, run.model = "cfd-dem"), or, with --bed, the reference bed: the
// defaults of the case schema (the paper's slab on its 61 x 148 x 1 gas grid, air, 40 DEM steps of
// 2.5 us per flow step of 1e-4 s, Beetstra drag, the distributor at U_mf = 0.665 m/s superficial and the
// 9.84 mm orifice at 3.64 m/s, here ramped over 5 ms from t = 0) with the settled 250,000-particle bed
// of `bench dem --bed` as particles.initial_bed. It first times the same number of DEM steps without the
// gas on a copy of the initial particles (the DEM-only rate of the same run), then the coupled steps,
// and prints key=value lines: particle-steps per second of both, their ratio, and the share of the
// coupled wall time spent in the DEM, the coupling stages, the gas solve and the tracers (bench/README.md); no
// output is written, so share_output is 0.
#pragma once

#include <cstdint>
#include <filesystem>

namespace freeboard::bench {

struct CoupledBenchmarkOptions {
  std::filesystem::path case_file;  // a cfd-dem case; or
  std::filesystem::path bed;        // a settled bed file for the reference case
  std::int64_t flow_steps = 10;
  int threads = 1;
  bool quiet = false;
};

int run_coupled_benchmark(const CoupledBenchmarkOptions& options);

}  // namespace freeboard::bench
