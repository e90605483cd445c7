// Eruptions on synthetic frames: a bubble of known shape under a surface of known shape. The dome's
// apex, half-width and thickness; the eruption time and its cause; the apex velocity (lifting before
// t_e, collapsing after; from dy_s/dt for frames without particle velocities, from the dome shell's
// particles for frames with them, also in the frame where the surface over the opened apex drops to
// the bubble floor); the sampling-line flux; the pocket test; and the release profile of a known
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
#include "diagnostics/dome_shell.hpp"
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
constexpr double gas_density = 1.2, gas_velocity = 0.5;  // [kg/m^3], [m/s] everywhere

// The surface y_s = 0.12 + 5 mm exp(-(x - x_b)^2 / (2 (20 mm)^2)) + lift, its apex on column 20.
const double apex_x = 0.0615;
double surface_height(double x, double lift) {
  return 0.12 + 0.005 * std::exp(-(x - apex_x) * (x - apex_x) / (2 * 0.02 * 0.02)) + lift;
}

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
double roof_height(const Disc& bubble, double x) {
  return bubble.y + std::sqrt(bubble.radius * bubble.radius - (x - bubble.x) * (x - bubble.x));
}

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
//
// With `ruptures_at_apex`, frame 4 instead keeps the frame-3 bubble under the frame-4 surface and opens
// the apex column from the bubble's centre to the top (eps = 1): the bubble joins the freeboard there,
// the apex column's surface drops to the bubble floor (dy_s/dt about -3.6 m/s), and the columns beside it
// keep their 10 mm dome; the lobes then carry c_at_eruption at frame 4. With `dome_velocity`, every
// frame comes with a cell particle velocity: that vertical velocity in the cells of the bubble's columns
// (15-24) above the frame-3 roof, 0 in the other cells with solids (the bed, the bubble's floor), NaN
// where eps = 1 (no particles). With `dispersed_shell_velocity` as well, frame 4 has no particle in the
// dome cells of the shell's columns (19-21) and its other solids move at that vertical velocity.
struct Scenario {
  double c_pre = 0.05, c_post = 0.1;
  double collapse_velocity = -0.2;  // [m/s]
  int pocket_first = 6, pocket_last = 7;
  bool breaks_through = true;           // frame 4: the roof above the surface (else 9 - 7 = 2 mm thick)
  bool ruptures_at_apex = false;        // frame 4: the frame-3 bubble, opened through the apex column
  double c_at_eruption = 0.0;           // the lobes' tracer at frame 4
  double c_in_opening = 0.0;            // with ruptures_at_apex: the tracer in the opened apex column at frame 4
  std::optional<double> dome_velocity;  // [m/s]; none: frames without particle velocities
  std::optional<double> dispersed_shell_velocity;  // [m/s]; none: frame 4's shell keeps its particles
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
  disc.y += rise_per_frame * std::min(frame, scenario.ruptures_at_apex ? 3 : 4);
  if (frame == 4 && scenario.breaks_through && !scenario.ruptures_at_apex) disc.y += 0.014 - rise_per_frame;
  return disc;
}

CellField void_fraction_at(int frame, const Scenario& scenario) {
  const std::optional<Disc> bubble = bubble_at(frame, scenario);
  CellField eps = void_fraction_of(lift_at(frame, scenario), bubble);
  if (frame == 4 && scenario.ruptures_at_apex)
    for_each_interior(eps.layout, [&](const Index3& cell) {
      if (cell[0] == 20 && grid.cell_centre(cell)[1] > bubble->y) eps(cell) = 1.0;
    });
  return eps;
}

