// eruption_pooling: see eruption_pooling.hpp.
#include "app/eruption_pooling.hpp"

#include <cstdio>
#include <fstream>

#include "app/eruption_table.hpp"
#include "app/eruption_table_reader.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace freeboard::app {

namespace {

// The header and the row lines of a table as written (the rows in the order of its events).
struct TableLines {
  std::string header;
  std::vector<std::string> rows;
};

TableLines read_lines(const std::filesystem::path& path) {
  std::ifstream file(path);
  FREEBOARD_CHECK(file.good(), CaseError, "eruption table '" << path.string() << "' cannot be read");
  TableLines lines;
  std::getline(file, lines.header);
  for (std::string line; std::getline(file, line);)
    if (!line.empty()) lines.rows.push_back(line);
  return lines;
}

}  // namespace

int pool_eruptions(const EruptionPoolOptions& options) {
  FREEBOARD_CHECK(!options.tables.empty(), CaseError, "pool eruptions: no eruption table given; see freeboard --help");
  std::vector<diagnostics::EruptionEvent> kept;
  std::vector<std::string> kept_lines;
  std::string header;
  std::size_t n_rows = 0, n_incomplete = 0, n_before = 0;
  for (std::size_t t = 0; t < options.tables.size(); ++t) {
    const std::filesystem::path& path = options.tables[t];
    const std::vector<diagnostics::EruptionEvent> events = read_eruption_table(path);
    const TableLines lines = read_lines(path);
    FREEBOARD_CHECK(lines.rows.size() == events.size(), IoError,
                    "eruption table '" << path.string() << "': " << lines.rows.size() << " lines for " << events.size() << " rows");
    if (t == 0) header = lines.header;
    FREEBOARD_CHECK(lines.header == header, IoError,
                    "eruption table '" << path.string() << "' has other columns than '" << options.tables[0].string() << "'");
    for (std::size_t e = 0; e < events.size(); ++e) {
      ++n_rows;
      if (!events[e].is_window_complete) {
        ++n_incomplete;
      } else if (events[e].eruption_time < options.from_time) {
        ++n_before;
      } else {
        kept.push_back(events[e]);
        kept_lines.push_back(std::to_string(t) + "," + lines.rows[e]);
      }
    }
  }
  const std::size_t n_kept = kept.size();
  const EruptionReport report = eruption_report(std::move(kept), options.interstitial_minimum_fluidisation_velocity);
  std::filesystem::create_directories(options.output_directory);
  io::write_text_atomically(options.output_directory / "eruptions.csv", [&](std::ostream& out) {
    out << "table," << header << "\n";
    for (const std::string& line : kept_lines) out << line << "\n";
  });
  io::write_text_atomically(options.output_directory / "release_classes.csv",
                            [&](std::ostream& out) { io::write_csv(out, class_table(report)); });
  std::printf("tables=%zu\nrows=%zu\nincomplete_windows=%zu\nbefore_from_time=%zu\nfrom_time_s=%.6g\neruptions=%zu\n",
              options.tables.size(), n_rows, n_incomplete, n_before, options.from_time, n_kept);
  std::printf("interstitial_minimum_fluidisation_velocity_m_per_s=%.6g\n", options.interstitial_minimum_fluidisation_velocity);
  print_class_lines(report);
  std::printf("output=%s\n", options.output_directory.string().c_str());
  return 0;
}

}  // namespace freeboard::app
