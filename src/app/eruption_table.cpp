// eruption_table: see eruption_table.hpp.
#include "app/eruption_table.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

#include "io/atomic_file.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::app {

namespace {

using diagnostics::EruptionEvent;

// The numeric columns of the eruption table: name, unit and value, written the same to CSV and HDF5.
struct Column {
  const char* name;
  const char* unit;
  std::function<double(const EruptionEvent&, double regime)> value;
};

const std::vector<Column>& numeric_columns() {
  static const std::vector<Column> columns = {
      {"track", "1", [](const EruptionEvent& e, double) { return double(e.track_id); }},
      {"eruption_time_s", "s", [](const EruptionEvent& e, double) { return e.eruption_time; }},
      {"apex_x_m", "m", [](const EruptionEvent& e, double) { return e.apex_x; }},
      {"apex_height_m", "m", [](const EruptionEvent& e, double) { return e.apex_height; }},
      {"half_width_m", "m", [](const EruptionEvent& e, double) { return e.half_width; }},
      {"minimum_thickness_m", "m", [](const EruptionEvent& e, double) { return e.minimum_thickness; }},
      {"bubble_diameter_m", "m", [](const EruptionEvent& e, double) { return e.bubble_diameter; }},
      {"rise_velocity_m_per_s", "m/s", [](const EruptionEvent& e, double) { return e.rise_velocity; }},
      {"alpha", "1", [](const EruptionEvent&, double regime) { return regime; }},
      {"pre_window_s", "s", [](const EruptionEvent& e, double) { return e.pre_window; }},
      {"post_window_s", "s", [](const EruptionEvent& e, double) { return e.post_window; }},
      {"window_complete", "1", [](const EruptionEvent& e, double) { return e.is_window_complete ? 1.0 : 0.0; }},
      {"tracer_threshold", "1", [](const EruptionEvent& e, double) { return e.tracer_threshold; }},
      {"peak_release_time_s", "s", [](const EruptionEvent& e, double) { return e.peak_release_time; }},
      {"total_release", "kg/m^2", [](const EruptionEvent& e, double) { return e.features.total_release; }},
      {"R", "1", [](const EruptionEvent& e, double) { return e.features.centroid_index; }},
      {"F_c", "1", [](const EruptionEvent& e, double) { return e.features.central_fraction; }},
      {"F_m", "1", [](const EruptionEvent& e, double) { return e.features.middle_fraction; }},
      {"F_s", "1", [](const EruptionEvent& e, double) { return e.features.side_fraction; }},
      {"H", "1", [](const EruptionEvent& e, double) { return e.features.entropy; }},
      {"n_peaks", "1", [](const EruptionEvent& e, double) { return double(e.features.n_peaks()); }},
      {"A", "1", [](const EruptionEvent& e, double) { return e.features.asymmetry; }},
      {"F_pre", "1", [](const EruptionEvent& e, double) { return e.features.pre_eruption_fraction; }},
      {"apex_velocity_at_peak_release_m_per_s", "m/s",
       [](const EruptionEvent& e, double) { return e.features.apex_velocity_at_peak_release; }},
      {"pocket", "1", [](const EruptionEvent& e, double) { return e.features.has_pocket ? 1.0 : 0.0; }},
  };
  return columns;
}

std::string number(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

// The mean alpha of the eruptions of one class; NaN without them or without u_i.
double class_mean_regime(const EruptionReport& report, diagnostics::ReleaseClass release_class) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t e = 0; e < report.events.size(); ++e)
    if (report.events[e].release_class == release_class) {
      sum += report.regimes[e];
      ++n;
    }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

EruptionReport eruption_report(std::vector<diagnostics::EruptionEvent> events, double interstitial_minimum_fluidisation_velocity) {
  EruptionReport report;
  report.regimes = diagnostics::bubble_regimes(events, interstitial_minimum_fluidisation_velocity);
  report.frequencies = diagnostics::class_frequencies(events);
  report.events = std::move(events);
  return report;
}

void write_eruption_rows(std::ostream& out, const EruptionReport& report) {
  out << "eruption";
  for (const Column& column : numeric_columns()) out << ',' << column.name;
  out << ",cause,class,class_name\n";
  for (std::size_t e = 0; e < report.events.size(); ++e) {
    const EruptionEvent& event = report.events[e];
    out << e;
    for (const Column& column : numeric_columns()) out << ',' << number(column.value(event, report.regimes[e]));
    out << ',' << name(event.cause) << ',' << label(event.release_class) << ',' << name(event.release_class) << '\n';
  }
}

void write_class_rows(std::ostream& out, const EruptionReport& report) {
  out << "class,class_name,count,n,fraction,lower_95,upper_95,mean_alpha\n";
  for (const diagnostics::ClassFrequency& frequency : report.frequencies)
    out << label(frequency.release_class) << ',' << name(frequency.release_class) << ',' << frequency.count << ','
        << report.events.size() << ',' << number(frequency.fraction) << ',' << number(frequency.interval.lower) << ','
        << number(frequency.interval.upper) << ',' << number(class_mean_regime(report, frequency.release_class)) << '\n';
}

void write_eruption_files(const std::filesystem::path& directory, const EruptionReport& report, const io::RunProvenance& provenance) {
  io::write_text_atomically(directory / "eruptions.csv", [&](std::ostream& out) { write_eruption_rows(out, report); });
  io::write_text_atomically(directory / "release_classes.csv", [&](std::ostream& out) { write_class_rows(out, report); });
  io::write_hdf5_atomically(directory / "eruptions.h5", [&](const io::File& file) {
    io::write_run_provenance(file, provenance);
    const io::Group group = file.root().create_group("eruptions");
    const std::size_t n = report.events.size();
    io::write_int64_attribute(group, "n_eruptions", std::int64_t(n));
    const io::Annotation per_eruption_text{.unit = "1", .location = "eruption"};
    for (const Column& column : numeric_columns()) {
      std::vector<double> values;
      for (std::size_t e = 0; e < n; ++e) values.push_back(column.value(report.events[e], report.regimes[e]));
      io::write_dataset(group, column.name, values, {.unit = column.unit, .location = "eruption"});
    }
    std::vector<std::string> causes, labels;
    for (const EruptionEvent& event : report.events) {
      causes.emplace_back(name(event.cause));
      labels.emplace_back(label(event.release_class));
    }
    io::write_dataset(group, "cause", causes, per_eruption_text);
    io::write_dataset(group, "class", labels, per_eruption_text);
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
      io::write_shaped_dataset(group, dataset, values, shape, {.unit = is_release ? "kg/m^2" : "1", .location = "eruption_column"});
    }
    const io::Group classes = group.create_group("classes");
    std::vector<std::string> class_labels;
    std::vector<std::int64_t> counts;
    std::vector<double> fractions, lowers, uppers;
    for (const diagnostics::ClassFrequency& frequency : report.frequencies) {
      class_labels.emplace_back(label(frequency.release_class));
      counts.push_back(frequency.count);
      fractions.push_back(frequency.fraction);
      lowers.push_back(frequency.interval.lower);
      uppers.push_back(frequency.interval.upper);
    }
    const io::Annotation per_class{.unit = "1", .location = "class"};
    io::write_dataset(classes, "label", class_labels, per_class);
    io::write_dataset(classes, "count", counts, per_class);
    io::write_dataset(classes, "fraction", fractions, per_class);
    io::write_dataset(classes, "lower_95", lowers, per_class);
    io::write_dataset(classes, "upper_95", uppers, per_class);
  });
}

}  // namespace freeboard::app
