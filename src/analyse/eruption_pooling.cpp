// eruption_pooling: see eruption_pooling.hpp.
#include "analyse/eruption_pooling.hpp"

#include <cstdio>

#include "analyse/eruption_table.hpp"
#include "analyse/eruption_table_reader.hpp"
#include "analyse/table_pooling.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace freeboard::analyse {

int pool_eruptions(const EruptionPoolOptions& options) {
  FREEBOARD_CHECK(!options.tables.empty(), CaseError, "pool eruptions: no eruption table given; see freeboard --help");
  std::vector<std::vector<diagnostics::EruptionEvent>> events;
  std::vector<std::vector<PoolingRow>> rows;
  for (const std::filesystem::path& path : options.tables) {
    events.push_back(read_eruption_table(path));
    rows.emplace_back();
    for (const diagnostics::EruptionEvent& event : events.back())
      rows.back().push_back({event.is_window_complete, event.eruption_time});
  }
  const PooledRows pooled = select_pooled_rows(options.tables, rows, options.from_time, "eruption table");
  std::vector<diagnostics::EruptionEvent> kept;
  for (const auto& [table, row] : pooled.kept) kept.push_back(events[table][row]);
  const EruptionReport report = eruption_report(std::move(kept), options.interstitial_minimum_fluidisation_velocity);
  std::filesystem::create_directories(options.output_directory);
  write_pooled_rows(options.output_directory / "eruptions.csv", pooled);
  io::write_text_atomically(options.output_directory / "release_classes.csv",
                            [&](std::ostream& out) { io::write_csv(out, class_table(report)); });
  print_selection_lines(pooled, options.tables.size(), options.from_time);
  std::printf("interstitial_minimum_fluidisation_velocity_m_per_s=%.6g\n",
              options.interstitial_minimum_fluidisation_velocity);
  print_class_lines(report);
  std::printf("output=%s\n", options.output_directory.string().c_str());
  return 0;
}

}  // namespace freeboard::analyse
