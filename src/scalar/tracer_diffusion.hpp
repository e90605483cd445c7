// Tracer diffusion: the molecular-diffusion rate (1/V) sum_f m_f D A_f (c_N - c_P) / dx_f, written once
// for all axes.
//
// grad(m D grad c) in finite volumes with m_f the arithmetic face average of the carrier density
// [kg/m^3] (physics.md 3.1), D the tracer's molecular diffusivity [m^2/s] and a two-point gradient.
// Every non-periodic boundary face carries zero diffusive flux: walls pass nothing, an inflow's tracer
// arrives with its advective flux F c_b (Danckwerts 1953), an outlet has zero gradient. Periodic axes
// wrap. The operator is linear in q = m c at fixed m, which the implicit (IMEX) path uses for its exact
// Jacobian-vector product. No advection here (tracer_advection).
#pragma once

#include "core/grid_field.hpp"
#include "scalar/tracer_topology.hpp"

namespace freeboard::scalar {

// Adds the diffusion rate [kg/(m^3 s)] to `rate` in every interior cell. `carrier_density` and
// `mass_fraction` are read in the interior only.
void add_diffusion_rate(const TracerTopology& topology, double diffusivity, const CellField& carrier_density,
                        const CellField& mass_fraction, CellField& rate);

// The largest diffusion number h sum_f m_f D A_f / (dx_f m V) per unit D and h [1/(m^2)], over both
// carrier levels, with m the smaller level of the cell: the explicit sub-step bound.
double largest_diffusion_number_per_diffusivity(const TracerTopology& topology, const CellField& start_density,
                                                const CellField& end_density);

}  // namespace freeboard::scalar
