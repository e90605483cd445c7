// Memory estimate of a case (see memory_estimate.hpp).
#include "casefile/memory_estimate.hpp"

#include <unistd.h>

#include <cmath>

namespace freeboard::casefile {

MemoryEstimate memory_estimate(const CaseConfig& config) {
  MemoryEstimate estimate;
  estimate.particle_bytes = double(config.particles.count) * bytes_per_particle;
  if (config.run.model != Model::cfd_dem) return estimate;
  const Index3& cells = config.flow.cells;
  const double n_cells = double(cells[0]) * double(cells[1]) * double(cells[2]);
  const bool is_three_dimensional = cells[0] > 1 && cells[1] > 1 && cells[2] > 1;
  const double fill_in = is_three_dimensional ? fill_in_bytes_per_cell * std::cbrt(n_cells) : 0.0;
  estimate.gas_bytes = n_cells * (bytes_per_gas_cell + fill_in + double(config.tracers.size()) * bytes_per_tracer_cell);
  return estimate;
}

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return 0.0;
  return double(pages) * double(page_size);
}

}  // namespace freeboard::casefile
