// The memory a case needs, estimated before the run, against the memory of the machine.
//
// A run holds about a fixed number of bytes per gas cell (the fields of the gas state and its history,
// the face fluxes, the linear systems), per tracer and cell, and per particle (the particle arrays, the
// integrator history, the neighbour list with its springs, the cell bins). On a grid with more than one
// cell along every axis the Cholesky factor of the pressure correction fills in as n^(4/3), n the cell
// count, which adds a term per cell growing as n^(1/3). The figures are the growth of the peak resident
// memory of two-step runs of the Release build, single-threaded, rounded up (docs/performance.md,
// "Memory a case needs"): 1.8 and 1.9 kB per cell on 200 x 400 x 1 and 400 x 800 x 1 cells, 3.6 and
// 7.0 kB on 30^3 and 50^3 cells (125 n^(1/3) and 141 n^(1/3) bytes), 0.15 kB per tracer and cell, and
// 0.4 kB per particle of a DEM run. The DEM cell bins are part
// of the per-particle figure: they store only the occupied cells (dem/cell_grid.hpp), so the size of
// the box does not enter. `check` refuses a case whose estimate exceeds the machine's physical memory,
// naming the keys that set it, so that it fails with the numbers instead of with an allocation
// failure after the start.
#pragma once

#include "casefile/case_config.hpp"

namespace freeboard::casefile {

struct MemoryEstimate {
  double gas_bytes = 0.0;       // the gas grid (0 for a DEM case)
  double particle_bytes = 0.0;  // the particles
  double total() const { return gas_bytes + particle_bytes; }
};

// Peak bytes per gas cell of a cfd-dem run, and the coefficient of the n^(1/3) fill-in term of a
// grid with more than one cell along every axis; per tracer and cell; per particle.
inline constexpr double bytes_per_gas_cell = 2048.0;
inline constexpr double fill_in_bytes_per_cell = 150.0;
inline constexpr double bytes_per_tracer_cell = 256.0;
inline constexpr double bytes_per_particle = 1024.0;

MemoryEstimate memory_estimate(const CaseConfig& config);

// Physical memory of this machine [bytes]; 0 when unknown.
double physical_memory_bytes();

}  // namespace freeboard::casefile
