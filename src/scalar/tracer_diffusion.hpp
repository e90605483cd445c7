// Tracer diffusion: the molecular-diffusion rate (1/V) sum_f m_f D A_f (c_N - c_P) / dx_f, written once
// for all axes.
//
// grad(m D grad c) in finite volumes with m_f the arithmetic face average of the carrier density
// [kg/m^3] (docs/model.md §11), D the tracer's molecular diffusivity [m^2/s] and a two-point gradient.
// A non-periodic boundary face carries zero diffusive flux unless it lies on a fixed side
// (fixed_mass_fraction_side.hpp): walls pass nothing, an inflow's tracer arrives with its advective flux
// F c_b (Danckwerts 1953), an outlet has zero gradient. Periodic axes wrap. The operator is affine in
// q = m c at fixed m; its homogeneous part (every c_w taken as 0) is the exact Jacobian-vector product
// of the implicit (IMEX) path. No advection here (tracer_advection).
#pragma once

#include "core/grid_field.hpp"
#include <vector>

#include "scalar/fixed_mass_fraction_side.hpp"
#include "scalar/tracer_topology.hpp"

namespace freeboard::scalar {

// Whether the fixed sides contribute their c_w (the full, affine operator) or 0 (its linear part).
enum class DiffusionPart { full, homogeneous };

// Adds the diffusion rate [kg/(m^3 s)] to `rate` in every interior cell and returns the net tracer mass
// flow into the domain through `fixed_sides` [kg/s]. `carrier_density` and `mass_fraction` are read in
// the interior only.
double add_diffusion_rate(const TracerTopology& topology, double diffusivity, const CellField& carrier_density,
                          const CellField& mass_fraction, const std::vector<FixedMassFractionSide>& fixed_sides,
                          DiffusionPart part, CellField& rate);

// The largest diffusion number h sum_f m_f D A_f / (dx_f m V) per unit D and h [1/(m^2)], over both
// carrier levels, with m the smaller level of the cell and the half-cell faces of `fixed_sides` included:
// the explicit sub-step bound.
double largest_diffusion_number_per_diffusivity(const TracerTopology& topology, const CellField& start_density,
                                                const CellField& end_density,
                                                const std::vector<FixedMassFractionSide>& fixed_sides);

}  // namespace freeboard::scalar
