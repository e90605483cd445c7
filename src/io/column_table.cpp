// ColumnTable: see column_table.hpp.
#include "io/column_table.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/error.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

namespace {

void check_rectangular(const ColumnTable& table) {
  for (const TableColumn& column : table.columns)
    FREEBOARD_CHECK(column.n_rows() == table.n_rows(), Error,
                    "column table: column '" << column.name << "' has " << column.n_rows() << " rows, not "
                                             << table.n_rows());
}

// The comma-separated fields of one line.
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// Whether the whole of `text` is a number, and which.
bool parses_as_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

// Appends the CSV text of a number in the format of `kind` (not text) to `line`.
void append_number(std::string& line, ColumnKind kind, double value) {
  char text[64];
  switch (kind) {
    case ColumnKind::integer: std::snprintf(text, sizeof(text), "%lld", static_cast<long long>(value)); break;
    case ColumnKind::time:
    case ColumnKind::exact: std::snprintf(text, sizeof(text), "%.17g", value); break;
    case ColumnKind::scientific: std::snprintf(text, sizeof(text), "%.6e", value); break;
    case ColumnKind::real:
    case ColumnKind::text: std::snprintf(text, sizeof(text), "%.9g", value); break;
  }
  line += text;
}

}  // namespace

std::string csv_header(std::span<const LogColumn> columns) {
  std::string line;
  for (std::size_t c = 0; c < columns.size(); ++c) (line += c > 0 ? "," : "") += columns[c].name;
  return line + "\n";
}

std::string csv_row(std::span<const LogColumn> columns, std::span<const LogValue> values) {
  FREEBOARD_CHECK(columns.size() == values.size(), Error,
                  "CSV row: " << values.size() << " values for " << columns.size() << " columns");
  std::string line;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c > 0) line += ',';
    const bool is_text = columns[c].kind == ColumnKind::text;
    FREEBOARD_CHECK(is_text == std::holds_alternative<std::string_view>(values[c]), Error,
                    "CSV row: the value of column '" << columns[c].name << "' is " << (is_text ? "not " : "")
                                                     << "a text");
    if (is_text) line += std::get<std::string_view>(values[c]);
    else append_number(line, columns[c].kind, std::get<double>(values[c]));
  }
  return line + "\n";
}

void write_csv(std::ostream& out, const ColumnTable& table) {
  check_rectangular(table);
  for (std::size_t c = 0; c < table.columns.size(); ++c) out << (c > 0 ? "," : "") << table.columns[c].name;
  out << "\n";
  std::string line;
  for (std::size_t row = 0; row < table.n_rows(); ++row) {
    line.clear();
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      const TableColumn& column = table.columns[c];
      if (c > 0) line += ',';
      if (column.kind == ColumnKind::text) line += column.texts[row];
      else append_number(line, column.kind, column.values[row]);
    }
    out << line << "\n";
  }
}

ColumnTable read_csv(std::istream& in, const std::string& source) {
  std::string line;
  FREEBOARD_CHECK(std::getline(in, line), IoError, source << ": no header line");
  const std::vector<std::string> names = fields_of(line);
  std::vector<std::vector<std::string>> fields(names.size());
  for (std::size_t line_number = 2; std::getline(in, line); ++line_number) {
    if (line.empty()) continue;
    const std::vector<std::string> row = fields_of(line);
    FREEBOARD_CHECK(row.size() == names.size(), IoError,
                    source << ", line " << line_number << ": " << row.size() << " fields, the header has "
                           << names.size());
    for (std::size_t c = 0; c < names.size(); ++c) fields[c].push_back(row[c]);
  }
  ColumnTable table;
  for (std::size_t c = 0; c < names.size(); ++c) {
    TableColumn column{names[c], "", ColumnKind::real, {}, {}};
    double value = 0.0;
    for (const std::string& field : fields[c]) {
      if (!parses_as_number(field, value)) {
        column.kind = ColumnKind::text;
        break;
      }
      column.values.push_back(value);
    }
    if (column.kind == ColumnKind::text) {
      column.values.clear();
      column.texts = fields[c];
    }
    table.columns.push_back(std::move(column));
  }
  return table;
}

const TableColumn& find_column(const ColumnTable& table, const std::string& name, const std::string& source) {
  for (const TableColumn& column : table.columns)
    if (column.name == name) return column;
  throw IoError(source + ": no column '" + name + "'");
}

void write_table_group(const Group& parent, const std::string& name, const ColumnTable& table,
                       const std::string& location) {
  check_rectangular(table);
  const Group group = parent.create_group(name);
  for (const TableColumn& column : table.columns) {
    const Annotation annotation{.unit = column.unit, .location = location};
    if (column.kind == ColumnKind::text) {
      write_dataset(group, column.name, std::span<const std::string>(column.texts), annotation);
    } else if (column.kind == ColumnKind::integer) {
      std::vector<std::int64_t> integers;
      for (const double value : column.values) integers.push_back(static_cast<std::int64_t>(value));
      write_dataset(group, column.name, std::span<const std::int64_t>(integers), annotation);
    } else {
      write_dataset(group, column.name, std::span<const double>(column.values), annotation);
    }
  }
}

}  // namespace freeboard::io
