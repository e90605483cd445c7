// A BoundarySet written back as [[boundary]] entries, for the echo of resolved values and the template.
//
// The inverse of the boundary part of build_config.cpp: one entry per side in the order x-low, x-high,
// y-low, y-high, z-low, z-high, each holding the keys its kind applies to (the declarations'
// applies_when) and, for an inflow, one [[boundary.segment]] entry per segment. Printed by case_text.cpp,
// the entries read back to the same BoundarySet bit for bit. No validation: the set is already valid.
#pragma once

#include <vector>

#include "casefile/resolved_values.hpp"
#include "casefile/schema.hpp"
#include "flow/boundary_conditions.hpp"

namespace freeboard::casefile {

// The six entries of `boundaries`, their keys pointing into `keys` (the declarations of case_schema.cpp).
std::vector<ResolvedValues> boundary_entries(const flow::BoundarySet& boundaries,
                                             const std::vector<KeyDeclaration>& keys);

}  // namespace freeboard::casefile
