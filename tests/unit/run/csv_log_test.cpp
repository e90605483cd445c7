// The CSV logs of a run come from their column declarations with the bytes of the hand-formatted
// rows they replace: the formats below are those rows' printf formats, kept here as the reference.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

#include "analyse/bubble_log.hpp"
#include "core/error.hpp"
#include "io/column_table.hpp"
#include "run/log_writers.hpp"

using namespace freeboard;

namespace {

constexpr const char* flow_format =
    "%lld,%.17g,%d,%.6e,%.6e,%.6e,%.6e,%d,%.6e,%.6e,%.6e,%d,%ld,%ld,%.6e,%.6e,%.17g,%.17g,%.6e\n";
constexpr const char* flow_header =
    "step,time_s,outer_iterations,mass_residual,momentum_residual,final_mass_residual,courant_number,"
    "linear_iterations,dem_s,coupling_s,gas_s,tracer_sub_steps,tracer_rhs_evaluations,tracer_linear_iterations,"
    "tracer_courant_number,tracer_carrier_drift,tracer_smallest_mass_fraction,tracer_largest_mass_fraction,tracer_s\n";
constexpr const char* budget_format = "%.17g,%s,%.17g,%.17g,%.17g\n";
constexpr const char* budget_header = "time_s,tracer,in_domain_kg,injected_kg,outflow_kg\n";
constexpr const char* bubble_format = "%.17g,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n";
constexpr const char* bubble_header =
    "time_s,track,n_cells,area,equivalent_diameter_m,centroid_x_m,centroid_y_m,centroid_z_m,lowest_m,highest_m\n";
constexpr const char* surface_format = "%.17g,%zu,%.9g,%.9g,%.9g\n";
constexpr const char* surface_header = "time_s,n_bubbles,mean_height_m,lowest_m,highest_m\n";

template <class... Values>
std::string printed(const char* format, Values... values) {
  char line[1024];
  std::snprintf(line, sizeof(line), format, values...);
  return line;
}

// Awkward numbers: round-off tails, tiny and huge magnitudes, negative zero, infinity and NaN.
const double samples[] = {0.30000000000000004,
                          1.0 / 3.0,
                          -2.5e-300,
                          6.02214076e23,
                          -0.0,
                          123456.789,
                          std::numeric_limits<double>::infinity(),
                          std::nan(""),
                          4.9406564584124654e-324};

}  // namespace

TEST_CASE("flow_steps.csv and tracer_budget.csv rows have the bytes of the printf formats", "[unit][run]") {
  CHECK(io::csv_header(run::flow_step_columns) == flow_header);
  CHECK(io::csv_header(run::tracer_budget_columns) == budget_header);
  for (std::size_t k = 0; k < std::size(samples); ++k) {
    const double a = samples[k], b = samples[(k + 3) % std::size(samples)], c = samples[(k + 5) % std::size(samples)];
    const long long step = 1234567890123LL + k;
    const int iterations = int(k) * 7 - 3;
    const long evaluations = 98765L * long(k);
    const io::LogValue row[] = {double(step),
                                a,
                                double(iterations),
                                b,
                                c,
                                a,
                                b,
                                double(iterations + 1),
                                c,
                                a,
                                b,
                                double(iterations + 2),
                                double(evaluations),
                                double(evaluations + 1),
                                c,
                                a,
                                b,
                                c,
                                a};
    CHECK(io::csv_row(run::flow_step_columns, row) == printed(flow_format, step, a, iterations, b, c, a, b,
                                                              iterations + 1, c, a, b, iterations + 2, evaluations,
                                                              evaluations + 1, c, a, b, c, a));
    const io::LogValue budget[] = {a, std::string_view("pulse_2"), b, c, a};
    CHECK(io::csv_row(run::tracer_budget_columns, budget) == printed(budget_format, a, "pulse_2", b, c, a));
  }
}

TEST_CASE("bubbles.csv and bed_surface.csv rows have the bytes of the printf formats", "[unit][run]") {
  CHECK(io::csv_header(analyse::bubbles_log_columns) == bubble_header);
  CHECK(io::csv_header(analyse::bed_surface_log_columns) == surface_header);
  diagnostics::BubbleFrame frame;
  frame.time = 0.30000000000000004;
  for (int b = 0; b < 3; ++b) {
    diagnostics::Bubble bubble;
    bubble.n_cells = 17 + b;
    bubble.area = samples[b];
    bubble.equivalent_diameter = samples[b + 1];
    bubble.centroid = {samples[b + 2], samples[b + 3], samples[b + 4]};
    bubble.lowest = samples[b + 5];
    bubble.highest = samples[b + 6];
    frame.bubbles.push_back(bubble);
    frame.track_ids.push_back(-1 + 1000 * b);
  }
  frame.surface_heights = {0.0123456789012, 0.031, 0.1 / 3.0};
  std::ostringstream bubbles, surface;
  analyse::append_bubble_frame(bubbles, surface, frame);
  std::string expected;
  for (int b = 0; b < 3; ++b) {
    const diagnostics::Bubble& bubble = frame.bubbles[b];
    expected +=
        printed(bubble_format, frame.time, frame.track_ids[b], bubble.n_cells, bubble.area, bubble.equivalent_diameter,
                bubble.centroid[0], bubble.centroid[1], bubble.centroid[2], bubble.lowest, bubble.highest);
  }
  CHECK(bubbles.str() == expected);
  double mean = 0.0;
  for (const double height : frame.surface_heights) mean += height / 3.0;
  CHECK(surface.str() == printed(surface_format, frame.time, frame.bubbles.size(), mean, 0.0123456789012, 0.1 / 3.0));
}

TEST_CASE("a row that does not fit its declaration is refused", "[unit][run]") {
  const io::LogValue short_row[] = {1.0, std::string_view("jet")};
  CHECK_THROWS_AS(io::csv_row(run::tracer_budget_columns, short_row), Error);
  const io::LogValue number_for_text[] = {1.0, 2.0, 3.0, 4.0, 5.0};
  CHECK_THROWS_AS(io::csv_row(run::tracer_budget_columns, number_for_text), Error);
}
