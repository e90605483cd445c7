// Face coverage of a patch on a side (see face_coverage.hpp).
#include "casefile/face_coverage.hpp"

#include <cmath>
#include <cstdio>

namespace freeboard::casefile {

bool AxisCoverage::is_rounded() const {
  // A thousandth of a face is below anything the gas resolves: the reference bed's 9.84 mm orifice on
  // its 3.2803 mm faces (0.2001 m / 61) spans 9.841 mm, 1 micrometre more, and is not reported.
  return std::fabs(effective_width() - width) > 1e-3 * face_width;
}

PatchCoverage patch_coverage(const StaggeredGrid& grid, Axis normal, const Vec3& from, const Vec3& to) {
  PatchCoverage coverage;
  int slot = 0;
  for (const Axis axis : all_axes) {
    if (axis == normal) continue;
    AxisCoverage& along = coverage.along[slot++];
    const int a = index(axis);
    along.axis = axis;
    along.width = to[a] - from[a];
    along.face_width = grid.spacing_along(axis);
    // The same centres, and the same [from, to) test, as InflowSegment::covers and the tracer injection.
    Index3 cell{0, 0, 0};
    for (int k = 0; k < grid.cells_along(axis); ++k) {
      cell[a] = k;
      const double centre = grid.cell_centre(cell)[a];
      if (centre >= from[a] && centre < to[a]) ++along.n_faces;
    }
  }
  return coverage;
}

std::string coverage_text(const AxisCoverage& coverage) {
  const auto millimetres = [](double metres) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.4g mm", metres * 1e3);
    return std::string(buffer);
  };
  std::string text = std::string(freeboard::name(coverage.axis)) + " width " + millimetres(coverage.width) +
                     " covers " + std::to_string(coverage.n_faces) + (coverage.n_faces == 1 ? " face" : " faces") +
                     " of " + millimetres(coverage.face_width);
  if (coverage.n_faces > 0) text += " (effective width " + millimetres(coverage.effective_width()) + ")";
  return text;
}

}  // namespace freeboard::casefile