// The cell particle velocity of the scenario's dome (see Scenario), 3 per cell; empty without one.
std::vector<double> particle_velocity_of(int frame, const CellField& eps, const Scenario& scenario) {
  if (!scenario.dome_velocity) return {};
  const Disc last_closed = *bubble_at(3, scenario);
  const bool is_dispersed = frame == 4 && scenario.dispersed_shell_velocity;
  std::vector<double> velocity(3 * std::size_t(grid.n_cells_total()), std::nan(""));
  for_each_interior(eps.layout, [&](const Index3& cell) {
    if (!(eps(cell) < 1.0)) return;
    const Vec3 c = grid.cell_centre(cell);
    const bool is_dome = cell[0] >= 15 && cell[0] <= 24 && c[1] > roof_height(last_closed, c[0]);
    if (is_dispersed && is_dome && cell[0] >= 19 && cell[0] <= 21) return;
    const std::size_t k = std::size_t(grid.linear_index(cell));
    velocity[3 * k] = velocity[3 * k + 2] = 0.0;
    velocity[3 * k + 1] = is_dome ? *scenario.dome_velocity : is_dispersed ? *scenario.dispersed_shell_velocity : 0.0;
  });
  return velocity;
}

bool is_lobe_column(int i) { return std::abs(i - 20) >= 4 && std::abs(i - 20) <= 6; }

double tracer_above_surface(int frame, const Scenario& scenario) {
  return frame == 2 || frame == 3 ? scenario.c_pre
         : frame == 4             ? scenario.c_at_eruption
         : frame == 6             ? scenario.c_post
                                  : 0.0;
}

// Frame `frame` of the scenario, at the time of frame `time_frame` (itself unless given).
void feed(EruptionAnalysis& analysis, int frame, const Scenario& scenario, int time_frame = -1) {
  const double lift = lift_at(frame, scenario);
  const std::optional<Disc> bubble = bubble_at(frame, scenario);
  const CellField eps = void_fraction_at(frame, scenario);
  CellField tracer(grid, 0.0);
  for_each_interior(tracer.layout, [&](const Index3& cell) {
    const Vec3 c = grid.cell_centre(cell);
    // The bubble holds tracer while it is closed (frames 0-3); broken through, it would release it at once.
    if (bubble && frame < 4 && std::hypot(c[0] - bubble->x, c[1] - bubble->y) < bubble->radius) tracer(cell) = 1.0;
    if (is_lobe_column(cell[0]) && c[1] > surface_height(c[0], lift) + 0.5 * dy)
      tracer(cell) = tracer_above_surface(frame, scenario);
    if (frame == 4 && scenario.ruptures_at_apex && cell[0] == 20 && c[1] > bubble->y - bubble->radius)
      tracer(cell) = scenario.c_in_opening;
    if (frame >= scenario.pocket_first && frame <= scenario.pocket_last && cell[0] >= 18 && cell[0] <= 21 &&
        cell[1] >= 50 && cell[1] <= 53)
      tracer(cell) = 0.5;
  });
  analysis.add_frame(grid, gas_of((time_frame < 0 ? frame : time_frame) * frame_interval, eps), tracer,
                     particle_velocity_of(frame, eps, scenario));
}

std::vector<EruptionEvent> run(const Scenario& scenario, double particle_diameter = 1.2e-3, int n_frames = 21,
                               int first_frame = 0) {
  EruptionAnalysis analysis(EruptionSettings{}, particle_diameter);
  for (int frame = first_frame; frame < n_frames; ++frame) feed(analysis, frame, scenario);
  analysis.finish();
  return analysis.events();
}

}  // namespace

