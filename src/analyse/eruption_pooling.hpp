// eruption_pooling: `freeboard pool eruptions OUT TABLE... [--from T] [--interstitial-velocity U]`,
// the eruptions of several eruption tables (eruptions.csv, analyse/eruption_table.hpp) taken as one
// sample: the segments of a run carried by compact checkpoints (io/compact_checkpoint.hpp), whose gas frames
// no longer exist together, or independent realizations of one case.
//
// A row is kept by the rule of table_pooling.hpp: its window was complete (the frames covered [t_e - tau_1,
// t_e + tau_2], diagnostics/eruption_analysis.hpp: an eruption cut by a segment's start or end is
// not) and t_e >= T (the statistics' window, after the start-up bubble). The class frequencies, their
// Wilson 95 % intervals and the mean alpha come from the kept rows by the code of a run's own tables
// (analyse/eruption_table.hpp, diagnostics/release_frequencies.hpp). Writes OUT/eruptions.csv (the kept
// rows, each line as its table holds it, behind a first column `table`: the input's index) and
// OUT/release_classes.csv, atomically, and key=value lines on stdout. Deliberately not here: reading
// frames (`analyse eruptions`).
#pragma once

#include "analyse/table_pooling.hpp"

namespace freeboard::analyse {

// The tables are eruptions.csv files.
struct EruptionPoolOptions : PoolOptions {
  double interstitial_minimum_fluidisation_velocity = 0.0;  // u_i [m/s] for alpha; 0: unknown
};

// Returns 0; throws CaseError for a missing table, IoError for a table that is not an eruption table
// or whose columns differ from the first's.
int pool_eruptions(const EruptionPoolOptions& options);

}  // namespace freeboard::analyse
