// InterphaseExchange: the two stages of the gas-particle coupling, with one set of kernel weights.
//
// Particles to gas (reference paper eq. 6, docs/model.md §17 and §18): the void fraction
//   eps_cell = 1 - sum_i w_i V_p,i / V_cell   (true particle volumes in the slab cells, kernel weights w)
// bounded below by `minimum_void_fraction`, and the reaction on the faces of each axis
//   beta_f = sum_i w_i K_i / V_cell,   S_f = sum_i w_i K_i v_i / V_cell,
// which the gas momentum takes as -beta_f u_f + S_f, implicit in u_f, and the gas fraction of each
// momentum control volume eps_f = 1 - sum_i w_i V_p,i / V_f, which the gas's pressure gradient acts on.
// Gas to particles (eq. 1): eps, rho, u and grad p interpolated from their own locations with the same
// weights, K_i = V_p beta / (1 - eps) from the drag law (eps clipped to >= 0.1 for the law only,
// docs/model.md §16; in a mixture with the local Sauter mean diameter, interpolated as the ratio of
// the deposited sum V_p and sum V_p / d), and the particle forcing F_i = K_i (u_i - v_i) - V_p grad p held during the DEM
// sub-steps. Because the weights are the same, the momentum the gas receives, sum_f V (S_f - beta_f u_f),
// is exactly minus sum_i K_i (u_i - v_i) the particles receive along every axis that has gas unknowns,
// and the pressure force the particles receive, -sum_f (1 - eps_f) V_f grad p_f, is exactly what the
// gas's -eps_f grad p leaves of the mixture's -grad p; along the thickness of the one-cell slab the gas
// has no unknowns and the particles' drag there goes to the front and back walls.
// An inflow face has no momentum unknown, but the particles near it feel the gradient of its half
// control volume V_h (between the face and the first cell centre), from that volume's steady balance
//   eps_h V_h (-dp/dn + rho g_n) = D_h,   D_h = sum_i w_i K_i (u_i - v_i)_n,
// evaluated with the drag just computed (docs/model.md §18). With it the gas force on a fixed packed
// bed equals the drop from the inflow face times the cross-section, row by row.
#pragma once

#include <array>

#include "core/grid_field.hpp"
#include "coupling/drag_law.hpp"
#include "coupling/kernel_weights.hpp"
#include "dem/particles.hpp"
#include "flow/flow_state.hpp"
#include "flow/gas_properties.hpp"

namespace freeboard::coupling {

// Which way momentum goes between the phases (docs/model.md §17): both ways, or from the gas to the
// particles only, the gas then seeing no particles (void fraction 1, no drag reaction).
enum class CouplingMode { two_way, one_way };

struct CouplingSettings {
  CouplingMode mode = CouplingMode::two_way;
  DragLaw drag_law = DragLaw::beetstra;
  // Guards the gas equations against a collapsed cell; a settled bed of spheres is at 0.36-0.42.
  double minimum_void_fraction = 0.2;
  // Lower clip of eps in the drag law only (CFDEM's minVoidfraction, docs/model.md §16).
  double minimum_drag_void_fraction = 0.1;
  friend bool operator==(const CouplingSettings&, const CouplingSettings&) = default;
};

class InterphaseExchange {
 public:
  InterphaseExchange(const StaggeredGrid& grid, const flow::BoundarySet& boundaries, const CouplingSettings& settings,
                     const Vec3& gravity);

  // Writes the void fraction of every interior cell from the particles' volumes.
  void deposit_void_fraction(const dem::Particles& particles, CellField& void_fraction) const;

  // Sets particles.forcing (K, u, -V_p grad p) from the gas state.
  void gas_to_particles(const flow::FlowState& gas, const flow::GasProperties& properties,
                        dem::Particles& particles) const;

  // Deposits the current forcing coefficients, particle velocities and particle volumes onto the faces.
  void particles_to_gas(const dem::Particles& particles, flow::InterphaseMomentum& interphase) const;

  const CouplingSettings& settings() const { return m_settings; }

 private:
  // (p_E - p_P) / dx on every face, zero on the inflow faces.
  std::array<FaceField, 3> interior_pressure_gradient(const flow::FlowState& gas) const;
  // dp/dx_a on the inflow faces normal to `axis` from the balance of their half control volumes, with
  // the drag of the forcing just computed; zero elsewhere.
  FaceField inflow_pressure_gradient(const flow::FlowState& gas, const dem::Particles& particles, Axis axis) const;
  // Adds -V_p times the interpolated inflow-face gradient to the forcing of the particles near an inflow.
  void add_inflow_pressure_force(const flow::FlowState& gas, dem::Particles& particles) const;
  // Whether face `coordinate` along `axis` lies on an inflow side.
  bool is_inflow_face(Axis axis, int coordinate) const;
  // Whether a particle at `position` is within the face kernel's reach of an inflow plane normal to `axis`.
  bool is_near_inflow(Axis axis, const Vec3& position) const;
  // Per cell, interleaved: sum_i w_i V_p,i and sum_i w_i V_p,i / d_i [m^3, m^2].
  std::vector<double> deposit_sauter_sums(const dem::Particles& particles) const;

  StaggeredGrid m_grid;
  CouplingSettings m_settings;
  Vec3 m_gravity;  // [m/s^2]
  KernelWeights m_cells;
  std::size_t m_cells_size;  // values of a CellField, the index range of the cell weights' offsets
  std::array<KernelWeights, 3> m_faces;
  std::array<std::array<bool, 2>, 3> m_inflow_sides{};  // [axis][low, high]: an inflow side
};

}  // namespace freeboard::coupling