TEST_CASE("eruptions: the dome over a disc-shaped bubble: apex, half-width and thickness", "[unit][diagnostics]") {
  const Disc bubble{0.06, 0.09, 0.015};
  const CellField eps = void_fraction_of(0.0, bubble);
  const std::vector<double> surface = bed_surface_heights(grid, eps, 0.9);
  // The surface ramp is linear over the two centres around y_s: exact to round-off.
  for (int i = 0; i < 40; ++i)
    CHECK(surface[std::size_t(i)] == approx(surface_height(grid.cell_centre({i, 0, 0})[0], 0.0), 1e-12, 0.0));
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

TEST_CASE("eruptions: the sampling-line flux counts upward flux relative to the moving surface",
          "[unit][diagnostics]") {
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
  CHECK_FALSE(has_tracer_pocket(grid, blob(18, 21, 46, 49), 0.6, dome, settings));  // below c_th
  CHECK_FALSE(has_tracer_pocket(grid, blob(19, 20, 44, 51), 0.2, dome, settings));  // aspect 4
  CHECK_FALSE(has_tracer_pocket(grid, blob(20, 23, 46, 49), 0.2, dome, settings));  // xi = 0.4
  CHECK_FALSE(has_tracer_pocket(grid, blob(18, 21, 41, 42), 0.2, dome, settings));  // aspect 0.5, 6 mm up
  CHECK(has_tracer_pocket(grid, blob(18, 21, 42, 43), 0.2, dome, settings));        // aspect 0.5, 9 mm up
}

TEST_CASE("eruptions: a bubble breaking through the surface erupts when it connects, with its last closed dome",
          "[unit][diagnostics]") {
  const std::vector<EruptionEvent> events = run(Scenario{});
  REQUIRE(events.size() == 1);
  const EruptionEvent& event = events[0];
  CHECK(event.cause == EruptionCause::connected);
  CHECK(event.eruption_time == approx(0.04, 1e-15, 0.0));  // frame 4, the frame time itself
  // The dome of frame 3: apex on column 20 at 125 mm + 3 mm of lift, exact surface.
  CHECK(event.apex_x == approx(apex_x, 1e-12, 0.0));
  CHECK(event.apex_height == approx(0.128, 1e-12, 0.0));
  CHECK(event.half_width == approx(0.015, 1e-12, 0.0));  // 10 cells whatever the disc's height (see the dome test)
  const Disc frame3 = *bubble_at(3, Scenario{});
  const double x19 = grid.cell_centre({19, 0, 0})[0];
  CHECK(event.minimum_thickness ==
        approx(surface_height(x19, lift_at(3, Scenario{})) - roof_height(frame3, x19), 1e-12, 0.0));
  // The track's fitted slope of the staircase centroid, 0.8 m/s within 10 % (cells of 3 mm against 8 mm steps).
  CHECK(event.rise_velocity == approx(0.8, 0.0, 0.10));
  CHECK(event.bubble_diameter == approx(0.03, 0.0, 0.05));  // equivalent diameter of the staircase disc
  CHECK(event.is_window_complete);
}

TEST_CASE("eruptions: a dome thinner than the limit erupts while the bubble is closed", "[unit][diagnostics]") {
  // With d_p = 5 mm the limit is 10 mm: frame 3 (9 mm) erupts, frame 2 (16 mm) does not.
  const std::vector<EruptionEvent> events = run(Scenario{}, 5e-3);
  REQUIRE(events.size() == 1);
  CHECK(events[0].cause == EruptionCause::thin_dome);
  CHECK(events[0].eruption_time == approx(0.03, 1e-15, 0.0));
  const double x19 = grid.cell_centre({19, 0, 0})[0];
  CHECK(events[0].minimum_thickness ==
        approx(surface_height(x19, lift_at(3, Scenario{})) - roof_height(*bubble_at(3, Scenario{}), x19), 1e-12, 0.0));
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
    const double before =
        is_lobe_column(i) ? 2 * gas_density * scenario.c_pre * (gas_velocity - lift_velocity) * frame_interval : 0.0;
    const double after =
        is_lobe_column(i) ? gas_density * scenario.c_post * (gas_velocity - scenario.collapse_velocity) * frame_interval
                          : 0.0;
    CHECK(segment.before == approx(before, 1e-15, 1e-12));
    CHECK(segment.after == approx(after, 1e-15, 1e-12));
  }
  // F_pre = 4.8e-4 / (4.8e-4 + 8.4e-4); the peak release is frame 6, on the collapsing dome.
  CHECK(event.features.pre_eruption_fraction == approx(4.8 / 13.2, 1e-12, 0.0));
  CHECK(event.peak_release_time == approx(0.06, 1e-15, 0.0));
  // Frames without particle velocities (older gas frames): dy_s/dt at the apex column, said so.
  CHECK(event.apex_velocity_source == ApexVelocitySource::surface_rate);
  CHECK(event.features.apex_velocity_at_peak_release == approx(-0.2, 1e-9, 0.0));  // 1e-9: y_s differences over 10 ms
  // Lobes over |xi| in [0.7, 1.3]: R = 1, A = 0, two peaks.
  CHECK(event.features.centroid_index == approx(1.0, 1e-12, 0.0));
  CHECK(event.features.asymmetry == approx(0.0, 1e-12, 0.0));
  CHECK(event.features.n_peaks() == 2);
  CHECK(event.tracer_threshold == approx(0.2, 1e-15, 0.0));  // 0.2 x c = 1 in the bubble
  CHECK(event.features.has_pocket);                          // the blob at 60 and 70 ms
  CHECK(event.release_class == ReleaseClass::side_collapse);
}

