// The gas momentum equation of one velocity component, assembled on its staggered control volumes.
//
// Model A of Anderson & Jackson (reference paper eq. 4, docs/model.md §9 and §11) for the component along a,
// on the control volume V centred on a face normal to a:
//   [c0 (eps rho)_f u - c1 (eps rho)^n_f u^n + c2 (eps rho)^(n-1)_f u^(n-1)] V / dt + sum_cv F_cv u_cv
//     = - eps_f (p_E - p_P) A_a + div(eps sigma)_a V - beta_f u V + S_f V + eps_f rho_f g_a V,
// sigma = mu [grad u + grad u^T - (2/3) div u I] the Newtonian stress (eq. 5, written as the stress, so
// -div(eps tau) of the paper with the momentum-flux tau = -sigma). The part mu grad u_a is implicit
// (diffusion links); the transpose and dilatation parts are explicit sources from the latest iterate
// (they vanish for constant eps and divergence-free flow). Convection is first-order upwind in the
// matrix plus a deferred TVD correction in the source. Drag beta_f V sits on the diagonal (implicit, as
// the gas relaxation time eps rho / beta ~ 1e-4 s is of the order of the step). The control-volume mass
// fluxes F_cv are averages of the two face fluxes of the continuity cells that the CV face cuts, so the
// momentum CV conserves mass whenever the two cells do. The assembly is written once for all axes.
#pragma once

#include <vector>

#include "core/vec3.hpp"
#include "flow/boundary_conditions.hpp"
#include "flow/flow_settings.hpp"
#include "flow/flow_state.hpp"
#include "flow/gas_properties.hpp"
#include "flow/linear_system.hpp"
#include "flow/mass_flux.hpp"
#include "flow/unknown_numbering.hpp"

namespace freeboard::flow {

// Everything the momentum assembly reads; the state holds the latest iterate and the mass fluxes.
struct MomentumContext {
  const StaggeredGrid& grid;
  const BoundarySet& boundaries;
  const GasProperties& gas;
  const FlowSettings& settings;
  const FlowState& state;
  const InterphaseMomentum& interphase;
  Vec3 gravity;      // [m/s^2]
  double time_step;  // [s]
  TimeDerivative derivative;
};

// Per-row coefficients the pressure correction needs: the relaxed diagonal a_P / alpha_u and sum a_nb.
struct MomentumCoefficients {
  std::vector<double> relaxed_diagonal;
  std::vector<double> neighbour_sum;
};

// Residual of the unrelaxed equation at the latest iterate, and the scale it is normalised by.
struct MomentumResidual {
  double absolute = 0.0;  // sum |b - A u| [N]
  double scale = 0.0;     // sum (|a_P u| + |pressure force| + |gravity|) [N]
};

// Assembles the relaxed momentum equation of the component along `axis` into `system`.
MomentumResidual assemble_momentum(const MomentumContext& context, Axis axis, const UnknownNumbering& numbering,
                                   LinearSystem& system, MomentumCoefficients& coefficients);

}  // namespace freeboard::flow
