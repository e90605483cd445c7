// The rule shared by inflow segments and tracer injections: a rectangular patch lies on its side.
//
// Along the two axes tangential to the side, 0 <= from < to <= size (written as "inside" tests so that
// NaN fails them). The component of from and to normal to the side is ignored. Each message names the
// entry, its from and to, the side and the domain size.
#pragma once

#include <string>

#include "casefile/problems.hpp"
#include "casefile/resolved_values.hpp"
#include "core/vec3.hpp"

namespace freeboard::casefile {

// Appends the problems of the patch entry `patch` of repeated section `section` ("boundary.segment")
// on the side named `side` ("y-low"); `what` names the patch in the message ("segment").
void check_patch_on_side(const ResolvedValues& patch, const std::string& section, const std::string& side,
                         const Vec3& domain_size, const std::string& what, Problems& problems);

}  // namespace freeboard::casefile