TEST_CASE("eruptions: lifting at peak release, and a pocket after the window, change the outcome",
          "[unit][diagnostics]") {
  Scenario lifting;
  lifting.c_pre = 0.1;
  lifting.c_post = 0.01;
  lifting.collapse_velocity = 0.05;
  lifting.pocket_first = lifting.pocket_last = 9;  // after t_e + tau_2
  const std::vector<EruptionEvent> events = run(lifting);
  REQUIRE(events.size() == 1);
  // The peak release is before t_e, on the dome lifting at 0.1 m/s.
  CHECK(events[0].features.apex_velocity_at_peak_release == approx(0.1, 1e-9, 0.0));
  CHECK_FALSE(events[0].features.has_pocket);
  CHECK(events[0].release_class == ReleaseClass::intermediate);  // side lobes without collapse
}

TEST_CASE("eruptions: frames that end inside a window leave the eruption incomplete", "[unit][diagnostics]") {
  const std::vector<EruptionEvent> events = run(Scenario{}, 1.2e-3, 8);
  REQUIRE(events.size() == 1);
  CHECK_FALSE(events[0].is_window_complete);
  CHECK(events[0].eruption_time == approx(0.04, 1e-15, 0.0));
}

TEST_CASE("eruptions: frames that begin inside a window leave the eruption incomplete", "[unit][diagnostics]") {
  // tau_1 = 0.0375 s before t_e = 0.04 s: the window opens at 2.5 ms, so frames from 10 ms miss its start
  // (a run resumed from a compact checkpoint without its earlier frames), while frames from 0 do not.
  const std::vector<EruptionEvent> late = run(Scenario{}, 1.2e-3, 21, 1);
  REQUIRE(late.size() == 1);
  CHECK(late[0].eruption_time == approx(0.04, 1e-15, 0.0));
  CHECK(late[0].eruption_time - late[0].pre_window < 0.01);
  CHECK_FALSE(late[0].is_window_complete);
  const std::vector<EruptionEvent> whole = run(Scenario{});
  REQUIRE(whole.size() == 1);
  CHECK(whole[0].eruption_time - whole[0].pre_window >= 0.0);
  CHECK(whole[0].is_window_complete);
}

