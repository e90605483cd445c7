// Rules on the [[tracer]] entries that relate keys, run once every key is individually valid.
//
// 1. Tracers need the gas: a case with run.model = "dem" has none.
// 2. A name is lower-case letters, digits and underscores, starting with a letter (it names output
//    datasets, tracer_<name>), and no two tracers share one.
// 3. An injection enters through an inflow side (the [[boundary]] entries over the default set).
// 4. Its patch lies on that side (side_patch_checks.hpp) and it stops after it starts.
// Each message names the entry ("[[tracer]] 1 [[tracer.injection]] 2"), the keys with their values
// and the rule.
#pragma once

#include <string>

#include "casefile/case_config.hpp"
#include "casefile/problems.hpp"
#include "casefile/resolved_values.hpp"

namespace freeboard::casefile {

// True for lower-case letters, digits and underscores starting with a letter: the names that go into
// dataset and column names (tracers, point probes).
bool is_identifier(const std::string& text);

void check_tracer_entries(const CaseConfig& config, const ResolvedValues& values, Problems& problems);

}  // namespace freeboard::casefile
