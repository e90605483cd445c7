// Which gas faces of a side a rectangular patch (an inflow segment, a tracer injection) covers.
//
// The gas sets the inflow of a boundary face from the segment that covers the face's centre, and a
// tracer enters through the faces whose centre lies in its injection patch: a patch blows through the
// faces with centres in [from, to) along both axes tangential to the side, and through no others. A
// patch narrower than a face may cover no centre at all and then blows nothing; a patch that covers
// some faces acts with the width of those whole faces, which may differ from to - from. This file
// counts the covered faces along each tangential axis, so that `check` can refuse the first case and
// report the effective width and area of the second (case_notes.hpp).
#pragma once

#include <array>
#include <string>

#include "core/axis.hpp"
#include "core/staggered_grid.hpp"
#include "core/vec3.hpp"

namespace freeboard::casefile {

struct AxisCoverage {
  Axis axis = Axis::x;      // a tangential axis of the side
  double width = 0.0;       // to - from along it [m]
  double face_width = 0.0;  // the gas cell spacing along it [m]
  int n_faces = 0;          // face centres in [from, to)
  double effective_width() const { return n_faces * face_width; }
  // True when the covered faces span a width other than to - from by more than a thousandth of a face.
  bool is_rounded() const;
};

struct PatchCoverage {
  std::array<AxisCoverage, 2> along;  // the two tangential axes, in axis order
  bool covers_a_face() const { return along[0].n_faces > 0 && along[1].n_faces > 0; }
  bool is_rounded() const { return along[0].is_rounded() || along[1].is_rounded(); }
  // The area of the covered faces [m^2].
  double effective_area() const { return along[0].effective_width() * along[1].effective_width(); }
};

// The faces of the side with normal `normal` on `grid` that the patch [from, to) covers.
PatchCoverage patch_coverage(const StaggeredGrid& grid, Axis normal, const Vec3& from, const Vec3& to);

// "x width 0.88 mm covers 0 faces of 3.28 mm": the coverage along one axis in words.
std::string coverage_text(const AxisCoverage& coverage);

}  // namespace freeboard::casefile