TEST_CASE("eruptions: a dome that shuts for a frame and opens again is one eruption", "[unit][diagnostics]") {
  // Frames 0-4 as in the scenario (t_e = 40 ms); at 50 ms the frame-3 bubble is back under the surface
  // (the cavity shut: the tracker sees a new bubble), at 60 ms it has broken through again, then the
  // scenario's frames without a bubble. 20 ms after t_e is within one rise time, d_b/u_b = 30 mm /
  // 0.8 m/s = 37.5 ms, and the apex is the same: the same eruption.
  auto events_with = [](double reclosing_time) {
    EruptionSettings settings;
    settings.reclosing_time = reclosing_time;
    EruptionAnalysis analysis(settings, 1.2e-3);
    const Scenario scenario;
    for (int frame = 0; frame <= 4; ++frame) feed(analysis, frame, scenario);
    feed(analysis, 3, scenario, 5);
    feed(analysis, 4, scenario, 6);
    for (int frame = 7; frame < 21; ++frame) feed(analysis, frame, scenario);
    analysis.finish();
    return analysis.events();
  };
  const std::vector<EruptionEvent> events = events_with(EruptionSettings{}.reclosing_time);
  REQUIRE(events.size() == 1);
  CHECK(events[0].eruption_time == approx(0.04, 1e-15, 0.0));
  CHECK(events_with(3.0).size() == 1);  // the window of the next test
  // Without the rule the re-opening at 60 ms is a second eruption: the test sees the rule at work.
  const std::vector<EruptionEvent> unguarded = events_with(0.0);
  REQUIRE(unguarded.size() == 2);
  CHECK(unguarded[1].eruption_time == approx(0.06, 1e-15, 0.0));
}

TEST_CASE("eruptions: a bubble rising into the place of an erupted dome erupts in its own right",
          "[unit][diagnostics]") {
  // The scenario's bubble erupts at t_e = 40 ms. A second disc of 12 mm radius rises under it at the same
  // 8 mm per frame from y = 35 mm, seen from frame `first_frame` on, and breaks through the falling
  // surface later, its apex within w of the first eruption's. With reclosing_time 3 (3 x 37.5 ms) it
  // erupts inside the first eruption's re-closing window, but it is no re-closing: from frame 0 it was
  // tracked while the first dome broke; from frame 5 (after t_e, within the window) it was born at
  // 23-47 mm, below every cell of the first bubble's last closed frame (its disc spans 89-119 mm). The cavity of the
  // test above, born after t_e in the first bubble's cells, still is one with the same window.
  EruptionSettings settings;
  settings.reclosing_time = 3.0;
  const Scenario scenario;
  const Disc second_start{0.06, 0.035, 0.012};
  auto events_with_second_from = [&](int first_frame) {
    EruptionAnalysis analysis(settings, 1.2e-3);
    for (int frame = 0; frame < 21; ++frame) {
      CellField eps = void_fraction_at(frame, scenario);
      const Disc second{second_start.x, second_start.y + rise_per_frame * (frame - first_frame), second_start.radius};
      if (frame >= first_frame)
        for_each_interior(eps.layout, [&](const Index3& cell) {
          const Vec3 c = grid.cell_centre(cell);
          if (std::abs(c[0] - second.x) >= second.radius) return;
          const double half_chord = std::sqrt(second.radius * second.radius - (c[0] - second.x) * (c[0] - second.x));
          const double inside = 0.8 + slope * std::min(c[1] - (second.y - half_chord), second.y + half_chord - c[1]);
          eps(cell) = std::clamp(std::max(eps(cell), inside), 0.4, 1.0);
        });
      analysis.add_frame(grid, gas_of(frame * frame_interval, eps), CellField(grid, 0.0));
    }
    analysis.finish();
    return analysis.events();
  };
  for (const int first_frame : {0, 5}) {
    INFO("second bubble from frame " << first_frame);
    const std::vector<EruptionEvent> events = events_with_second_from(first_frame);
    REQUIRE(events.size() == 2);
    CHECK(events[0].eruption_time == approx(0.04, 1e-15, 0.0));
    // The 12 mm disc's top (47 mm + 8 mm per frame from first_frame) meets the surface falling from
    // 129 mm at 2 mm per frame after t_e: about 9 frames after frame 0, 8 after frame 5, to within a cell.
    const double expected = first_frame == 0 ? 0.09 : 0.13;
    CHECK(std::abs(events[1].eruption_time - expected) <= 0.02 + 1e-12);
    CHECK(std::abs(events[1].apex_x - events[0].apex_x) <= events[0].half_width);
    CHECK(events[1].eruption_time - events[0].eruption_time <
          3.0 * events[0].bubble_diameter / events[0].rise_velocity);
  }
}

