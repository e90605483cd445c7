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

// The initial particles as the case says: a saved bed (ids, species, radii, masses, frozen flags,
// positions, velocities and spins of the file; mass from the case's density where it has none), a
// particle list (particles.file or [[particle]] entries), the [[species]] filled into the box, or one
// kind of particle filled into it; then the frozen species and the particles in the freeze box held.
// Throws CaseError for a particle file with bad rows (`freeboard check` runs it for that reason).
dem::Particles initial_particles(const casefile::CaseConfig& config);

}  // namespace freeboard::run
