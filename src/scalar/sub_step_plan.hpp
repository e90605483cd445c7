// SubStepPlan: how many equal sub-steps a flow step needs for a bounded explicit tracer update.
//
// courant = h sum_out |F| / (m V) per cell (F [kg/s] on the faces through which the cell loses carrier,
// m [kg/m^3] the smaller of the two carrier levels, V [m^3]); diffusion_number = h D_max sum_f m_f A_f /
// (dx_f m V). The plan takes the smallest N with courant / courant_limit + diffusion_number /
// diffusion_limit <= 1 in every cell at h = dt / N (the diffusion term only for explicit diffusion, with
// the half-cell faces of the fixed sides); see
// tracer_settings.hpp for why these bounds keep 0 <= c <= 1 (docs/model.md §19). Does not integrate.
#pragma once

#include <vector>

#include "core/grid_field.hpp"
#include "scalar/fixed_mass_fraction_side.hpp"
#include "scalar/tracer_settings.hpp"
#include "scalar/tracer_topology.hpp"

namespace freeboard::scalar {

struct SubStepPlan {
  int n_sub_steps = 1;
  double sub_step = 0.0;                  // h [s]
  double largest_courant = 0.0;           // at h [-]
  double largest_diffusion_number = 0.0;  // at h, for the largest diffusivity [-]
};

// Plans the sub-steps of one flow step of `time_step` [s]; throws SolverError when more than
// settings.max_sub_steps would be needed.
SubStepPlan plan_sub_steps(const TracerTopology& topology, const FaceVector& mass_flux, const CellField& start_density,
                           const CellField& end_density, double time_step, double largest_diffusivity,
                           const std::vector<FixedMassFractionSide>& fixed_sides, const TracerSettings& settings);

}  // namespace freeboard::scalar