TEST_CASE("eruptions: a void smaller than minimum_bubble_cells that opens to the freeboard is no eruption",
          "[unit][diagnostics]") {
  // One cell of eps = 1 under three rows of bed at the apex at 0 ms; at 10 ms its column is open to the top.
  auto events_with = [](int minimum_bubble_cells) {
    EruptionSettings settings;
    settings.minimum_bubble_cells = minimum_bubble_cells;
    EruptionAnalysis analysis(settings, 1.2e-3);
    const CellField tracer(grid, 0.0);
    CellField closed = void_fraction_of(0.0, std::nullopt);
    closed({20, 37, 0}) = 1.0;
    CellField open = closed;
    for (int j = 37; j < 60; ++j) open({20, j, 0}) = 1.0;
    analysis.add_frame(grid, gas_of(0.0, closed), tracer, {});
    analysis.add_frame(grid, gas_of(0.01, open), tracer, {});
    analysis.add_frame(grid, gas_of(0.02, open), tracer, {});
    analysis.finish();
    return analysis.events();
  };
  CHECK(events_with(EruptionSettings{}.minimum_bubble_cells).empty());
  // With a floor of one cell the same void erupts.
  REQUIRE(events_with(1).size() == 1);
}

TEST_CASE(
    "eruptions: the apex velocity is the dome shell's particle velocity, also where the surface drops to the bubble "
    "floor",
    "[unit][diagnostics]") {
  Scenario rupture;
  rupture.ruptures_at_apex = true;
  rupture.c_pre = 0.01;
  rupture.c_at_eruption =
      0.3;  // the peak release: 0.3 x 1.2 x (0.5 - 0.1) at frame 4 against 0.1 x 1.2 x 0.7 at frame 6
  rupture.dome_velocity = 0.3;
  const std::vector<EruptionEvent> lifting = run(rupture);
  REQUIRE(lifting.size() == 1);
  CHECK(lifting[0].cause == EruptionCause::connected);
  CHECK(lifting[0].eruption_time == approx(0.04, 1e-15, 0.0));
  CHECK(lifting[0].peak_release_time == approx(0.04, 1e-15, 0.0));  // the frame of the opened apex
  CHECK(lifting[0].apex_velocity_source == ApexVelocitySource::dome_particles);
  // A solids-weighted mean of equal velocities (the shell's cells beside the opened apex column): round-off only.
  CHECK(lifting[0].features.apex_velocity_at_peak_release == approx(0.3, 1e-14, 0.0));
  CHECK(lifting[0].features.n_peaks() == 2);
  CHECK(lifting[0].release_class == ReleaseClass::intermediate);  // side lobes on a lifting dome: no collapse

  rupture.dome_velocity = -0.2;
  const std::vector<EruptionEvent> falling = run(rupture);
  REQUIRE(falling.size() == 1);
  CHECK(falling[0].apex_velocity_source == ApexVelocitySource::dome_particles);
  CHECK(falling[0].features.apex_velocity_at_peak_release == approx(-0.2, 1e-14, 0.0));  // as above
  CHECK(falling[0].features.centroid_index > 0.6);
  CHECK(falling[0].release_class == ReleaseClass::side_collapse);

  // The same frames without particle velocities fall back to dy_s/dt at the apex column, where the
  // surface dropped from 128 mm to the bubble floor + one cell (92 mm) in 10 ms: about -3.6 m/s, read
  // as a collapse of the lifting dome.
  rupture.dome_velocity.reset();
  const std::vector<EruptionEvent> surface_rate = run(rupture);
  REQUIRE(surface_rate.size() == 1);
  CHECK(surface_rate[0].apex_velocity_source == ApexVelocitySource::surface_rate);
  CHECK(surface_rate[0].features.apex_velocity_at_peak_release < -3.0);  // the drop of 36 mm, whatever its last mm
  CHECK(surface_rate[0].release_class == ReleaseClass::side_collapse);
}

