// Eruptions on synthetic frames: a bubble of known shape under a surface of known shape. The dome's
// apex, half-width and thickness; the eruption time and its cause; the apex velocity (lifting before
// t_e, collapsing after); the sampling-line flux; the pocket test; and the release profile of a known
// tracer flux recovered by the frame-fed analysis, classified as the side lobes on a collapsing dome.
//
// The void fraction is built so that linear interpolation between cell centres finds the surface and
// the roof exactly: eps = 0.9 + k (y - y_s(x)) about the surface (where the analysis puts y_s, at
// solids fraction 0.1) and eps = 0.8 + k min(y - y_b(x), y_r(x) - y) in the bubble of roof y_r and
// floor y_b, with k = 0.1/dy, clamped to [0.4, 1].
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

#include "diagnostics/bubbles.hpp"
#include "diagnostics/connected_regions.hpp"
#include "diagnostics/dome.hpp"
#include "diagnostics/eruption_analysis.hpp"
#include "diagnostics/sampling_line_flux.hpp"
#include "diagnostics/tracer_pocket.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using namespace freeboard::diagnostics;
using freeboard::testing::approx;

namespace {

// 40 x 60 cells of 3 mm.
const StaggeredGrid grid = StaggeredGrid::box({40, 60, 1}, {{0.12, 0.18, 0.0096}});
const double dx = 0.003, dy = 0.003, slope = 0.1 / dy;
constexpr double gas_density = 1.2, gas_velocity = 0.5;   // [kg/m^3], [m/s] everywhere

// The surface y_s = 0.12 + 5 mm exp(-(x - x_b)^2 / (2 (20 mm)^2)) + lift, its apex on column 20.
const double apex_x = 0.0615;
double surface_height(double x, double lift) { return 0.12 + 0.005 * std::exp(-(x - apex_x) * (x - apex_x) / (2 * 0.02 * 0.02)) + lift; }

struct Disc {
  double x, y, radius;
};

CellField void_fraction_of(double lift, const std::optional<Disc>& bubble) {
  CellField eps(grid, 1.0);
  for_each_interior(eps.layout, [&](const Index3& cell) {
    const Vec3 c = grid.cell_centre(cell);
    double value = 0.9 + slope * (c[1] - surface_height(c[0], lift));
    if (bubble && std::abs(c[0] - bubble->x) < bubble->radius) {
      const double half_chord = std::sqrt(bubble->radius * bubble->radius - (c[0] - bubble->x) * (c[0] - bubble->x));
      value = std::max(value, 0.8 + slope * std::min(c[1] - (bubble->y - half_chord), bubble->y + half_chord - c[1]));
    }
    eps(cell) = std::clamp(value, 0.4, 1.0);
  });
  return eps;
}

// The analytic roof of a disc at a column centre [m].
double roof_height(const Disc& bubble, double x) { return bubble.y + std::sqrt(bubble.radius * bubble.radius - (x - bubble.x) * (x - bubble.x)); }

flow::FlowState gas_of(double time, const CellField& eps) {
  flow::FlowState gas(grid, 101325.0, gas_density);
  gas.time = time;
  gas.void_fraction = eps;
  for (double& v : gas.velocity[Axis::y].values) v = gas_velocity;
  return gas;
}

// The scenario: frames every 10 ms; a 30 mm bubble rising 8 mm per frame under a surface lifting 1 mm
// per frame; its dome is 30, 23, 16, 9 mm thick at frames 0-3, and at frame 4 (t_e = 40 ms) its roof
// has broken 5 mm through the surface. From frame 5 on the bubble is gone and the surface falls at
// `collapse_velocity`. A tracer of mass fraction c_pre at frames 2 and 3 and c_post at frame 6 lies
// above the surface (from half a cell above it) in the columns 4-6 cells either side of the apex column
// (|xi| in [0.8, 1.2] for w = 15 mm); the bubble holds c = 1; a 4 x 4-cell blob of c = 0.5 sits 20-30 mm
// above the apex in frames `pocket_first` to `pocket_last`.
struct Scenario {
  double c_pre = 0.05, c_post = 0.1;
  double collapse_velocity = -0.2;   // [m/s]
  int pocket_first = 6, pocket_last = 7;
  bool breaks_through = true;        // frame 4: the roof above the surface (else 9 - 7 = 2 mm thick)
};

constexpr double frame_interval = 0.01, lift_velocity = 0.1, rise_per_frame = 0.008;
const Disc first_bubble{0.06, 0.0799691, 0.015};

double lift_at(int frame, const Scenario& scenario) {
  const double time = frame * frame_interval;
  return frame <= 4 ? lift_velocity * time : lift_velocity * 0.04 + scenario.collapse_velocity * (time - 0.04);
}

std::optional<Disc> bubble_at(int frame, const Scenario& scenario) {
  if (frame > 4) return std::nullopt;
  Disc disc = first_bubble;
  disc.y += rise_per_frame * frame;
  if (frame == 4 && scenario.breaks_through) disc.y += 0.014 - rise_per_frame;
  return disc;
}

bool is_lobe_column(int i) { return std::abs(i - 20) >= 4 && std::abs(i - 20) <= 6; }

double tracer_above_surface(int frame, const Scenario& scenario) {
  return frame == 2 || frame == 3 ? scenario.c_pre : frame == 6 ? scenario.c_post : 0.0;
}

void feed(EruptionAnalysis& analysis, int frame, const Scenario& scenario) {
  const double lift = lift_at(frame, scenario);
  const std::optional<Disc> bubble = bubble_at(frame, scenario);
  const CellField eps = void_fraction_of(lift, bubble);
  CellField tracer(grid, 0.0);
  for_each_interior(tracer.layout, [&](const Index3& cell) {
    const Vec3 c = grid.cell_centre(cell);
    // The bubble holds tracer while it is closed (frames 0-3); broken through, it would release it at once.
    if (bubble && frame < 4 && std::hypot(c[0] - bubble->x, c[1] - bubble->y) < bubble->radius) tracer(cell) = 1.0;
    if (is_lobe_column(cell[0]) && c[1] > surface_height(c[0], lift) + 0.5 * dy) tracer(cell) = tracer_above_surface(frame, scenario);
    if (frame >= scenario.pocket_first && frame <= scenario.pocket_last && cell[0] >= 18 && cell[0] <= 21 && cell[1] >= 50 && cell[1] <= 53)
      tracer(cell) = 0.5;
  });
  analysis.add_frame(grid, gas_of(frame * frame_interval, eps), tracer);
}

std::vector<EruptionEvent> run(const Scenario& scenario, double particle_diameter = 1.2e-3, int n_frames = 21) {
  EruptionAnalysis analysis(EruptionSettings{}, particle_diameter);
  for (int frame = 0; frame < n_frames; ++frame) feed(analysis, frame, scenario);
  analysis.finish();
  return analysis.events();
}

}  // namespace

