// Builders for the tracer tests: fields filled by a function of the cell or face centre, and the
// discrete mass-fraction moments the verification tests compare with analytic ones.
#pragma once

#include <cmath>
#include <vector>

#include "core/grid_field.hpp"
#include "scalar/tracer_transport.hpp"

namespace freeboard::testing {

// A cell field with value(centre) in every interior cell.
template <class Value>
CellField cell_field(const StaggeredGrid& grid, Value&& value) {
  CellField field(grid, 0.0);
  for_each_interior(field.layout, [&](const Index3& cell) { field(cell) = value(grid.cell_centre(cell)); });
  return field;
}

// A face vector with value(axis, face index, centre) on every face.
template <class Value>
FaceVector face_vector(const StaggeredGrid& grid, Value&& value) {
  FaceVector field(grid, 0.0);
  for (Axis axis : all_axes)
    for_each_interior(field[axis].layout,
                      [&](const Index3& face) { field[axis](face) = value(axis, face, grid.face_centre(axis, face)); });
  return field;
}

// Sum over interior cells of value(cell, centre).
template <class Value>
double sum_cells(const StaggeredGrid& grid, Value&& value) {
  double sum = 0.0;
  for_each_interior(FieldLayout(grid.n_cells), [&](const Index3& cell) { sum += value(cell, grid.cell_centre(cell)); });
  return sum;
}

// Total tracer mass sum m c V [kg].
inline double tracer_mass(const scalar::TracerTransport& transport, int tracer) {
  return transport.budget(tracer).in_domain;
}

}  // namespace freeboard::testing

namespace freeboard::testing {

// Face mass fluxes [kg/s] of a "breathing" gas on a grid with walls on every side but two openings: a
// steady inflow through the low x faces of rows j = 1, 2 and the high y faces, through which gas leaves
// or enters by turns, plus an interior pattern whose divergence changes the void density cell by cell,
// in and out of phase from step to step. `phase` [rad] sets the point in the cycle, `scale` [kg/s] the size.
inline FaceVector breathing_mass_flux(const StaggeredGrid& grid, double scale, double phase) {
  return face_vector(grid, [&](Axis axis, const Index3& face, const Vec3& centre) {
    const int a = index(axis);
    const bool low = face[a] == 0;
    const bool high = face[a] == grid.n_cells[a];
    if (axis == Axis::z) return 0.0;
    if (axis == Axis::x && low) return (face[1] == 1 || face[1] == 2) ? 0.3 * scale : 0.0;
    if (axis == Axis::y && high) return 0.3 * scale * std::sin(phase + 0.5 * face[0]);
    if (low || high) return 0.0;
    const double x = centre[0] / grid.length_along(Axis::x);
    const double y = centre[1] / grid.length_along(Axis::y);
    return scale * std::sin(6.0 * x + 4.0 * y) * std::cos(phase) * (axis == Axis::x ? 1.0 : -0.7);
  });
}

// The gas's own continuity update eps rho^(n+1) = eps rho^n - dt sum_f F_f n_f / V, written out per face
// here independently of the library, on a grid without periodic axes.
inline CellField continuity_update(const StaggeredGrid& grid, const CellField& void_density, const FaceVector& flux,
                                   double time_step) {
  CellField next = void_density;
  for_each_interior(next.layout, [&](const Index3& cell) {
    double net_outflow = 0.0;
    for (Axis axis : all_axes) net_outflow += flux[axis](shifted(cell, axis, 1)) - flux[axis](cell);
    next(cell) -= time_step * net_outflow / grid.cell_volume();
  });
  return next;
}

}  // namespace freeboard::testing
