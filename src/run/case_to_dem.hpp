// case_to_dem: the DEM engine's settings and initial particles from a validated case.
//
// The case holds the DEM module's own structs (contact parameters, neighbour settings, the integrator
// and fill pattern enums); dem_settings_from only gathers them, with the domain and the DEM step, into
// the one struct a DemSolver is built from. No value is converted on the way.
#pragma once

#include "casefile/case_config.hpp"
#include "dem/dem_solver.hpp"

namespace freeboard::run {

dem::DemSettings dem_settings_from(const casefile::CaseConfig& config);

// Particles filled as the case says, or read from its saved bed (ids, positions, velocities, spins
// and radii of the bed file; mass recomputed from the case's density).
dem::Particles initial_particles(const casefile::CaseConfig& config);

}  // namespace freeboard::run
