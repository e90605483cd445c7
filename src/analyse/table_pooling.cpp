// table_pooling: see table_pooling.hpp.
#include "analyse/table_pooling.hpp"

#include <cstdio>
#include <fstream>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace freeboard::analyse {

PooledRows select_pooled_rows(const std::vector<std::filesystem::path>& tables,
                              const std::vector<std::vector<PoolingRow>>& rows, double from_time,
                              const std::string& what) {
  FREEBOARD_CHECK(rows.size() == tables.size(), IoError,
                  what << " pooling: " << rows.size() << " readings for " << tables.size() << " tables");
  PooledRows pooled;
  for (std::size_t t = 0; t < tables.size(); ++t) {
    const std::filesystem::path& path = tables[t];
    std::ifstream file(path);
    FREEBOARD_CHECK(file.good(), CaseError, what << " '" << path.string() << "' cannot be read");
    std::string header;
    std::getline(file, header);
    if (t == 0) pooled.header = header;
    FREEBOARD_CHECK(header == pooled.header, IoError,
                    what << " '" << path.string() << "' has other columns than '" << tables[0].string() << "'");
    std::vector<std::string> lines;
    for (std::string line; std::getline(file, line);)
      if (!line.empty()) lines.push_back(line);
    FREEBOARD_CHECK(lines.size() == rows[t].size(), IoError,
                    what << " '" << path.string() << "': " << lines.size() << " lines for " << rows[t].size()
                         << " rows");
    for (std::size_t r = 0; r < lines.size(); ++r) {
      ++pooled.n_rows;
      if (!rows[t][r].is_window_complete) {
        ++pooled.n_incomplete;
      } else if (rows[t][r].eruption_time < from_time) {
        ++pooled.n_before;
      } else {
        pooled.kept.emplace_back(t, r);
        pooled.kept_lines.push_back(std::to_string(t) + "," + lines[r]);
      }
    }
  }
  return pooled;
}

void write_pooled_rows(const std::filesystem::path& path, const PooledRows& pooled) {
  io::write_text_atomically(path, [&](std::ostream& out) {
    out << "table," << pooled.header << "\n";
    for (const std::string& line : pooled.kept_lines) out << line << "\n";
  });
}

void print_selection_lines(const PooledRows& pooled, std::size_t n_tables, double from_time) {
  std::printf("tables=%zu\nrows=%zu\nincomplete_windows=%zu\nbefore_from_time=%zu\nfrom_time_s=%.6g\neruptions=%zu\n",
              n_tables, pooled.n_rows, pooled.n_incomplete, pooled.n_before, from_time, pooled.kept.size());
}

}  // namespace freeboard::analyse
