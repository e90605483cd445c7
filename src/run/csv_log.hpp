// CsvLog: one CSV log of `freeboard run` (flow_steps.csv, tracer_budget.csv, bubbles.csv,
// bed_surface.csv, the probe logs), declared by its columns (io/column_table.hpp) and continued across a resume.
//
// The header and every row come from the one column list; the time a resumed run cuts the log back by
// (run/run_log.hpp) is read from its first column of kind `time`. A log that is not open (the model
// has no such output) takes no rows.
#pragma once

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <span>

#include "io/column_table.hpp"
#include "run/run_log.hpp"

namespace freeboard::run {

class CsvLog {
 public:
  CsvLog() = default;
  // Opens `path` afresh, or with `resume` cut back to the checkpoint's step (open_run_log).
  CsvLog(const std::filesystem::path& path, std::span<const io::LogColumn> columns, std::optional<LogResume> resume);

  bool is_open() const { return m_stream.is_open(); }
  void append(std::initializer_list<io::LogValue> values);
  void append(std::span<const io::LogValue> values);
  void flush();
  // The stream itself, for rows that a shared writer formats (analyse/bubble_log.hpp).
  std::ostream& stream() { return m_stream; }

 private:
  std::span<const io::LogColumn> m_columns;
  std::ofstream m_stream;
};

// The 0-based index of the first column of kind `time`; throws Error when there is none.
int time_column_of(std::span<const io::LogColumn> columns);

}  // namespace freeboard::run
