// Notes on a valid case: what it does that the file does not say in so many words.
//
// An inflow segment or tracer injection acts on whole gas faces (face_coverage.hpp); where those faces
// span another width than to - from, the note gives the effective width along each tangential axis and
// the effective inflow area, so that a jet's velocity and flow rate can be read against the faces that
// carry them. `freeboard check` prints the notes after "ok", and a run writes them to run.log.
#pragma once

#include <string>
#include <vector>

#include "casefile/case_config.hpp"

namespace freeboard::casefile {

// "flow.cells = [21, 56, 1] on domain.size = [0.06888, 0.2016, 0.0096] m": the gas grid in words.
std::string gas_grid_text(const CaseConfig& config);

// The notes of `config`, one sentence each; none for a case whose patches are whole faces (or a DEM case).
std::vector<std::string> case_notes(const CaseConfig& config);

}  // namespace freeboard::casefile
