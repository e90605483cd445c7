// ColumnTable: a table of named numeric columns, written as CSV and as an HDF5 group from one
// description, so that the two files of a diagnostic (vortex_cores.csv and /vortices/cores, ...) cannot
// drift apart.
//
// Each column has a name (the CSV header and the HDF5 dataset name, its unit spelled into it as in every
// Freeboard CSV: `time_s`, `centre_x_m`), an SI unit for the dataset's `unit` attribute, and a kind:
// `integer` (ids, counts, flags; CSV as integers, HDF5 int64), `real` (CSV with 9 significant digits,
// HDF5 float64), `time` (17 digits, so that a time read back is the time written) or `text` (labels;
// CSV as written, HDF5 fixed-length strings, held in `texts` instead of `values`). All columns hold the
// same number of rows. Two more kinds serve the logs a run streams row by row: `scientific` (CSV as
// %.6e: residuals, wall times) and `exact` (17 digits for a quantity that is not a time). A log declares
// its columns once (`LogColumn`: name and kind, e.g. in analyse/bubble_log.hpp); its header and every
// row come from that declaration (`csv_header`, `csv_row`), in the same field formats as write_csv.
// A CSV reads back (`read_csv`) with the kinds it can tell from the text: a column
// all of whose fields parse as numbers ("nan" included) is `real` (integers and times come back as the
// same doubles, times exactly), any other is `text`; units are not in a CSV and come back empty.
// Deliberately not here: which tables exist (their builders, e.g. analyse/vortex_tables.hpp) and the files
// around them.
#pragma once

#include <istream>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "io/hdf5_file.hpp"

namespace freeboard::io {

enum class ColumnKind { integer, real, time, text, scientific, exact };

struct TableColumn {
  std::string name;
  std::string unit;  // SI, "1" for dimensionless numbers, ids and counts
  ColumnKind kind = ColumnKind::real;
  std::vector<double> values;      // every kind but text
  std::vector<std::string> texts;  // text
  std::size_t n_rows() const { return kind == ColumnKind::text ? texts.size() : values.size(); }
};

struct ColumnTable {
  std::vector<TableColumn> columns;
  std::size_t n_rows() const { return columns.empty() ? 0 : columns.front().n_rows(); }
};

// One column of a streamed log: its header name and how its fields are written.
struct LogColumn {
  const char* name;
  ColumnKind kind;
};

// One field of a streamed row: a number for every kind but text (integers as exact doubles), or a text.
using LogValue = std::variant<double, std::string_view>;

// The header line of `columns`, ending in a newline.
std::string csv_header(std::span<const LogColumn> columns);

// One row, ending in a newline: `values[c]` written as `columns[c]` declares. Throws Error when the
// counts differ or a value's type does not fit its column's kind.
std::string csv_row(std::span<const LogColumn> columns, std::span<const LogValue> values);

// The header line and one line per row.
void write_csv(std::ostream& out, const ColumnTable& table);

// The table of a CSV written by write_csv: a header line, then rows of as many comma-separated fields
// (text fields hold no comma). Throws IoError naming `source` and the line for a ragged row.
ColumnTable read_csv(std::istream& in, const std::string& source);

// The column called `name`; throws IoError naming `source` and the column when there is none.
const TableColumn& find_column(const ColumnTable& table, const std::string& name, const std::string& source);

// Group `name` below `parent` with one rank-1 dataset per column, location `location` (one entry per row).
void write_table_group(const Group& parent, const std::string& name, const ColumnTable& table,
                       const std::string& location);

}  // namespace freeboard::io
