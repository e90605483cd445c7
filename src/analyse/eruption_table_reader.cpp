// eruption_table_reader: see eruption_table_reader.hpp.
#include "analyse/eruption_table_reader.hpp"

#include <algorithm>
#include <fstream>

#include "core/error.hpp"
#include "diagnostics/release_class.hpp"
#include "io/column_table.hpp"

namespace freeboard::analyse {

std::vector<diagnostics::EruptionEvent> read_eruption_table(const std::filesystem::path& path) {
  std::ifstream file(path);
  FREEBOARD_CHECK(file.good(), CaseError, "eruption table '" << path.string() << "' cannot be read");
  const std::string source = "eruption table '" + path.string() + "'";
  const io::ColumnTable table = io::read_csv(file, source);
  using Member = double diagnostics::EruptionEvent::*;
  const std::pair<const char*, Member> numbers[] = {{"eruption_time_s", &diagnostics::EruptionEvent::eruption_time},
                                                    {"apex_x_m", &diagnostics::EruptionEvent::apex_x},
                                                    {"apex_height_m", &diagnostics::EruptionEvent::apex_height},
                                                    {"half_width_m", &diagnostics::EruptionEvent::half_width},
                                                    {"minimum_thickness_m",
                                                     &diagnostics::EruptionEvent::minimum_thickness},
                                                    {"bubble_diameter_m", &diagnostics::EruptionEvent::bubble_diameter},
                                                    {"rise_velocity_m_per_s",
                                                     &diagnostics::EruptionEvent::rise_velocity},
                                                    {"pre_window_s", &diagnostics::EruptionEvent::pre_window},
                                                    {"post_window_s", &diagnostics::EruptionEvent::post_window}};
  std::vector<diagnostics::EruptionEvent> events(table.n_rows());
  for (const auto& [name, member] : numbers) {
    const io::TableColumn& column = io::find_column(table, name, source);
    FREEBOARD_CHECK(column.kind != io::ColumnKind::text, IoError, source << ": column '" << name << "' is not numeric");
    for (std::size_t e = 0; e < events.size(); ++e) events[e].*member = column.values[e];
  }
  const io::TableColumn& track = io::find_column(table, "track", source);
  const io::TableColumn& track_frames = io::find_column(table, "track_frames", source);
  const io::TableColumn& complete = io::find_column(table, "window_complete", source);
  const io::TableColumn& cause = io::find_column(table, "cause", source);
  const io::TableColumn& release_class = io::find_column(table, "class", source);
  FREEBOARD_CHECK(track.kind != io::ColumnKind::text && track_frames.kind != io::ColumnKind::text &&
                      complete.kind != io::ColumnKind::text,
                  IoError, source << ": columns 'track', 'track_frames' and 'window_complete' must be numeric");
  for (std::size_t e = 0; e < events.size(); ++e) {
    events[e].track_id = int(track.values[e]);
    events[e].track_frames = int(track_frames.values[e]);
    events[e].is_window_complete = complete.values[e] != 0.0;
    const std::string label = release_class.kind == io::ColumnKind::text ? release_class.texts[e] : std::string();
    const auto labelled =
        std::find(diagnostics::release_class_labels.begin(), diagnostics::release_class_labels.end(), label);
    FREEBOARD_CHECK(labelled != diagnostics::release_class_labels.end(), IoError,
                    source << ", eruption " << e << ": class '" << label << "' is not one of P1-P5, "
                           << "unclassified-intermediate or no-release");
    events[e].release_class =
        static_cast<diagnostics::ReleaseClass>(labelled - diagnostics::release_class_labels.begin());
    const std::string text = cause.kind == io::ColumnKind::text ? cause.texts[e] : std::string();
    const auto known =
        std::find(diagnostics::eruption_cause_names.begin(), diagnostics::eruption_cause_names.end(), text);
    FREEBOARD_CHECK(known != diagnostics::eruption_cause_names.end(), IoError,
                    source << ", eruption " << e << ": cause '" << text << "' is not connected or thin-dome");
    events[e].cause = static_cast<diagnostics::EruptionCause>(known - diagnostics::eruption_cause_names.begin());
  }
  return events;
}

}  // namespace freeboard::analyse
