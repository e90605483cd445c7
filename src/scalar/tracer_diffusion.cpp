#include "scalar/tracer_diffusion.hpp"

#include <algorithm>

namespace freeboard::scalar {

namespace {

// Calls visit(below, above) for every face that carries diffusion: interior faces, and along periodic
// axes the wrapped face 0.
template <class Visit>
void for_each_diffusive_face(const TracerTopology& topology, Axis axis, Visit&& visit) {
  topology.for_each_face(axis, [&](const Index3& face) {
    if (topology.is_boundary_face(axis, face)) return;
    const Index3 below = topology.wrapped(shifted(face, axis, -1));
    // One cell along a periodic axis: the face joins the cell to itself and carries nothing.
    if (below == face) return;
    visit(below, face);
  });
}

}  // namespace

double add_diffusion_rate(const TracerTopology& topology, double diffusivity, const CellField& carrier_density,
                          const CellField& mass_fraction, const std::vector<FixedMassFractionSide>& fixed_sides,
                          DiffusionPart part, CellField& rate) {
  if (diffusivity == 0.0) return 0.0;
  const StaggeredGrid& grid = topology.grid;
  for (Axis axis : all_axes) {
    const double spacing = grid.spacing_along(axis);
    // D A / (dx V) = D / dx^2 on a uniform grid.
    const double coefficient = 0.5 * diffusivity / (spacing * spacing);
    for_each_diffusive_face(topology, axis, [&](const Index3& below, const Index3& above) {
      const double flow = coefficient * (carrier_density(below) + carrier_density(above)) *
                          (mass_fraction(above) - mass_fraction(below));
      rate(below) += flow;
      rate(above) -= flow;
    });
  }
  // Fixed sides: the gradient over the half cell, D A / ((dx / 2) V) = 2 D / dx^2, with the cell's m.
  double boundary_inflow = 0.0;
  for (const FixedMassFractionSide& side : fixed_sides) {
    const double spacing = grid.spacing_along(side.axis);
    const double coefficient = 2.0 * diffusivity / (spacing * spacing);
    const double wall_value = part == DiffusionPart::full ? side.mass_fraction : 0.0;
    for_each_cell_on_side(topology, side, [&](const Index3& cell) {
      const double flow = coefficient * carrier_density(cell) * (wall_value - mass_fraction(cell));
      rate(cell) += flow;
      boundary_inflow += flow;
    });
  }
  return boundary_inflow * grid.cell_volume();
}

double largest_diffusion_number_per_diffusivity(const TracerTopology& topology, const CellField& start_density,
                                                const CellField& end_density,
                                                const std::vector<FixedMassFractionSide>& fixed_sides) {
  const StaggeredGrid& grid = topology.grid;
  CellField conductance(grid, 0.0);
  for (Axis axis : all_axes) {
    const double spacing = grid.spacing_along(axis);
    for_each_diffusive_face(topology, axis, [&](const Index3& below, const Index3& above) {
      const double face_density =
          0.5 * std::max(start_density(below) + start_density(above), end_density(below) + end_density(above));
      conductance(below) += face_density / (spacing * spacing);
      conductance(above) += face_density / (spacing * spacing);
    });
  }
  for (const FixedMassFractionSide& side : fixed_sides) {
    const double spacing = grid.spacing_along(side.axis);
    for_each_cell_on_side(topology, side, [&](const Index3& cell) {
      conductance(cell) += 2.0 * std::max(start_density(cell), end_density(cell)) / (spacing * spacing);
    });
  }
  double largest = 0.0;
  for_each_interior(conductance.layout, [&](const Index3& cell) {
    largest = std::max(largest, conductance(cell) / std::min(start_density(cell), end_density(cell)));
  });
  return largest;
}

}  // namespace freeboard::scalar