TEST_CASE("eruptions: the dome over a disc-shaped bubble: apex, half-width and thickness", "[unit][diagnostics]") {
  const Disc bubble{0.06, 0.09, 0.015};
  const CellField eps = void_fraction_of(0.0, bubble);
  const std::vector<double> surface = bed_surface_heights(grid, eps, 0.9);
  // The surface ramp is linear over the two centres around y_s: exact to round-off.
  for (int i = 0; i < 40; ++i) CHECK(surface[std::size_t(i)] == approx(surface_height(grid.cell_centre({i, 0, 0})[0], 0.0), 1e-12, 0.0));
  std::vector<CellRegion> regions = connected_regions(grid, eps, 0.8);
  std::erase_if(regions, [](const CellRegion& region) { return region.reaches_top; });
  REQUIRE(regions.size() == 1);
  const Dome dome = measure_dome(grid, eps, 0.8, regions[0].cells, surface);
  // The bubble covers the columns whose centres lie inside the disc: |x - 60 mm| < 15 mm, i = 15..24.
  CHECK(dome.first_column == 15);
  CHECK(dome.last_column == 24);
  // The apex sits on the bump's column (20); x_0 is that column's centre.
  CHECK(dome.apex_column == 20);
  CHECK(dome.apex_x == approx(apex_x, 1e-12, 0.0));
  CHECK(dome.apex_height == approx(0.125, 1e-12, 0.0));
  // The widest row (1.5 mm off the centre) holds 10 whole cells: w = 15 mm, the radius, within the
  // half-cell that counting whole cells allows.
  CHECK(dome.half_width == approx(0.015, 0.5 * dx, 0.0));
  // Where the chord is at least a cell high, the roof ramp is linear over the centres around y_r: delta exact.
  for (int i = 16; i <= 23; ++i) {
    const double x = grid.cell_centre({i, 0, 0})[0];
    CHECK(dome.thickness[std::size_t(i - 15)] == approx(surface_height(x, 0.0) - roof_height(bubble, x), 1e-12, 0.0));
  }
  // delta is smallest next to the centre: column 19 (x = 58.5 mm), 20.0 mm.
  const double x19 = grid.cell_centre({19, 0, 0})[0];
  CHECK(dome.minimum_thickness == approx(surface_height(x19, 0.0) - roof_height(bubble, x19), 1e-12, 0.0));
}

