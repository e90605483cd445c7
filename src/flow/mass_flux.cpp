#include "flow/mass_flux.hpp"

#include <algorithm>

#include "flow/boundary_fill.hpp"

namespace freeboard::flow {

void compute_mass_fluxes(FlowState& state, const StaggeredGrid& grid, const BoundarySet& boundaries) {
  for (Axis axis : all_axes) {
    const FaceField& velocity = state.velocity[axis];
    FaceField& flux = state.mass_flux[axis];
    const double area = grid.face_area(axis);
    const int a = index(axis);
    const Index3& n = flux.layout.interior();
    const CellField& void_density = state.void_density;
    const long below = void_density.layout.stride(axis);  // the cell below a face, in cell storage
    Index3 at;
    // Every stored face with both neighbouring cells stored: the interior range along the axis, the
    // ghost range across it (outlet faces read the flux of the ghost cell row beyond them). Rows along
    // x are walked by storage offsets (the face layout's x stride is 1, like the cell layout's).
    at[0] = a == 0 ? 0 : -1;
    const int row_length = n[0] + (a == 0 ? 0 : 2);
    for (at[2] = (a == 2 ? 0 : -1); at[2] < n[2] + (a == 2 ? 0 : 1); ++at[2])
      for (at[1] = (a == 1 ? 0 : -1); at[1] < n[1] + (a == 1 ? 0 : 1); ++at[1]) {
        const long face = flux.layout.offset(at), cell = void_density.layout.offset(at);
        for (int i = 0; i < row_length; ++i)
          flux.values[face + i] = 0.5 * (void_density.values[cell + i - below] + void_density.values[cell + i]) *
                                  velocity.values[face + i] * area;
      }
  }
  fill_flux_ghosts(state.mass_flux, boundaries);
}

double cell_mass_imbalance(const FlowState& state, const StaggeredGrid& grid, const TimeDerivative& derivative,
                           double time_step, const Index3& cell) {
  double imbalance =
      (derivative.current * state.void_density(cell) - derivative.previous * state.previous_void_density(cell) +
       derivative.before_previous * state.before_previous_void_density(cell)) *
      grid.cell_volume() / time_step;
  for (Axis axis : all_axes) imbalance += state.mass_flux[axis](shifted(cell, axis, 1)) - state.mass_flux[axis](cell);
  return imbalance;
}

namespace {

// Sum over boundary faces of f(inward mass flow of the face).
template <class Accumulate>
double sum_over_boundary_faces(const FlowState& state, const StaggeredGrid& grid, const BoundarySet& boundaries,
                               Accumulate&& accumulate) {
  double total = 0.0;
  for (Axis axis : all_axes) {
    if (boundaries.is_periodic(axis)) continue;
    const FaceField& flux = state.mass_flux[axis];
    const int a = index(axis);
    const Index3& n = flux.layout.interior();
    Index3 at;
    for (at[2] = 0; at[2] < n[2]; ++at[2])
      for (at[1] = 0; at[1] < n[1]; ++at[1])
        for (at[0] = 0; at[0] < n[0]; ++at[0]) {
          if (at[a] == 0) total += accumulate(flux(at));
          if (at[a] == grid.n_cells[a]) total += accumulate(-flux(at));
        }
  }
  return total;
}

}  // namespace

double net_boundary_inflow(const FlowState& state, const StaggeredGrid& grid, const BoundarySet& boundaries) {
  return sum_over_boundary_faces(state, grid, boundaries, [](double inward) { return inward; });
}

double boundary_inflow(const FlowState& state, const StaggeredGrid& grid, const BoundarySet& boundaries) {
  return sum_over_boundary_faces(state, grid, boundaries, [](double inward) { return std::max(inward, 0.0); });
}

double gas_mass(const FlowState& state, const StaggeredGrid& grid) {
  double mass = 0.0;
  for_each_interior(state.void_density.layout, [&](const Index3& cell) { mass += state.void_density(cell); });
  return mass * grid.cell_volume();
}

}  // namespace freeboard::flow