TEST_CASE("eruptions: once the dome shell has dispersed, the apex velocity is the surface solids' in its columns",
          "[unit][diagnostics]") {
  Scenario rupture;
  rupture.ruptures_at_apex = true;
  rupture.c_pre = 0.01;
  rupture.c_at_eruption = 0.3;  // the peak release at frame 4, t_e, as in the test above
  rupture.dome_velocity = 0.3;  // the dome lifts up to t_e
  rupture.dispersed_shell_velocity = -0.4;
  const std::vector<EruptionEvent> raining = run(rupture);
  REQUIRE(raining.size() == 1);
  CHECK(raining[0].peak_release_time == approx(0.04, 1e-15, 0.0));
  CHECK(raining[0].apex_velocity_source == ApexVelocitySource::surface_particles);
  // The surface cells of columns 19-21 lie under the emptied shell, in solids all falling at -0.4 m/s:
  // a weighted mean of equal values, round-off only.
  CHECK(raining[0].features.apex_velocity_at_peak_release == approx(-0.4, 1e-14, 0.0));
  CHECK(raining[0].release_class == ReleaseClass::side_collapse);  // the lifting dome's side lobes, now on a collapse

  // The surface's solids at rest: no collapse, so the side lobes are left unclassified.
  rupture.dispersed_shell_velocity = 0.0;
  const std::vector<EruptionEvent> resting = run(rupture);
  REQUIRE(resting.size() == 1);
  CHECK(resting[0].apex_velocity_source == ApexVelocitySource::surface_particles);
  CHECK(std::abs(resting[0].features.apex_velocity_at_peak_release) < 1e-14);  // zero to round-off
  CHECK(resting[0].release_class == ReleaseClass::intermediate);
}

TEST_CASE(
    "eruptions: the sampling line moves with the surface's solids, so a rupture does not release the gas it drops "
    "through",
    "[unit][diagnostics]") {
  Scenario rupture;
  rupture.ruptures_at_apex = true;
  rupture.c_pre = 0.01;
  rupture.c_at_eruption = 0.3;
  rupture.c_in_opening = 0.3;
  rupture.dome_velocity = 0.3;
  const std::vector<EruptionEvent> with_solids = run(rupture);
  rupture.dome_velocity.reset();
  const std::vector<EruptionEvent> with_surface_rate = run(rupture);
  REQUIRE(with_solids.size() == 1);
  REQUIRE(with_surface_rate.size() == 1);
  // The apex column after t_e: only frame 4 has tracer at its line, held for one interval. Its surface
  // is on the bubble floor, whose solids are at rest, so the line stands still in gas of eps = 1:
  // eps c rho v dt = 0.3 x 1.2 x 0.5 x 0.01 kg/m^2 (eps at the line within 2 % of 1: the floor's ramp).
  const double released = with_solids[0].profile.segments[20].after;
  CHECK(released == approx(1.8e-3, 0.02, 0.0));
  // The line at dy_s/dt (about -3.6 m/s, the drop to the floor) sweeps down through the opening and
  // counts (0.5 + 3.6) / 0.5, about 8 times as much.
  CHECK(with_surface_rate[0].profile.segments[20].after > 5.0 * released);
}