TEST_CASE("eruptions: the sampling-line flux counts upward flux relative to the moving surface", "[unit][diagnostics]") {
  const CellField eps = void_fraction_of(0.0, std::nullopt);
  const std::vector<double> surface = bed_surface_heights(grid, eps, 0.9);
  CellField tracer(grid, 0.2);
  flow::FlowState gas = gas_of(0.0, eps);
  std::vector<double> still(40, 0.0), rising(40, 0.3);
  // Two cells above the surface eps = 1: f = c rho v = 0.2 x 1.2 x 0.5, and 0.2 x 1.2 x (0.5 - 0.3) under a
  // surface rising at 0.3 m/s; uniform fields, so round-off only.
  CHECK(upward_tracer_flux(grid, gas, tracer, surface, still, 2)[7] == approx(0.12, 1e-14, 0.0));
  CHECK(upward_tracer_flux(grid, gas, tracer, surface, rising, 2)[7] == approx(0.048, 1e-14, 0.0));
  for (double& v : gas.velocity[Axis::y].values) v = -0.5;
  CHECK(upward_tracer_flux(grid, gas, tracer, surface, still, 2)[7] == 0.0);
}

TEST_CASE("eruptions: the pocket test wants a compact blob over the apex, high enough", "[unit][diagnostics]") {
  const PocketFrame dome{0.06, 0.12, 0.015};
  auto blob = [](int i0, int i1, int j0, int j1) {
    CellField tracer(grid, 0.0);
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) tracer({i, j, 0}) = 0.5;
    return tracer;
  };
  const EruptionSettings settings;
  // 4 x 4 cells centred on x = 60 mm, y = 144 mm (24 mm above the apex, over 0.5 w = 7.5 mm).
  CHECK(has_tracer_pocket(grid, blob(18, 21, 46, 49), 0.2, dome, settings));
  CHECK_FALSE(has_tracer_pocket(grid, blob(18, 21, 46, 49), 0.6, dome, settings));   // below c_th
  CHECK_FALSE(has_tracer_pocket(grid, blob(19, 20, 44, 51), 0.2, dome, settings));   // aspect 4
  CHECK_FALSE(has_tracer_pocket(grid, blob(20, 23, 46, 49), 0.2, dome, settings));   // xi = 0.4
  CHECK_FALSE(has_tracer_pocket(grid, blob(18, 21, 41, 42), 0.2, dome, settings));   // aspect 0.5, 6 mm up
  CHECK(has_tracer_pocket(grid, blob(18, 21, 42, 43), 0.2, dome, settings));         // aspect 0.5, 9 mm up
}

TEST_CASE("eruptions: a bubble breaking through the surface erupts when it connects, with its last closed dome",
          "[unit][diagnostics]") {
  const std::vector<EruptionEvent> events = run(Scenario{});
  REQUIRE(events.size() == 1);
  const EruptionEvent& event = events[0];
  CHECK(event.cause == EruptionCause::connected);
  CHECK(event.eruption_time == approx(0.04, 1e-15, 0.0));   // frame 4, the frame time itself
  // The dome of frame 3: apex on column 20 at 125 mm + 3 mm of lift, exact surface.
  CHECK(event.apex_x == approx(apex_x, 1e-12, 0.0));
  CHECK(event.apex_height == approx(0.128, 1e-12, 0.0));
  CHECK(event.half_width == approx(0.015, 1e-12, 0.0));   // 10 cells whatever the disc's height (see the dome test)
  const Disc frame3 = *bubble_at(3, Scenario{});
  const double x19 = grid.cell_centre({19, 0, 0})[0];
  CHECK(event.minimum_thickness == approx(surface_height(x19, lift_at(3, Scenario{})) - roof_height(frame3, x19), 1e-12, 0.0));
  // The track's fitted slope of the staircase centroid, 0.8 m/s within 10 % (cells of 3 mm against 8 mm steps).
  CHECK(event.rise_velocity == approx(0.8, 0.0, 0.10));
  CHECK(event.bubble_diameter == approx(0.03, 0.0, 0.05));   // equivalent diameter of the staircase disc
  CHECK(event.is_window_complete);
}

