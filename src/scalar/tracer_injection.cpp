// Tracer injection: see tracer_injection.hpp.
#include "scalar/tracer_injection.hpp"

#include <algorithm>

namespace freeboard::scalar {

void fill_inflow_mass_fraction(const StaggeredGrid& grid, const std::vector<TracerInjection>& injections, double time,
                               FaceVector& inflow_mass_fraction) {
  for (const Axis axis : all_axes)
    std::fill(inflow_mass_fraction[axis].values.begin(), inflow_mass_fraction[axis].values.end(), 0.0);
  for (const TracerInjection& injection : injections) {
    if (!(time >= injection.start_time && time < injection.stop_time)) continue;
    const Axis normal = injection.axis;
    FaceField& faces = inflow_mass_fraction[normal];
    Index3 first = {0, 0, 0};
    Index3 last = grid.n_cells;  // exclusive, along the tangential axes
    first[index(normal)] = injection.is_high_side ? grid.cells_along(normal) : 0;
    last[index(normal)] = first[index(normal)] + 1;
    for (int k = first[2]; k < last[2]; ++k)
      for (int j = first[1]; j < last[1]; ++j)
        for (int i = first[0]; i < last[0]; ++i) {
          const Index3 face = {i, j, k};
          const Vec3 centre = grid.face_centre(normal, face);
          bool is_inside = true;
          for (const Axis tangential : all_axes) {
            if (tangential == normal) continue;
            const int a = index(tangential);
            is_inside = is_inside && centre[a] >= injection.from[a] && centre[a] < injection.to[a];
          }
          if (is_inside) faces(face) = injection.mass_fraction;
        }
  }
}

}  // namespace freeboard::scalar
