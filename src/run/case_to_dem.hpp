// case_to_dem: the DEM engine's settings and initial particles from a validated case.
//
// The casefile module knows TOML and rules, the DEM module knows particles; this is the one place that
// translates between the two vocabularies (enums, contact parameters, the fill or a saved bed).
#pragma once

#include "casefile/case_config.hpp"
#include "dem/dem_solver.hpp"

namespace freeboard::run {

dem::DemSettings dem_settings_from(const casefile::CaseConfig& config);

// Particles filled as the case says, or read from its saved bed (ids, positions, velocities, spins
// and radii of the bed file; mass recomputed from the case's density).
dem::Particles initial_particles(const casefile::CaseConfig& config);

}  // namespace freeboard::run
