// eruption_table: see eruption_table.hpp.
#include "analyse/eruption_table.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

#include "io/atomic_file.hpp"
#include "io/column_table.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::analyse {

namespace {

using diagnostics::EruptionEvent;

using io::ColumnKind;

// The numeric columns of the eruption table: name, unit, kind and value (io/column_table.hpp writes
// them the same to CSV and HDF5).
struct Column {
  const char* name;
  const char* unit;
  ColumnKind kind;
  std::function<double(const EruptionEvent&, double regime)> value;
};

const std::vector<Column>& numeric_columns() {
  static const std::vector<Column> columns = {
      {"track", "1", ColumnKind::integer, [](const EruptionEvent& e, double) { return double(e.track_id); }},
      {"eruption_time_s", "s", ColumnKind::time, [](const EruptionEvent& e, double) { return e.eruption_time; }},
      {"apex_x_m", "m", ColumnKind::real, [](const EruptionEvent& e, double) { return e.apex_x; }},
      {"apex_height_m", "m", ColumnKind::real, [](const EruptionEvent& e, double) { return e.apex_height; }},
      {"half_width_m", "m", ColumnKind::real, [](const EruptionEvent& e, double) { return e.half_width; }},
      {"minimum_thickness_m", "m", ColumnKind::real,
       [](const EruptionEvent& e, double) { return e.minimum_thickness; }},
      {"bubble_diameter_m", "m", ColumnKind::real, [](const EruptionEvent& e, double) { return e.bubble_diameter; }},
      {"rise_velocity_m_per_s", "m/s", ColumnKind::real,
       [](const EruptionEvent& e, double) { return e.rise_velocity; }},
      {"track_frames", "1", ColumnKind::integer, [](const EruptionEvent& e, double) { return double(e.track_frames); }},
      {"alpha", "1", ColumnKind::real, [](const EruptionEvent&, double regime) { return regime; }},
      {"pre_window_s", "s", ColumnKind::real, [](const EruptionEvent& e, double) { return e.pre_window; }},
      {"post_window_s", "s", ColumnKind::real, [](const EruptionEvent& e, double) { return e.post_window; }},
      {"window_complete", "1", ColumnKind::integer,
       [](const EruptionEvent& e, double) { return e.is_window_complete ? 1.0 : 0.0; }},
      {"tracer_threshold", "1", ColumnKind::real, [](const EruptionEvent& e, double) { return e.tracer_threshold; }},
      {"peak_release_time_s", "s", ColumnKind::time,
       [](const EruptionEvent& e, double) { return e.peak_release_time; }},
      {"total_release", "kg/m^2", ColumnKind::real,
       [](const EruptionEvent& e, double) { return e.features.total_release; }},
      {"R", "1", ColumnKind::real, [](const EruptionEvent& e, double) { return e.features.centroid_index; }},
      {"F_c", "1", ColumnKind::real, [](const EruptionEvent& e, double) { return e.features.central_fraction; }},
      {"F_m", "1", ColumnKind::real, [](const EruptionEvent& e, double) { return e.features.middle_fraction; }},
      {"F_s", "1", ColumnKind::real, [](const EruptionEvent& e, double) { return e.features.side_fraction; }},
      {"H", "1", ColumnKind::real, [](const EruptionEvent& e, double) { return e.features.entropy; }},
      {"n_peaks", "1", ColumnKind::integer,
       [](const EruptionEvent& e, double) { return double(e.features.n_peaks()); }},
      {"A", "1", ColumnKind::real, [](const EruptionEvent& e, double) { return e.features.asymmetry; }},
      {"F_pre", "1", ColumnKind::real, [](const EruptionEvent& e, double) { return e.features.pre_eruption_fraction; }},
      {"apex_velocity_at_peak_release_m_per_s", "m/s", ColumnKind::real,
       [](const EruptionEvent& e, double) { return e.features.apex_velocity_at_peak_release; }},
      {"pocket", "1", ColumnKind::integer,
       [](const EruptionEvent& e, double) { return e.features.has_pocket ? 1.0 : 0.0; }},
  };
  return columns;
}

// The mean alpha of the eruptions of one class that have one; NaN without them.
double class_mean_regime(const EruptionReport& report, diagnostics::ReleaseClass release_class) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t e = 0; e < report.events.size(); ++e)
    if (report.events[e].release_class == release_class && std::isfinite(report.regimes[e])) {
      sum += report.regimes[e];
      ++n;
    }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

EruptionReport eruption_report(std::vector<diagnostics::EruptionEvent> events,
                               double interstitial_minimum_fluidisation_velocity) {
  EruptionReport report;
  report.regimes = diagnostics::bubble_regimes(events, interstitial_minimum_fluidisation_velocity);
  report.frequencies = diagnostics::class_frequencies(events);
  report.events = std::move(events);
  return report;
}

