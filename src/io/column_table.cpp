// ColumnTable: see column_table.hpp.
#include "io/column_table.hpp"

#include <cstdint>
#include <cstdio>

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

}  // namespace

void write_csv(std::ostream& out, const ColumnTable& table) {
  check_rectangular(table);
  for (std::size_t c = 0; c < table.columns.size(); ++c) out << (c > 0 ? "," : "") << table.columns[c].name;
  out << "\n";
  char text[64];
  for (std::size_t row = 0; row < table.n_rows(); ++row) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      const TableColumn& column = table.columns[c];
      if (column.kind == ColumnKind::text) {
        out << (c > 0 ? "," : "") << column.texts[row];
        continue;
      }
      const double value = column.values[row];
      if (column.kind == ColumnKind::integer) std::snprintf(text, sizeof(text), "%lld", static_cast<long long>(value));
      else std::snprintf(text, sizeof(text), column.kind == ColumnKind::time ? "%.17g" : "%.9g", value);
      out << (c > 0 ? "," : "") << text;
    }
    out << "\n";
  }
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
