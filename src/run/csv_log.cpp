#include "run/csv_log.hpp"

#include "core/error.hpp"

namespace freeboard::run {

int time_column_of(std::span<const io::LogColumn> columns) {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].kind == io::ColumnKind::time) return int(c);
  throw Error("CSV log: no column of kind time among " + std::to_string(columns.size()) + " columns");
}

CsvLog::CsvLog(const std::filesystem::path& path, std::span<const io::LogColumn> columns,
               std::optional<LogResume> resume)
    : m_columns(columns),
      m_stream(open_run_log(path, io::csv_header(columns).c_str(), time_column_of(columns), resume)) {}

void CsvLog::append(std::initializer_list<io::LogValue> values) {
  append(std::span<const io::LogValue>(values.begin(), values.size()));
}

void CsvLog::append(std::span<const io::LogValue> values) {
  if (is_open()) m_stream << io::csv_row(m_columns, values);
}

void CsvLog::flush() {
  if (is_open()) m_stream.flush();
}

}  // namespace freeboard::run
