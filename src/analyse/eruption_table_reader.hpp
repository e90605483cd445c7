// eruption_table_reader: the eruption events of an eruptions.csv (analyse/eruption_table.hpp) read back,
// for the analyses that take a run's eruptions as given (`freeboard analyse vortices DIR --eruptions
// FILE`, analyse/vortex_analysis.hpp; `freeboard pool eruptions`, analyse/eruption_pooling.hpp).
//
// Each row gives one EruptionEvent (diagnostics/eruption_event.hpp) with what the table holds of it:
// track and its frames, t_e and its cause, the dome (x_0, y_s(x_0), w, min delta), d_b, u_b, tau_1,
// tau_2, whether the window was complete, and the class; times come back exactly (17 digits), the rest
// to the table's 9 digits. Rows stay in the table's order, so an event's index is its `eruption`
// number. Deliberately not here: the release profile and features, which no reader needs yet (they
// stay at their defaults).
#pragma once

#include <filesystem>
#include <vector>

#include "diagnostics/eruption_event.hpp"

namespace freeboard::analyse {

// Throws CaseError when `path` does not exist, IoError when it lacks a column of the table or holds a
// cause or class that is not one of eruption_cause_names or release_class_labels.
std::vector<diagnostics::EruptionEvent> read_eruption_table(const std::filesystem::path& path);

}  // namespace freeboard::analyse
