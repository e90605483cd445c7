// dem_benchmark: `freeboard bench dem`, the particle engine's speed on the reference bed.
//
// Builds a settled slab bed of the paper's particles (1.2 mm, 2600 kg/m³, k_n 1000, k_t 500, e 0.94,
// μ 0.3) in the paper's geometry (200.1 mm wide, 9.6 mm thick, walls all round), then times `steps`
// DEM steps at the default time step. Settling uses a three times larger step and background damping
// (settling accuracy does not matter, only the final packing); it can be cached in a bed file so
// that repeated measurements skip it. Prints key=value lines (see bench/README.md).
#pragma once

#include <cstdint>
#include <filesystem>

namespace freeboard::bench {

struct DemBenchmarkOptions {
  std::int64_t particles = 20000;
  std::int64_t steps = 1000;
  int threads = 1;
  std::filesystem::path bed_cache;  // read if it exists, else written after settling; empty = none
  bool quiet = false;
};

int run_dem_benchmark(const DemBenchmarkOptions& options);

}  // namespace freeboard::bench
