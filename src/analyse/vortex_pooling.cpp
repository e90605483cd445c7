// vortex_pooling: see vortex_pooling.hpp.
#include "analyse/vortex_pooling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/column_table.hpp"

namespace freeboard::analyse {

namespace {

// The columns the signature statistics need, of one table.
struct VortexTableRows {
  std::vector<PoolingRow> selection;
  std::vector<bool> has_pair;
  std::vector<double> delay;  // [s], NaN without a pair
  std::vector<std::string> status;
};

VortexTableRows read_vortex_table(const std::filesystem::path& path) {
  std::ifstream file(path);
  FREEBOARD_CHECK(file.good(), CaseError, "eruption-vortex table '" << path.string() << "' cannot be read");
  const std::string source = "eruption-vortex table '" + path.string() + "'";
  const io::ColumnTable table = io::read_csv(file, source);
  const auto numbers = [&](const char* name) -> const io::TableColumn& {
    const io::TableColumn& column = io::find_column(table, name, source);
    FREEBOARD_CHECK(column.kind != io::ColumnKind::text, IoError, source << ": column '" << name << "' is not numeric");
    return column;
  };
  const io::TableColumn& time = numbers("eruption_time_s");
  const io::TableColumn& complete = numbers("window_complete");
  const io::TableColumn& pair = numbers("toroidal_pair");
  const io::TableColumn& delay = numbers("delay_s");
  const io::TableColumn& status = io::find_column(table, "status", source);
  FREEBOARD_CHECK(status.kind == io::ColumnKind::text, IoError, source << ": column 'status' is not text");
  VortexTableRows rows;
  for (std::size_t r = 0; r < table.n_rows(); ++r) {
    const auto& names = diagnostics::signature_status_names;
    FREEBOARD_CHECK(std::find(names.begin(), names.end(), status.texts[r]) != names.end(), IoError,
                    source << ", row " << r << ": status '" << status.texts[r] << "' is none of the matcher's");
    rows.selection.push_back({complete.values[r] != 0.0, time.values[r]});
    rows.has_pair.push_back(pair.values[r] != 0.0);
    rows.delay.push_back(delay.values[r]);
    rows.status.push_back(status.texts[r]);
  }
  return rows;
}

}  // namespace

VortexPool pool_vortex_tables(const VortexPoolOptions& options) {
  FREEBOARD_CHECK(!options.tables.empty(), CaseError,
                  "pool vortices: no eruption-vortex table given; see freeboard --help");
  std::vector<VortexTableRows> tables;
  std::vector<std::vector<PoolingRow>> selection;
  for (const std::filesystem::path& path : options.tables) {
    tables.push_back(read_vortex_table(path));
    selection.push_back(tables.back().selection);
  }
  VortexPool pool;
  pool.rows = select_pooled_rows(options.tables, selection, options.from_time, "eruption-vortex table");
  int n_with_pair = 0;
  double delay_sum = 0.0;
  const auto& names = diagnostics::signature_status_names;
  pool.status_counts.assign(names.size(), 0);
  for (const auto& [table, row] : pool.rows.kept) {
    const VortexTableRows& rows = tables[table];
    if (rows.has_pair[row]) {
      ++n_with_pair;
      delay_sum += rows.delay[row];
    }
    ++pool.status_counts[std::size_t(std::find(names.begin(), names.end(), rows.status[row]) - names.begin())];
  }
  pool.frequency = diagnostics::signature_frequency(n_with_pair, int(pool.rows.kept.size()));
  pool.mean_delay = n_with_pair > 0 ? delay_sum / n_with_pair : NAN;
  std::filesystem::create_directories(options.output_directory);
  write_pooled_rows(options.output_directory / "eruption_vortices.csv", pool.rows);
  return pool;
}

int pool_vortices(const VortexPoolOptions& options) {
  const VortexPool pool = pool_vortex_tables(options);
  print_selection_lines(pool.rows, options.tables.size(), options.from_time);
  std::printf(
      "eruptions_with_toroidal_pair=%d\ntoroidal_pair_fraction=%.6g\ntoroidal_pair_lower_95=%.6g\n"
      "toroidal_pair_upper_95=%.6g\nmean_delay_s=%.6g\n",
      pool.frequency.n_with_signature, pool.frequency.fraction, pool.frequency.interval.lower,
      pool.frequency.interval.upper, pool.mean_delay);
  for (std::size_t s = 0; s < pool.status_counts.size(); ++s)
    std::printf("status_%s=%zu\n", std::string(diagnostics::signature_status_names[s]).c_str(), pool.status_counts[s]);
  std::printf("output=%s\n", options.output_directory.string().c_str());
  return 0;
}

}  // namespace freeboard::analyse
