// The rules shared by inflow segments and tracer injections: a rectangular patch lies on its side, and
// it covers at least one gas face there.
//
// Along the two axes tangential to the side, 0 <= from < to <= size (written as "inside" tests so that
// NaN fails them). The component of from and to normal to the side is ignored. A patch acts on the
// faces whose centres lie in [from, to) (face_coverage.hpp), so one that holds no face centre along
// some axis acts on nothing and is refused. Each message names the entry, its from and to, the side and
// the domain size, and for the faces the width of the patch and of a face.
#pragma once

#include <string>

#include "casefile/problems.hpp"
#include "casefile/resolved_values.hpp"
#include "core/staggered_grid.hpp"
#include "core/vec3.hpp"

namespace freeboard::casefile {

// Appends the problems of the patch entry `patch` of repeated section `section` ("boundary.segment")
// on the side named `side` ("y-low"); `what` names the patch in the message ("segment"). Returns
// true when the patch passed.
bool check_patch_on_side(const ResolvedValues& patch, const std::string& section, const std::string& side,
                         const Vec3& domain_size, const std::string& what, Problems& problems);

// Appends a problem when the patch, on the side named `side` of the gas grid `grid`, covers no face
// centre; `cells_text` names the grid in the message ("flow.cells = [21, 56, 1]").
void check_patch_covers_faces(const ResolvedValues& patch, const std::string& section, const std::string& side,
                              const StaggeredGrid& grid, const std::string& cells_text, const std::string& what,
                              Problems& problems);

}  // namespace freeboard::casefile
