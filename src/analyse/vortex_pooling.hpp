// vortex_pooling: `freeboard pool vortices OUT TABLE... [--from T]`, the toroidal-vortex signature of
// several eruption-vortex tables (eruption_vortices.csv of `analyse vortices --eruptions`,
// analyse/vortex_tables.hpp) taken as one sample: the segments of a run carried by compact checkpoints, or
// independent realizations of one case.
//
// A row is kept by the rule of table_pooling.hpp: its matching window was complete and t_e >= T. Of
// the kept rows it reports the fraction with a toroidal pair (Levy & Lockwood's counter-rotating pair
// moving to the walls and then up, diagnostics/eruption_vortex_match.hpp) with its Wilson 95 %
// interval, the mean delay t_0 - t_e of those pairs, and how many rows ended in each status (the
// first test an eruption failed). Writes OUT/eruption_vortices.csv (the kept rows as written, behind
// a first column `table`) atomically, and key=value lines on stdout. Deliberately not here: finding
// vortices (`analyse vortices`).
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include "analyse/table_pooling.hpp"
#include "diagnostics/eruption_vortex_match.hpp"

namespace freeboard::analyse {

// The tables are eruption_vortices.csv files.
using VortexPoolOptions = PoolOptions;

// The statistics of the kept rows.
struct VortexPool {
  PooledRows rows;
  diagnostics::SignatureFrequency frequency;
  double mean_delay = 0.0;                 // t_0 - t_e over the rows with a pair [s], NaN without one
  std::vector<std::size_t> status_counts;  // by diagnostics::signature_status_names
};

// Pools and writes OUT/eruption_vortices.csv; throws CaseError for a missing table, IoError for a
// table that is not an eruption-vortex table (a column missing, a status the matcher does not know)
// or whose columns differ from the first's.
VortexPool pool_vortex_tables(const VortexPoolOptions& options);

// The command: pool_vortex_tables, then the key=value lines. Returns 0.
int pool_vortices(const VortexPoolOptions& options);

}  // namespace freeboard::analyse
