// Tracer advection: bounded face values and the advective divergence -(1/V) sum_f F_f c_f, written once
// for all axes.
//
// On an interior face with mass flux F [kg/s] (positive along +axis) the face mass fraction is the TVD
// value c_f = c_U + psi(r)(c_D - c_U)/2, r = (c_U - c_UU)/(c_D - c_U), with U the upwind cell, UU the one
// beyond it (a ghost next to a boundary) and D the downwind cell (Sweby 1984; core/tvd_limiter.hpp;
// docs/model.md §19). On a boundary face the flux is F c_b with c_b the caller's inflow value when F points
// into the domain and the interior cell's c when it points out (upwind outflow); walls carry F = 0.
// Ghosts hold c_b at inflow faces and the interior value elsewhere, so r of the first interior face sees
// the inflow. No diffusion here (tracer_diffusion), no time integration (tracer_integrator).
#pragma once

#include "core/grid_field.hpp"
#include "core/tvd_limiter.hpp"
#include "scalar/tracer_topology.hpp"

namespace freeboard::scalar {

// Tracer mass flow through the boundary at one instant [kg/s], both non-negative.
struct BoundaryFlow {
  double inflow = 0.0;
  double outflow = 0.0;
};

// Writes the ghost mass fractions of every non-periodic side: c_b from `inflow_mass_fraction` (read on
// boundary faces only) where the face mass flux points into the domain, the interior value otherwise.
void fill_mass_fraction_ghosts(const TracerTopology& topology, const FaceVector& mass_flux,
                               const FaceVector& inflow_mass_fraction, CellField& mass_fraction);

// Adds -(1/V) sum_f F_f c_f [kg/(m^3 s)] to `rate` in every interior cell and returns the boundary
// flows. `mass_fraction` must have its ghosts filled.
BoundaryFlow add_advection_rate(const TracerTopology& topology, TvdLimiter limiter, const FaceVector& mass_flux,
                                const CellField& mass_fraction, CellField& rate);

}  // namespace freeboard::scalar
