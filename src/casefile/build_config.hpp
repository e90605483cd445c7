// The typed CaseConfig read out of individually valid ResolvedValues.
//
// The keys of the plain sections go into the members their declarations bind (case_schema.cpp); the
// entries of the repeated sections ([[boundary]], [[tracer]]) become list elements here, the one place
// that knows both their key names and their structs (boundary_entries.cpp holds the inverse for the
// boundaries, for the echo). Choices become enum values by their position in the case_config.hpp name
// arrays. Does no validation: resolve_document.cpp has done the per-key rules and cross_checks.cpp does
// the rest on the result.
#pragma once

#include <string>

#include "casefile/case_config.hpp"
#include "casefile/resolved_values.hpp"

namespace freeboard::casefile {

// Every section filled in, the boundaries as the default set (default_boundaries.hpp) with the sides of
// the [[boundary]] entries replaced; source_path and resolved_text are left empty for the caller.
CaseConfig build_config(const ResolvedValues& values);

// Axis and side of a side name ("y-low"); a name that is not a side is a programming error.
struct BoundaryPlace {
  Axis axis;
  flow::Side side;
};
BoundaryPlace boundary_place(const std::string& side);

}  // namespace freeboard::casefile
