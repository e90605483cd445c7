// Vortex cores: see vortex_cores.hpp.
#include "diagnostics/vortex_cores.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace freeboard::diagnostics {

namespace {

// The shift of the vertex of the parabola through (-1, low), (0, middle), (1, high) in cells, within
// half a cell; 0 when the three values have no maximum at the middle.
double parabola_vertex(double low, double middle, double high) {
  const double curvature = low - 2.0 * middle + high;
  if (!(curvature < 0.0) || middle < low || middle < high) return 0.0;
  return std::clamp(0.5 * (low - high) / curvature, -0.5, 0.5);
}

using PlaneCell = std::array<int, 2>;

// +1 or -1 where Gamma2 exceeds the core threshold with that sign in a gas cell, 0 elsewhere.
int core_sign(const VortexPlane& plane, const VortexCriteria& criteria, const CoreParameters& parameters, int i,
              int j) {
  if (!plane.is_gas_cell(i, j)) return 0;
  const double gamma2 = criteria.gamma2[plane.at(i, j)];
  return gamma2 > parameters.gamma2_threshold ? 1 : gamma2 < -parameters.gamma2_threshold ? -1 : 0;
}

// Flood fill of the cells of the seed's sign connected to it through faces, in fill order into
// `members`; marks them visited. `stack` is scratch space.
void flood_fill_core(const VortexPlane& plane, const VortexCriteria& criteria, const CoreParameters& parameters,
                     const PlaneCell& seed, int sense, std::vector<char>& is_visited, std::vector<PlaneCell>& stack,
                     std::vector<PlaneCell>& members) {
  members.clear();
  stack.assign(1, seed);
  is_visited[plane.at(seed[0], seed[1])] = 1;
  while (!stack.empty()) {
    const PlaneCell cell = stack.back();
    stack.pop_back();
    members.push_back(cell);
    for (int a = 0; a < 2; ++a)
      for (const int step : {-1, 1}) {
        PlaneCell next = cell;
        next[std::size_t(a)] += step;
        if (core_sign(plane, criteria, parameters, next[0], next[1]) != sense || is_visited[plane.at(next[0], next[1])])
          continue;
        is_visited[plane.at(next[0], next[1])] = 1;
        stack.push_back(next);
      }
  }
}

// Size, mean velocity, circulation and swirling of the core made of `members`.
VortexCore measure_core(const VortexPlane& plane, const VortexCriteria& criteria, const std::vector<PlaneCell>& members,
                        int sense) {
  const double cell_area = plane.spacing[0] * plane.spacing[1];
  VortexCore core;
  core.sense = sense;
  core.n_cells = int(members.size());
  core.area = core.n_cells * cell_area;
  core.equivalent_radius = std::sqrt(core.area / std::numbers::pi);
  int n_swirling = 0;
  for (const auto& [i, j] : members) {
    const std::size_t k = plane.at(i, j);
    for (std::size_t a = 0; a < 2; ++a) core.velocity[a] += plane.velocity[k][a] / core.n_cells;
    core.circulation += criteria.vorticity[k] * cell_area;
    core.peak_swirling_strength = std::max(core.peak_swirling_strength, criteria.swirling_strength[k]);
    if (criteria.swirling_strength[k] > 0.0) ++n_swirling;
  }
  core.swirling_fraction = double(n_swirling) / core.n_cells;
  return core;
}

// The centre of `core`: the largest |Gamma1| in the chosen frame, then a parabola along each axis.
void locate_centre(const VortexPlane& plane, const VortexCriteria& criteria,
                   const CriteriaParameters& criteria_parameters, const CoreParameters& parameters,
                   const std::vector<PlaneCell>& members, VortexCore& core) {
  const PlaneVector frame = parameters.centre_frame == CentreFrame::core ? core.velocity : PlaneVector{0.0, 0.0};
  auto centre_gamma1 = [&](int i, int j) {
    return std::fabs(parameters.centre_frame == CentreFrame::core
                         ? gamma1_at(plane, i, j, criteria_parameters, frame)
                         : (plane.is_gas_cell(i, j) ? criteria.gamma1[plane.at(i, j)] : 0.0));
  };
  PlaneCell peak = members.front();
  double peak_value = -1.0;
  for (const auto& [i, j] : members) {
    const double value = centre_gamma1(i, j);
    // Ties go to the first cell in fill order, which depends on the seed only: deterministic.
    if (value > peak_value) {
      peak_value = value;
      peak = {i, j};
    }
  }
  core.peak_gamma1 = peak_value;
  core.centre = plane.centre(peak[0], peak[1]);
  for (int a = 0; a < 2; ++a) {
    PlaneCell low = peak, high = peak;
    low[std::size_t(a)] -= 1;
    high[std::size_t(a)] += 1;
    if (!plane.is_gas_cell(low[0], low[1]) || !plane.is_gas_cell(high[0], high[1])) continue;
    core.centre[std::size_t(a)] +=
        plane.spacing[std::size_t(a)] *
        parabola_vertex(centre_gamma1(low[0], low[1]), peak_value, centre_gamma1(high[0], high[1]));
  }
}

}  // namespace

std::vector<VortexCore> find_vortex_cores(const VortexPlane& plane, const VortexCriteria& criteria,
                                          const CriteriaParameters& criteria_parameters,
                                          const CoreParameters& parameters) {
  std::vector<char> is_visited(plane.velocity.size(), 0);
  std::vector<PlaneCell> stack, members;
  std::vector<VortexCore> cores;
  for (int seed_j = 0; seed_j < plane.n_y; ++seed_j)
    for (int seed_i = 0; seed_i < plane.n_x; ++seed_i) {
      // 1. A core is the connected region of one sign of Gamma2 around an unvisited seed.
      const int sense = core_sign(plane, criteria, parameters, seed_i, seed_j);
      if (sense == 0 || is_visited[plane.at(seed_i, seed_j)]) continue;
      flood_fill_core(plane, criteria, parameters, {seed_i, seed_j}, sense, is_visited, stack, members);
      if (int(members.size()) < parameters.min_core_cells) continue;
      // 2. Its size, velocity and circulation, then its centre.
      VortexCore core = measure_core(plane, criteria, members, sense);
      locate_centre(plane, criteria, criteria_parameters, parameters, members, core);
      // 3. Kept when it swirls strongly enough.
      if (core.peak_gamma1 < parameters.min_peak_gamma1 || core.swirling_fraction < parameters.min_swirling_fraction)
        continue;
      cores.push_back(core);
    }
  return cores;
}

}  // namespace freeboard::diagnostics
