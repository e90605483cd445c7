// Cross-field rules: checks that relate several keys, run once every key is individually valid.
//
// 0. The particle sources, [[species]] and [[particle]] entries (particle_checks.hpp); rules 1-4 take
//    their sizes from them (the lightest, largest and smallest particle) and run only when they passed.
// 1. DEM time step: run.time_step <= t_c/10, t_c the smaller of the particle-particle normal contact
//    duration and tangential period (contact_time.hpp) of the lightest particle, with the [contact]
//    values and with every [[species]] entry's own (which bound the pairs of species and the walls), unless
//    run.force_time_step = true. Ten steps per contact is the usual floor for resolving the oscillation.
// 2. Fill box (when the case fills one): inside the domain [0, domain.size] and at least one
//    (largest) particle diameter wide along every axis.
// 3. Fill box capacity: floor(width / s) particles per axis on a simple cubic lattice of spacing
//    s = diameter (1 + fill_jitter), the largest diameter of a mixture, must hold the fill's count.
// 4. Neighbour skin: smaller than the particle diameter, so that a particle moves less than its own
//    size between list rebuilds.
// 5. Gas time step: a whole multiple of the DEM step run.time_step (within 1e-9 relative), so that the
//    phases meet at the end of every gas step.
// 6. Gas cells: at least 2 along x and along y, so that the gas can flow across the bed and up it;
//    a single cell along z is the pseudo-2D slab. (Cells narrower than a particle are not rejected: a
//    DEM-only case such as cases/settle-slab keeps the reference 61 x 148 cells over a lower box.)
// 7. The [[boundary]] entries: sides, periodic pairs, inflow segments, wall velocities (boundary_checks.hpp).
// 8. [eruptions]: the thresholds that bound one another in order (pocket aspect range, the three xi-bands,
//    the R limits of the classes), and a named tracer among the [[tracer]] entries.
// 9. The probes: particle ids, point names and positions (probe_checks.hpp).
// 10. output.directory names a folder (not empty or blank).
// Each message names every key involved with its value and states the rule with its numbers.
#pragma once

#include "casefile/case_config.hpp"
#include "casefile/problems.hpp"
#include "casefile/resolved_values.hpp"

namespace freeboard::casefile {

// Appends a problem for every broken rule; `values` supplies the lines where the keys are written.
void check_cross_fields(const CaseConfig& config, const ResolvedValues& values, Problems& problems);

}  // namespace freeboard::casefile
