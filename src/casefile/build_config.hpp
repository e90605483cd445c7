// The typed CaseConfig read out of individually valid ResolvedValues.
//
// The only place that knows both the key names and the struct members; choices become enum values by
// their position in the case_config.hpp name arrays. Does no validation: resolve_document.cpp has done the
// per-key rules and cross_checks.cpp does the rest on the result.
#pragma once

#include "casefile/case_config.hpp"
#include "casefile/resolved_values.hpp"

namespace freeboard::casefile {

// All six sections filled in; source_path and resolved_text are left empty for the caller.
CaseConfig build_config(const ResolvedValues& values);

}  // namespace freeboard::casefile
