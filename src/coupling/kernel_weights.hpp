// KernelWeights: how much of a particle belongs to each node of one staggered grid location.
//
// A separable quadratic B-spline (triangular-shaped cloud, Hockney & Eastwood 1981) of width three node
// spacings along each axis: with s the particle's offset from its nearest node in spacings (|s| <= 1/2)
// the weights of the nodes -1, 0, +1 are (1/2 - s)^2 / 2, 3/4 - s^2, (1/2 + s)^2 / 2. They sum to one,
// are continuous with a continuous first derivative in the particle position, and spread a 1.2 mm
// particle over about 10 mm of the paper's 3.3 mm cells, which keeps d(eps)/dt smooth (docs/model.md §17).
// Nodes are the cell centres (void fraction, density) or the faces normal to one axis (velocity,
// pressure gradient, momentum exchange). Weight falling on a node that is not an unknown of the gas
// solver (beyond a wall, or a wall face) is folded onto the nearest unknown node along that axis, so
// nothing is lost; across a periodic side it wraps. An inflow face is a node of its own (its velocity
// is the prescribed one, its pressure gradient that of its half control volume, interphase_exchange.hpp),
// and the weight of the node beyond it is mirrored about it onto the first interior face: with that
// reflection the weights of every face node integrate to the volume of its momentum control volume
// (half a cell for the inflow face, a whole one inside), where folding onto the first interior face
// gave it one and a half cells' worth of particles. An axis without unknown nodes (the
// z faces of the one-cell slab) has no weights: no exchange along it. Interpolation (gas to particle)
// and deposition (particle to gas) use the same weights, which makes the exchange conserve momentum.
#pragma once

#include <array>

#include "core/grid_field.hpp"
#include "flow/boundary_conditions.hpp"

namespace freeboard::coupling {

// The weights of one particle on one grid location: storage offsets in its layout and weights.
struct NodeWeights {
  int n_nodes = 0;
  std::array<long, 27> offset;  // only the first n_nodes entries are set
  std::array<double, 27> weight;
};

class KernelWeights {
 public:
  // Cell-centred nodes.
  static KernelWeights for_cells(const StaggeredGrid& grid, const flow::BoundarySet& boundaries);
  // Nodes on the faces normal to `normal`.
  static KernelWeights for_faces(const StaggeredGrid& grid, const flow::BoundarySet& boundaries, Axis normal);

  // The weights of a particle at `position` [m].
  NodeWeights at(const Vec3& position) const;

  // Whether some axis has no unknown nodes (the z faces of the one-cell slab): `at` then gives no
  // weights anywhere, and the exchange skips the location.
  bool is_empty() const { return m_is_empty; }

 private:
  struct AxisNodes {
    double first_node = 0.0;  // position of node 0 [m]
    double spacing = 1.0;     // [m]
    int lowest = 0;           // unknown node range (inclusive)
    int highest = -1;
    int period = 0;            // > 0: periodic with this many nodes
    bool mirror_low = false;   // weight beyond `lowest` is reflected about it instead of folded onto it
    bool mirror_high = false;  // the same beyond `highest`
  };
  KernelWeights(const StaggeredGrid& grid, const flow::BoundarySet& boundaries, int normal_axis);

  FieldLayout m_layout;
  std::array<AxisNodes, 3> m_axes;
  bool m_is_empty = false;
};

}  // namespace freeboard::coupling
