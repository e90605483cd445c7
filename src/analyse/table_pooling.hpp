// table_pooling: the rows of several per-eruption tables (eruptions.csv, eruption_vortices.csv) taken
// as one sample, the part `freeboard pool eruptions` (eruption_pooling.hpp) and `freeboard pool
// vortices` (vortex_pooling.hpp) share. A row is kept when its window was complete and its eruption
// time t_e >= T (the statistics' window, after the start-up bubble): an eruption cut by a segment's
// start or end (io/compact_checkpoint.hpp) is not. The kept rows are written as their tables hold
// them, behind a first column `table` (the input's index), so that a pooled file shows where each row
// came from. Deliberately not here: what a row means (each command reads its own columns).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace freeboard::analyse {

// What every pool command takes: OUT, the tables and T.
struct PoolOptions {
  std::filesystem::path output_directory;
  std::vector<std::filesystem::path> tables;  // all with the same columns
  double from_time = 0.0;                     // T [s], >= 0
};

// What a table's reader makes of one row, for the selection.
struct PoolingRow {
  bool is_window_complete = false;
  double eruption_time = 0.0;  // t_e [s]
};

// The selection over all tables: which rows were kept (table index, row index), and why the rest
// were not.
struct PooledRows {
  std::string header;                                     // the tables' common header line
  std::vector<std::pair<std::size_t, std::size_t>> kept;  // (table, row), in input order
  std::vector<std::string> kept_lines;                    // "table,<the row as written>"
  std::size_t n_rows = 0, n_incomplete = 0, n_before = 0;
};

// Reads every table's lines (`what` names the kind in messages), checks that all have the first's
// header, and keeps rows by the rule above; rows[t] is table t's rows as its reader saw them. Throws
// CaseError for a table that cannot be read, IoError for one with other columns or another row count.
PooledRows select_pooled_rows(const std::vector<std::filesystem::path>& tables,
                              const std::vector<std::vector<PoolingRow>>& rows, double from_time,
                              const std::string& what);

// Writes OUT (a pooled table: header "table,<header>", then the kept lines) atomically.
void write_pooled_rows(const std::filesystem::path& path, const PooledRows& pooled);

// The key=value lines of the selection: tables, rows, incomplete_windows, before_from_time,
// from_time_s, eruptions.
void print_selection_lines(const PooledRows& pooled, std::size_t n_tables, double from_time);

}  // namespace freeboard::analyse