TEST_CASE("eruptions: the surface solids' velocity is the surface cell's, NaN where a column has no solids",
          "[unit][diagnostics]") {
  const CellField eps = void_fraction_of(0.0, std::nullopt);
  const std::vector<double> surface = bed_surface_heights(grid, eps, 0.9);
  // Vertical particle velocity 0.01 j in every cell with solids: the surface cell's row number tells
  // which cell was taken.
  std::vector<double> velocity(3 * std::size_t(grid.n_cells_total()), std::nan(""));
  for_each_interior(eps.layout, [&](const Index3& cell) {
    if (eps(cell) < 1.0) velocity[3 * std::size_t(grid.linear_index(cell)) + 1] = 0.01 * cell[1];
  });
  const SolidsColumns solids = solids_columns(grid, eps, velocity, 0.1);
  const std::vector<double> material = surface_solids_velocities(grid, solids, surface);
  for (int i : {0, 20, 39}) {
    // The highest row with 1 - eps > 0.1 at or below y_s + dy/2.
    int expected = -1;
    for (int j = 0; j < grid.n_cells[1]; ++j)
      if (1.0 - eps({i, j, 0}) > 0.1 && grid.cell_centre({i, j, 0})[1] <= surface[std::size_t(i)] + 0.5 * dy)
        expected = j;
    REQUIRE(expected > 0);
    CHECK(material[std::size_t(i)] == approx(0.01 * expected, 1e-14, 0.0));  // one cell's own value
  }
  std::vector<double> empty = velocity;
  for (double& v : empty) v = std::nan("");
  CHECK(std::isnan(surface_solids_velocities(grid, solids_columns(grid, eps, empty, 0.1), surface)[20]));
}

TEST_CASE("eruptions: the dome shell: the central band over the last closed roof, solids above the surface threshold",
          "[unit][diagnostics]") {
  const Scenario scenario;
  const Disc bubble = *bubble_at(3, scenario);
  const CellField eps = void_fraction_of(lift_at(3, scenario), bubble);
  const std::vector<double> surface = bed_surface_heights(grid, eps, 0.9);
  std::vector<CellRegion> regions = connected_regions(grid, eps, 0.8);
  std::erase_if(regions, [](const CellRegion& region) { return region.reaches_top; });
  REQUIRE(regions.size() == 1);
  const Dome dome = measure_dome(grid, eps, 0.8, regions[0].cells, surface);
  // |x - 61.5 mm| <= 0.33 x 15 mm = 4.95 mm: the centres 58.5, 61.5 and 64.5 mm.
  const DomeShell shell = dome_shell(grid, dome, 0.33);
  CHECK(shell.columns == std::vector<int>{19, 20, 21});
  // With w = 1 mm no centre but x_0's own lies in the band: the apex column alone.
  Dome narrow = dome;
  narrow.half_width = 0.001;
  CHECK(dome_shell(grid, narrow, 0.33).columns == std::vector<int>{20});

  // Velocity 1 m/s in the shell's cells, -5 m/s in every other cell with particles: the shell alone
  // counts, weighted by 1 - eps, and cells under the roof, beside the band or sparser than 0.1 do not.
  std::vector<double> velocity(3 * std::size_t(grid.n_cells_total()), 0.0);
  double weight = 0.0, weighted = 0.0;
  for_each_interior(eps.layout, [&](const Index3& cell) {
    const Vec3 c = grid.cell_centre(cell);
    const double solids = 1.0 - eps(cell);
    const bool is_central = cell[0] >= 19 && cell[0] <= 21, is_above = c[1] > roof_height(bubble, c[0]);
    // A vertical velocity that varies over the shell, so that the weights matter: 1 + 10 (y - 120 mm).
    const double vertical = is_central && is_above ? 1.0 + 10.0 * (c[1] - 0.12) : -5.0;
    velocity[3 * std::size_t(grid.linear_index(cell)) + 1] = vertical;
    if (is_central && is_above && solids > 0.1) {
      weight += solids;
      weighted += solids * vertical;
    }
  });
  REQUIRE(weight > 0.0);
  const SolidsColumns solids = solids_columns(grid, eps, velocity, 0.1);
  // The same sums in another order: round-off.
  CHECK(shell_vertical_velocity(grid, solids, shell) == approx(weighted / weight, 1e-14, 1e-13));
  // Cells without a particle centre (NaN) leave the mean; a shell without solids has none.
  for (std::size_t k = 0; k < velocity.size(); k += 3)
    if (velocity[k + 1] > -5.0) velocity[k + 1] = std::nan("");
  CHECK(std::isnan(shell_vertical_velocity(grid, solids_columns(grid, eps, velocity, 0.1), shell)));
}
