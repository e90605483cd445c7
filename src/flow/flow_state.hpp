// FlowState: the gas fields of one time level and the history the time scheme needs.
//
// Pressure p [Pa], density rho [kg/m^3] and void fraction eps [-] at cell centres; the interstitial gas
// velocity u [m/s] and the face mass flux F = (eps rho)_f u A [kg/s] on faces. `void_density` is the
// product eps rho [kg/m^3] at cell centres, the conserved density of the volume-averaged continuity
// equation d(eps rho)/dt + div(eps rho u) = 0 (reference paper eq. 3). The `previous` and `before_previous`
// levels hold eps rho and u at t^n and t^(n-1) for backward Euler and BDF2. All fields keep their ghost
// layers filled (flow/boundary_fill).
#pragma once

#include "core/grid_field.hpp"

namespace freeboard::flow {

struct FlowState {
  CellField pressure;
  CellField density;
  CellField void_fraction;
  CellField void_density;
  FaceVector velocity;
  FaceVector mass_flux;
  // eps_f of each momentum control volume, the gas fraction the pressure gradient and gravity act on:
  // the particles' own value when the coupling supplies one (InterphaseMomentum::void_fraction), else
  // the mean of the two cells the face joins.
  FaceVector face_void_fraction;

  CellField previous_void_density;
  CellField before_previous_void_density;
  FaceVector previous_velocity;
  FaceVector before_previous_velocity;

  double time = 0.0;  // [s]
  long n_steps = 0;   // completed flow steps

  FlowState() = default;
  FlowState(const StaggeredGrid& grid, double pressure_value, double density_value)
      : pressure(grid, pressure_value),
        density(grid, density_value),
        void_fraction(grid, 1.0),
        void_density(grid, density_value),
        velocity(grid, 0.0),
        mass_flux(grid, 0.0),
        face_void_fraction(grid, 1.0),
        previous_void_density(grid, density_value),
        before_previous_void_density(grid, density_value),
        previous_velocity(grid, 0.0),
        before_previous_velocity(grid, 0.0) {}
};

// The interphase momentum exchange as the gas sees it, on the velocity faces of each axis: the
// momentum equation gains  - beta (u - v_p)  =  - implicit_coefficient * u + explicit_source, and
// the pressure gradient acts on the gas fraction `void_fraction` of each momentum control volume.
// That fraction is the particles' volume deposited with the same face weights that carry -V_p grad p
// to the particles, so that the pressure force the gas loses is exactly the one the particles gain
// (docs/model.md §18). It is empty (no values) when the gas is given a void fraction on cells only;
// the gas then takes the mean of the two cells.
struct InterphaseMomentum {
  FaceVector implicit_coefficient;  // beta projected to the face [kg/(m^3 s)]
  FaceVector explicit_source;       // beta v_p projected to the face [N/m^3]
  FaceVector void_fraction;         // eps_f of the momentum control volumes [-], or empty

  InterphaseMomentum() = default;
  explicit InterphaseMomentum(const StaggeredGrid& grid)
      : implicit_coefficient(grid, 0.0), explicit_source(grid, 0.0) {}

  bool has_void_fraction() const { return !void_fraction[Axis::x].values.empty(); }
};

}  // namespace freeboard::flow
