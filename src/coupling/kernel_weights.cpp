#include "coupling/kernel_weights.hpp"

#include <cmath>

namespace freeboard::coupling {

KernelWeights KernelWeights::for_cells(const StaggeredGrid& grid, const flow::BoundarySet& boundaries) {
  return KernelWeights(grid, boundaries, -1);
}

KernelWeights KernelWeights::for_faces(const StaggeredGrid& grid, const flow::BoundarySet& boundaries, Axis normal) {
  return KernelWeights(grid, boundaries, index(normal));
}

KernelWeights::KernelWeights(const StaggeredGrid& grid, const flow::BoundarySet& boundaries, int normal_axis) {
  Index3 interior = grid.n_cells;
  if (normal_axis >= 0) interior[normal_axis] += 1;
  m_layout = FieldLayout(interior);
  for (int d = 0; d < 3; ++d) {
    const Axis axis = all_axes[d];
    AxisNodes& nodes = m_axes[d];
    const int n = grid.n_cells[d];
    nodes.spacing = grid.spacing[d];
    const bool on_faces = d == normal_axis;
    nodes.first_node = grid.origin[d] + (on_faces ? 0.0 : 0.5 * grid.spacing[d]);
    if (boundaries.is_periodic(axis)) {
      nodes.period = n;
      nodes.lowest = 0;
      nodes.highest = n - 1;
    } else if (on_faces) {
      const flow::BoundaryKind low = boundaries.at(axis, flow::Side::low).kind;
      const flow::BoundaryKind high = boundaries.at(axis, flow::Side::high).kind;
      nodes.lowest = low == flow::BoundaryKind::wall ? 1 : 0;
      nodes.highest = high == flow::BoundaryKind::wall ? n - 1 : n;
      nodes.mirror_low = low == flow::BoundaryKind::inflow;
      nodes.mirror_high = high == flow::BoundaryKind::inflow;
    } else {
      nodes.lowest = 0;
      nodes.highest = n - 1;
    }
    m_is_empty = m_is_empty || nodes.highest < nodes.lowest;
  }
}

NodeWeights KernelWeights::at(const Vec3& position) const {
  // One named result returned on every path, so that the compiler builds it in the caller's slot: a
  // second `return {}` made it copy the 436-byte struct on every call (a fifth of this function's time
  // in the reference-bed run, perf).
  NodeWeights result;
  if (m_is_empty) return result;
  // Per axis: up to three distinct nodes after folding, with their weights.
  int count[3] = {0, 0, 0};
  int node[3][3];
  double weight[3][3];
  for (int d = 0; d < 3; ++d) {
    const AxisNodes& nodes = m_axes[d];
    const double t = (position[d] - nodes.first_node) / nodes.spacing;
    const int nearest = static_cast<int>(std::floor(t + 0.5));
    const double s = t - nearest;
    const double spline[3] = {0.5 * (0.5 - s) * (0.5 - s), 0.75 - s * s, 0.5 * (0.5 + s) * (0.5 + s)};
    // One unknown node (the slab's single cell across its depth): everything folds onto it, summed in
    // the order of the general path below, so the weight is the same to the last bit.
    if (nodes.period == 0 && nodes.lowest == nodes.highest) {
      node[d][0] = nodes.lowest;
      weight[d][0] = 0.0 + spline[0] + spline[1] + spline[2];
      count[d] = 1;
      continue;
    }
    // Inside, the three nodes are distinct and need no folding (the common case).
    if (nodes.period == 0 && nearest - 1 >= nodes.lowest && nearest + 1 <= nodes.highest) {
      for (int k = 0; k < 3; ++k) {
        node[d][k] = nearest - 1 + k;
        weight[d][k] = spline[k];
      }
      count[d] = 3;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      int target = nearest - 1 + k;
      if (nodes.period > 0) target = ((target % nodes.period) + nodes.period) % nodes.period;
      else if (target < nodes.lowest) target = nodes.mirror_low ? 2 * nodes.lowest - target : nodes.lowest;
      else if (target > nodes.highest) target = nodes.mirror_high ? 2 * nodes.highest - target : nodes.highest;
      int slot = 0;
      while (slot < count[d] && node[d][slot] != target) ++slot;
      if (slot == count[d]) {
        node[d][slot] = target;
        weight[d][slot] = 0.0;
        ++count[d];
      }
      weight[d][slot] += spline[k];
    }
  }
  const long stride_y = m_layout.stride(Axis::y), stride_z = m_layout.stride(Axis::z);
  const long origin = m_layout.offset({0, 0, 0});
  for (int c = 0; c < count[2]; ++c)
    for (int b = 0; b < count[1]; ++b) {
      const long row = origin + node[1][b] * stride_y + node[2][c] * stride_z;
      const double weight_yz = weight[1][b] * weight[2][c];
      for (int a = 0; a < count[0]; ++a) {
        result.offset[result.n_nodes] = row + node[0][a];
        result.weight[result.n_nodes] = weight[0][a] * weight_yz;
        ++result.n_nodes;
      }
    }
  return result;
}

}  // namespace freeboard::coupling