TEST_CASE("eruptions: a dome thinner than the limit erupts while the bubble is closed", "[unit][diagnostics]") {
  // With d_p = 5 mm the limit is 10 mm: frame 3 (9 mm) erupts, frame 2 (16 mm) does not.
  const std::vector<EruptionEvent> events = run(Scenario{}, 5e-3);
  REQUIRE(events.size() == 1);
  CHECK(events[0].cause == EruptionCause::thin_dome);
  CHECK(events[0].eruption_time == approx(0.03, 1e-15, 0.0));
  const double x19 = grid.cell_centre({19, 0, 0})[0];
  CHECK(events[0].minimum_thickness == approx(surface_height(x19, lift_at(3, Scenario{})) - roof_height(*bubble_at(3, Scenario{}), x19), 1e-12, 0.0));
}

TEST_CASE("eruptions: the frame-fed analysis recovers a known release profile and classes it", "[unit][diagnostics]") {
  const Scenario scenario;
  const std::vector<EruptionEvent> events = run(scenario);
  REQUIRE(events.size() == 1);
  const EruptionEvent& event = events[0];
  // tau_2: nothing crosses after frame 6, whose flux is held over [60, 70) ms: the window ends 30 ms after t_e.
  CHECK(event.post_window == approx(0.03, 1e-12, 0.0));
  REQUIRE(event.profile.segments.size() == 40);
  for (int i = 0; i < 40; ++i) {
    const ReleaseSegment& segment = event.profile.segments[std::size_t(i)];
    // xi of the column faces with x_0 = 61.5 mm, w = 15 mm.
    CHECK(segment.xi_low == approx((i * dx - apex_x) / 0.015, 1e-12, 0.0));
    CHECK(segment.xi_high == approx(((i + 1) * dx - apex_x) / 0.015, 1e-12, 0.0));
    // Before: two frames of eps c rho (v - 0.1 m/s) 10 ms; after: one frame of eps c rho (v + 0.2 m/s) 10 ms.
    const double before = is_lobe_column(i) ? 2 * gas_density * scenario.c_pre * (gas_velocity - lift_velocity) * frame_interval : 0.0;
    const double after = is_lobe_column(i) ? gas_density * scenario.c_post * (gas_velocity - scenario.collapse_velocity) * frame_interval : 0.0;
    CHECK(segment.before == approx(before, 1e-15, 1e-12));
    CHECK(segment.after == approx(after, 1e-15, 1e-12));
  }
  // F_pre = 4.8e-4 / (4.8e-4 + 8.4e-4); the peak release is frame 6, on the collapsing dome.
  CHECK(event.features.pre_eruption_fraction == approx(4.8 / 13.2, 1e-12, 0.0));
  CHECK(event.peak_release_time == approx(0.06, 1e-15, 0.0));
  CHECK(event.features.apex_velocity_at_peak_release == approx(-0.2, 1e-9, 0.0));   // 1e-9: y_s differences over 10 ms
  // Lobes over |xi| in [0.7, 1.3]: R = 1, A = 0, two peaks.
  CHECK(event.features.centroid_index == approx(1.0, 1e-12, 0.0));
  CHECK(event.features.asymmetry == approx(0.0, 1e-12, 0.0));
  CHECK(event.features.n_peaks() == 2);
  CHECK(event.tracer_threshold == approx(0.2, 1e-15, 0.0));   // 0.2 x c = 1 in the bubble
  CHECK(event.features.has_pocket);                           // the blob at 60 and 70 ms
  CHECK(event.release_class == ReleaseClass::side_collapse);
}

TEST_CASE("eruptions: lifting at peak release, and a pocket after the window, change the outcome", "[unit][diagnostics]") {
  Scenario lifting;
  lifting.c_pre = 0.1;
  lifting.c_post = 0.01;
  lifting.collapse_velocity = 0.05;
  lifting.pocket_first = lifting.pocket_last = 9;   // after t_e + tau_2
  const std::vector<EruptionEvent> events = run(lifting);
  REQUIRE(events.size() == 1);
  // The peak release is before t_e, on the dome lifting at 0.1 m/s.
  CHECK(events[0].features.apex_velocity_at_peak_release == approx(0.1, 1e-9, 0.0));
  CHECK_FALSE(events[0].features.has_pocket);
  CHECK(events[0].release_class == ReleaseClass::intermediate);   // side lobes without collapse
}

TEST_CASE("eruptions: frames that end inside a window leave the eruption incomplete", "[unit][diagnostics]") {
  const std::vector<EruptionEvent> events = run(Scenario{}, 1.2e-3, 8);
  REQUIRE(events.size() == 1);
  CHECK_FALSE(events[0].is_window_complete);
  CHECK(events[0].eruption_time == approx(0.04, 1e-15, 0.0));
}
