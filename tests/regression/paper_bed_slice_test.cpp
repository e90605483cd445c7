// The reference bed scaled down (cases/paper-bed/slice.toml): a slice nine cells wide of the paper's
// bed, with its particles, contacts, gas, cells and orifice, run through the whole coupled model for
// 0.1 s (20 ms of background gas, then the 5.64 m/s jet). It guards what the long paper-bed runs rely
// on:
// - before the jet there is no void, and the gas carries part of the bed but not more than its weight
//   (the lattice bed, solid fraction 0.49 against the settled 0.57, is looser than the bed U_mf was
//   measured on, so at that U_mf it is not yet fluidized: the drop measured 0.40 W/A; the plateau at W/A
//   itself is tested in tests/verification/coupled_fluidisation_curve_test.cpp);
// - the jet opens a void on the orifice, centred on it (the case is mirror-symmetric), that the
//   bubble diagnostics find and track, and the bed surface rises;
// - the orifice gas fills that void (mean mass fraction > 0.5 in its cells), the tracer stays in [0, 1]
//   and its budget closes to round-off.
#include <omp.h>

#include <catch2/catch.hpp>

#include <cmath>

#include "run/case_to_dem.hpp"
#include "run/simulation.hpp"
#include "casefile/case_config.hpp"

using namespace freeboard;

namespace {

// The mean over x of a cell field in cell row j.
double row_mean(const CellField& field, const StaggeredGrid& grid, int row) {
  double sum = 0.0;
  for (int i = 0; i < grid.n_cells[0]; ++i) sum += field({i, row, 0});
  return sum / grid.n_cells[0];
}

double mean_height(const std::vector<double>& heights) {
  double sum = 0.0;
  for (double height : heights) sum += height;
  return sum / double(heights.size());
}

}  // namespace

TEST_CASE("a slice of the paper bed fluidizes at U_mf and the jet opens a tracked, tagged void on the orifice",
          "[regression][paper-bed]") {
  omp_set_num_threads(2);
  const casefile::CaseConfig config =
      casefile::read_case_file(std::string(FREEBOARD_SOURCE_DIR) + "/cases/paper-bed/slice.toml");
  run::Simulation simulation(config, run::initial_particles(config));
  REQUIRE(simulation.has_tracers());
  REQUIRE(simulation.has_bubble_tracker());
  const StaggeredGrid& grid = simulation.gas().grid();
  const double centre = 0.5 * config.domain.size[0];

  double pressure_drop_at_umf = 0.0, surface_before_jet = 0.0;
  double smallest = 1.0, largest = 0.0;
  std::optional<diagnostics::BubbleFrame> last_frame;
  const double jet_start = 0.02;
  while (simulation.time() < config.run.end_time - 0.5 * simulation.step_length()) {
    const run::LoopStepReport report = simulation.step();
    REQUIRE(report.tracers);
    smallest = std::min(smallest, report.tracers->smallest_mass_fraction);
    largest = std::max(largest, report.tracers->largest_mass_fraction);
    if (report.bubbles) last_frame = report.bubbles;
    if (std::fabs(simulation.time() - jet_start) < 0.5 * simulation.step_length()) {
      const CellField& pressure = simulation.gas().state().pressure;
      pressure_drop_at_umf = row_mean(pressure, grid, 0) - row_mean(pressure, grid, grid.n_cells[1] - 1);
      REQUIRE(report.bubbles);
      CHECK(report.bubbles->bubbles.empty());
      surface_before_jet = mean_height(report.bubbles->surface_heights);
    }
  }

  // Weight less buoyancy per distributor area [Pa].
  const double particle_volume = M_PI / 6.0 * std::pow(config.particles.diameter, 3);
  const double gas_density = simulation.gas().state().density({0, 0, 0});
  const double area = config.domain.size[0] * config.domain.size[2];
  const double weight_per_area =
      config.particles.count * particle_volume * (config.particles.density - gas_density) * 9.81 / area;
  INFO("pressure drop at U_mf " << pressure_drop_at_umf << " Pa against W/A " << weight_per_area << " Pa");
  // Ergun's drop at the lattice's voidage 0.51 is 0.42 of that at the settled 0.426 (the factor
  // (1 - eps)^2 / eps^3), hence 0.3..0.6 of W/A; a drag or pressure error of a few tens of percent fails.
  CHECK(pressure_drop_at_umf / weight_per_area > 0.3);
  CHECK(pressure_drop_at_umf / weight_per_area < 0.6);

  REQUIRE(last_frame);
  REQUIRE_FALSE(last_frame->bubbles.empty());
  const diagnostics::Bubble* jet_void = &last_frame->bubbles.front();
  for (const diagnostics::Bubble& bubble : last_frame->bubbles)
    if (bubble.n_cells > jet_void->n_cells) jet_void = &bubble;
  INFO("void at " << last_frame->time << " s: " << jet_void->n_cells << " cells, centroid x " << jet_void->centroid[0]
                  << " m, from " << jet_void->lowest << " to " << jet_void->highest << " m");
  // Symmetric case: the centroid within a third of a cell of the centre line (round-off and the
  // particles' jitter break the symmetry slightly).
  CHECK(std::fabs(jet_void->centroid[0] - centre) < grid.spacing_along(Axis::x) / 3.0);
  // Attached to the orifice and grown for 80 ms: the measured void holds 64 cells.
  CHECK(jet_void->lowest == Approx(0.5 * grid.spacing_along(Axis::y)).epsilon(1e-12));
  CHECK(jet_void->n_cells >= 30);
  // The jet gas lifts the bed: measured +26 mm at 0.1 s.
  CHECK(mean_height(last_frame->surface_heights) > surface_before_jet + 0.01);

  // The orifice gas fills the void: the mean mass fraction over the void cells below the bed surface.
  const scalar::TracerTransport& tracers = simulation.tracers();
  const CellField& void_fraction = simulation.gas().state().void_fraction;
  double tagged = 0.0;
  int n_void_cells = 0;
  for_each_interior(void_fraction.layout, [&](const Index3& cell) {
    if (void_fraction(cell) <= config.bubbles.threshold) return;
    if (grid.cell_centre(cell)[1] > last_frame->surface_heights.at(cell[0])) return;
    tagged += tracers.mass_fraction(0)(cell);
    ++n_void_cells;
  });
  INFO("mean orifice-gas mass fraction over " << n_void_cells << " void cells: " << tagged / n_void_cells);
  CHECK(tagged / n_void_cells > 0.5);
  const scalar::TracerBudget budget = tracers.budget(0);
  CHECK(std::fabs(budget.in_domain - (budget.injected - budget.outflow)) <= 1e-12 * budget.injected);
  CHECK(smallest >= -1e-12);
  CHECK(largest <= 1.0 + 1e-12);
}