io::ColumnTable eruption_table(const EruptionReport& report) {
  io::ColumnTable table;
  io::TableColumn index{"eruption", "1", ColumnKind::integer, {}, {}};
  for (std::size_t e = 0; e < report.events.size(); ++e) index.values.push_back(double(e));
  table.columns.push_back(std::move(index));
  for (const Column& column : numeric_columns()) {
    io::TableColumn values{column.name, column.unit, column.kind, {}, {}};
    for (std::size_t e = 0; e < report.events.size(); ++e)
      values.values.push_back(column.value(report.events[e], report.regimes[e]));
    table.columns.push_back(std::move(values));
  }
  io::TableColumn cause{"cause", "1", ColumnKind::text, {}, {}},
      apex_source{"apex_velocity_source", "1", ColumnKind::text, {}, {}},
      label_column{"class", "1", ColumnKind::text, {}, {}}, name_column{"class_name", "1", ColumnKind::text, {}, {}};
  for (const EruptionEvent& event : report.events) {
    cause.texts.emplace_back(name(event.cause));
    apex_source.texts.emplace_back(name(event.apex_velocity_source));
    label_column.texts.emplace_back(label(event.release_class));
    name_column.texts.emplace_back(name(event.release_class));
  }
  for (io::TableColumn* column : {&cause, &apex_source, &label_column, &name_column})
    table.columns.push_back(std::move(*column));
  return table;
}

io::ColumnTable class_table(const EruptionReport& report) {
  io::ColumnTable table;
  table.columns = {{"class", "1", ColumnKind::text, {}, {}},    {"class_name", "1", ColumnKind::text, {}, {}},
                   {"count", "1", ColumnKind::integer, {}, {}}, {"n", "1", ColumnKind::integer, {}, {}},
                   {"fraction", "1", ColumnKind::real, {}, {}}, {"lower_95", "1", ColumnKind::real, {}, {}},
                   {"upper_95", "1", ColumnKind::real, {}, {}}, {"mean_alpha", "1", ColumnKind::real, {}, {}}};
  for (const diagnostics::ClassFrequency& frequency : report.frequencies) {
    table.columns[0].texts.emplace_back(label(frequency.release_class));
    table.columns[1].texts.emplace_back(name(frequency.release_class));
    const double numbers[] = {double(frequency.count),  double(report.events.size()),
                              frequency.fraction,       frequency.interval.lower,
                              frequency.interval.upper, class_mean_regime(report, frequency.release_class)};
    for (std::size_t c = 0; c < 6; ++c) table.columns[2 + c].values.push_back(numbers[c]);
  }
  return table;
}

void print_class_lines(const EruptionReport& report) {
  for (const diagnostics::ClassFrequency& frequency : report.frequencies) {
    const std::string key = "class_" + std::string(label(frequency.release_class));
    std::printf("%s=%d\n%s_fraction=%.6g\n%s_lower_95=%.6g\n%s_upper_95=%.6g\n", key.c_str(), frequency.count,
                key.c_str(), frequency.fraction, key.c_str(), frequency.interval.lower, key.c_str(),
                frequency.interval.upper);
  }
  double regime_sum = 0.0;
  std::size_t n_regimes = 0;
  for (const double regime : report.regimes)
    if (std::isfinite(regime)) {
      regime_sum += regime;
      ++n_regimes;
    }
  std::printf("eruptions_with_alpha=%zu\nmean_alpha=%.6g\n", n_regimes,
              n_regimes == 0 ? std::nan("") : regime_sum / double(n_regimes));
}

void write_eruption_files(const std::filesystem::path& directory, const EruptionReport& report,
                          const io::RunProvenance& provenance) {
  const io::ColumnTable eruptions = eruption_table(report), classes = class_table(report);
  io::write_text_atomically(directory / "eruptions.csv", [&](std::ostream& out) { io::write_csv(out, eruptions); });
  io::write_text_atomically(directory / "release_classes.csv", [&](std::ostream& out) { io::write_csv(out, classes); });
  io::write_hdf5_atomically(directory / "eruptions.h5", [&](const io::File& file) {
    io::write_run_provenance(file, provenance);
    io::write_table_group(file.root(), "eruptions", eruptions, "eruption");
    const io::Group group = file.root().open_group("eruptions");
    const std::size_t n = report.events.size();
    io::write_int64_attribute(group, "n_eruptions", std::int64_t(n));
    // The profiles, one row per eruption over the gas columns (every profile has one segment per column).
    const std::size_t n_columns = n > 0 ? report.events.front().profile.segments.size() : 0;
    const std::array<std::size_t, 2> shape = {n, n_columns};
    const std::array<std::pair<const char*, double diagnostics::ReleaseSegment::*>, 4> parts = {
        {{"xi_low", &diagnostics::ReleaseSegment::xi_low},
         {"xi_high", &diagnostics::ReleaseSegment::xi_high},
         {"q_before", &diagnostics::ReleaseSegment::before},
         {"q_after", &diagnostics::ReleaseSegment::after}}};
    for (const auto& [dataset, member] : parts) {
      std::vector<double> values;
      for (const EruptionEvent& event : report.events)
        for (const diagnostics::ReleaseSegment& segment : event.profile.segments) values.push_back(segment.*member);
      const bool is_release = dataset[0] == 'q';
      io::write_shaped_dataset(group, dataset, values, shape,
                               {.unit = is_release ? "kg/m^2" : "1", .location = "eruption_column"});
    }
    io::write_table_group(group, "classes", classes, "class");
  });
}

}  // namespace freeboard::analyse
