#include "flow/boundary_fill.hpp"

#include <cmath>

namespace freeboard::flow {

namespace {

// Calls visit(ghost, source, side) with the storage offsets of every ghost entry of `layout` on both
// sides of `axis` and of the entry it copies from, over the whole stored extent of the other two axes
// (so that edges and corners are filled when axes go in turn). `source_of(ghost_coordinate)` names the
// coordinate the ghost copies from. The plane is walked by strides: across the one cell of a slab the
// ghost planes are as large as the grid, and they are filled several times per outer iteration.
template <class SourceOf, class Visit>
void for_each_ghost_plane(const FieldLayout& layout, Axis axis, SourceOf&& source_of, Visit&& visit) {
  const int a = index(axis), b = (a + 1) % 3, c = (a + 2) % 3;
  const Index3& n = layout.interior();
  const long stride_b = layout.stride(all_axes[b]), stride_c = layout.stride(all_axes[c]);
  for (int ghost : {-1, n[a]}) {
    Index3 corner;
    corner[a] = ghost;
    corner[b] = -1;
    corner[c] = -1;
    const long first = layout.offset(corner);
    const long to_source = long(source_of(ghost) - ghost) * layout.stride(axis);
    const Side side = ghost < 0 ? Side::low : Side::high;
    for (int k = 0; k <= n[c] + 1; ++k)
      for (int j = 0; j <= n[b] + 1; ++j) {
        const long at = first + k * stride_c + j * stride_b;
        visit(at, at + to_source, side);
      }
  }
}

// Calls visit(at) for every stored entry whose coordinate along `axis` is `plane`.
template <class Visit>
void for_each_in_plane(const FieldLayout& layout, Axis axis, int plane, int first, Visit&& visit) {
  const int a = index(axis), b = (a + 1) % 3, c = (a + 2) % 3;
  const Index3& n = layout.interior();
  Index3 at;
  at[a] = plane;
  for (at[c] = first; at[c] < n[c] - first; ++at[c])
    for (at[b] = first; at[b] < n[b] - first; ++at[b]) visit(at);
}

// Stored coordinate copied by a ghost along an axis with `interior` entries: the periodic image when
// `periodic_count` > 0, else the adjacent interior entry.
int ghost_source(int ghost, int interior, int periodic_count) {
  if (periodic_count > 0) return ghost < 0 ? ghost + periodic_count : ghost - periodic_count;
  return ghost < 0 ? 0 : interior - 1;
}

}  // namespace

TangentialClosure tangential_closure(const BoundarySet& boundaries, Axis component, Axis across, Side side) {
  const BoundaryCondition& condition = boundaries.at(across, side);
  switch (condition.kind) {
    case BoundaryKind::wall:
      if (condition.slip == WallSlip::no_slip) return {true, condition.wall_velocity[index(component)]};
      return {false, 0.0};
    case BoundaryKind::inflow: return {true, 0.0};
    case BoundaryKind::outlet:
    case BoundaryKind::periodic: break;
  }
  return {false, 0.0};
}

void fill_cell_ghosts(CellField& field, const BoundarySet& boundaries, OutletGhost at_outlets) {
  for (Axis axis : all_axes) {
    const int n = field.layout.interior_along(axis);
    const int period = boundaries.is_periodic(axis) ? n : 0;
    for_each_ghost_plane(
        field.layout, axis, [&](int ghost) { return ghost_source(ghost, n, period); },
        [&](long at, long from, Side side) {
          const BoundaryCondition& condition = boundaries.at(axis, side);
          std::vector<double>& values = field.values;
          if (condition.kind != BoundaryKind::outlet || at_outlets == OutletGhost::zero_gradient)
            values[at] = values[from];
          else values[at] = at_outlets == OutletGhost::outlet_pressure ? condition.pressure : 0.0;
        });
  }
}

void apply_boundary_velocities(FaceVector& velocity, const CellField& void_fraction, const StaggeredGrid& grid,
                               const BoundarySet& boundaries, double time) {
  for (Axis axis : all_axes) {
    FaceField& component = velocity[axis];
    const int a = index(axis);
    for (Side side : {Side::low, Side::high}) {
      const BoundaryCondition& condition = boundaries.at(axis, side);
      if (condition.kind != BoundaryKind::wall && condition.kind != BoundaryKind::inflow) continue;
      const int face = side == Side::low ? 0 : grid.n_cells[a];
      const double inward = side == Side::low ? 1.0 : -1.0;
      for_each_in_plane(component.layout, axis, face, 0, [&](const Index3& at) {
        if (condition.kind == BoundaryKind::wall) {
          component(at) = 0.0;
          return;
        }
        const double face_void_fraction = 0.5 * (void_fraction(shifted(at, axis, -1)) + void_fraction(at));
        const double superficial = condition.inflow_velocity(grid.face_centre(axis, at), a, time);
        component(at) = inward * superficial / face_void_fraction;
      });
    }
  }
}

namespace {

// Fills the ghosts of one face field; `mirror` selects the velocity rule across tangential axes.
void fill_face_ghosts(FaceField& field, const BoundarySet& boundaries, bool mirror) {
  for (Axis axis : all_axes) {
    const int n = field.layout.interior_along(axis);
    const bool along_normal = axis == field.normal;
    // Along its own axis a face field has n_cells + 1 entries of which the last repeats the first
    // when periodic; across a periodic tangential axis it has n_cells entries.
    const int period = boundaries.is_periodic(axis) ? (along_normal ? n - 1 : n) : 0;
    // The far boundary face of a periodic axis is the image of the near one; it goes first because
    // with a single cell the ghost beyond it copies it.
    if (along_normal && period > 0)
      for_each_in_plane(field.layout, axis, n - 1, -1, [&](const Index3& at) {
        Index3 from = at;
        from[index(axis)] = 0;
        field(at) = field(from);
      });
    const auto source_of = [&](int ghost) { return ghost_source(ghost, n, period); };
    if (period > 0 || along_normal || !mirror) {
      for_each_ghost_plane(field.layout, axis, source_of,
                           [&](long at, long from, Side) { field.values[at] = field.values[from]; });
      continue;
    }
    // The closure of each side, looked up once per plane rather than once per ghost (across the one
    // cell of a slab the ghost planes are as large as the grid).
    const TangentialClosure low = tangential_closure(boundaries, field.normal, axis, Side::low);
    const TangentialClosure high = tangential_closure(boundaries, field.normal, axis, Side::high);
    for_each_ghost_plane(field.layout, axis, source_of, [&](long at, long from, Side side) {
      const TangentialClosure& closure = side == Side::low ? low : high;
      field.values[at] = closure.is_dirichlet ? 2.0 * closure.value - field.values[from] : field.values[from];
    });
  }
}

}  // namespace

void fill_velocity_ghosts(FaceVector& velocity, const BoundarySet& boundaries) {
  for (Axis axis : all_axes) fill_face_ghosts(velocity[axis], boundaries, true);
}

void fill_flux_ghosts(FaceVector& mass_flux, const BoundarySet& boundaries) {
  for (Axis axis : all_axes) fill_face_ghosts(mass_flux[axis], boundaries, false);
}

}  // namespace freeboard::flow
