// Rules on the probes ([probes], [[particle_probe]], [[point_probe]]) that relate keys, run once every
// key is individually valid.
//
// 1. A particle probe's id names a particle: below particles.count for a filled bed (the fill numbers
//    its particles 0 to count - 1); a bed read from particles.initial_bed is checked when the run
//    starts (run/probe_writer.hpp), since its ids are in the file. No id twice.
// 2. Point probes read the gas: they need run.model = "cfd-dem".
// 3. A point's name is lower-case letters, digits and underscores (it is a field of probe_points.csv),
//    and no two points share one.
// 4. A point lies inside the domain [0, domain.size] (a point on the boundary belongs to the cell beside it).
// Each message names the entry ("[[point_probe]] 2"), the key with its value and the rule.
#pragma once

#include "casefile/case_config.hpp"
#include "casefile/problems.hpp"
#include "casefile/resolved_values.hpp"

namespace freeboard::casefile {

void check_probe_entries(const CaseConfig& config, const ResolvedValues& values, Problems& problems);

}  // namespace freeboard::casefile
