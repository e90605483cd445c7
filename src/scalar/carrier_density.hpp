// Carrier density: the tracer module's own copy of the gas density eps rho, advanced with the same face
// mass fluxes as the tracer.
//
//   m(t^n + tau) = m^n + tau dm/dt,   dm/dt = -(1/V) sum_f F_f n_f   [kg/(m^3 s)]
// is the discrete continuity equation with the fluxes held over the flow step, so m varies linearly in
// time inside a step and tracer density q = m c and m move by identical fluxes: a uniform c stays uniform
// to round-off whatever the fluxes are (README.md, the consistency design). Along periodic axes the flux
// on face 0 closes the loop. Does not compare m with the gas's eps rho; the transport class reports that.
#pragma once

#include "core/grid_field.hpp"
#include "scalar/tracer_topology.hpp"

namespace freeboard::scalar {

// dm/dt in every interior cell from face mass fluxes F [kg/s] (positive along +axis).
CellField carrier_density_rate(const TracerTopology& topology, const FaceVector& mass_flux);

// m^n + tau * rate in every interior cell [kg/m^3]; ghosts untouched.
void carrier_density_at(const CellField& start, const CellField& rate, double tau, CellField& density);

}  // namespace freeboard::scalar
