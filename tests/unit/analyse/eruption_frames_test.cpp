// `analyse eruptions` on gas frames with and without the cell particle velocity: frames written before
// the field was stored still analyse, and the eruption table says the apex velocity came from the
// surface rate; frames with it give the dome shell's particle velocity, source dome-particles.
//
// The frames (10 ms apart, 20 x 30 cells of 3 mm, a bed of eps = 0.4 up to 60 mm under gas at eps = 1
// rising at 0.5 m/s): a 4 x 4-cell bubble (eps = 0.95) in columns 8-11 at rows 12-15 and then 13-16; in
// frame 2 it has risen to rows 14-17 and opened through column 10 to the freeboard (the eruption); in
// frame 3 it is gone. Tracer c = 0.5 lies above the surface in columns 6 and 13 at frames 2 and 3.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analyse/eruption_snapshot_analysis.hpp"
#include "io/atomic_file.hpp"
#include "io/gas_fields.hpp"
#include "io/grid_datasets.hpp"
#include "io/provenance.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

const StaggeredGrid grid = StaggeredGrid::box({20, 30, 1}, {{0.06, 0.09, 0.0096}});

const std::string case_text = R"(
[run]
end_time = 0.04
time_step = 5e-6
[domain]
size = [0.06, 0.09, 0.0096]
[flow]
cells = [20, 30, 1]
time_step = 1e-4
[particles]
count = 400
fill_box_max = [0.06, 0.03, 0.0096]
[[tracer]]
name = "marker"
)";

CellField void_fraction_at(int frame) {
  CellField eps(grid, 1.0);
  for_each_interior(eps.layout, [&](const Index3& cell) {
    const int i = cell[0], j = cell[1];
    double value = j < 20 ? 0.4 : 1.0;
    const int bottom = 12 + frame;
    if (frame < 3 && i >= 8 && i <= 11 && j >= bottom && j <= bottom + 3) value = 0.95;
    if (frame == 2 && i == 10 && j > bottom + 3 && j < 20) value = 0.95;
    eps(cell) = value;
  });
  return eps;
}

// Writes frames 0-3 into `directory`, with the particle velocity `dome_velocity` in every cell with
// solids (NaN in the freeboard) or, when it is NaN, without the dataset (a frame written before it was stored).
void write_frames(const std::filesystem::path& directory, double dome_velocity) {
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  for (int frame = 0; frame < 4; ++frame) {
    flow::FlowState gas(grid, 101325.0, 1.2);
    gas.time = 0.01 * frame;
    gas.void_fraction = void_fraction_at(frame);
    for (double& v : gas.velocity[Axis::y].values) v = 0.5;
    CellField tracer(grid, 0.0);
    std::vector<double> particle_velocity(3 * std::size_t(grid.n_cells_total()), std::nan(""));
    for_each_interior(tracer.layout, [&](const Index3& cell) {
      if (frame >= 2 && (cell[0] == 6 || cell[0] == 13) && cell[1] >= 20) tracer(cell) = 0.5;
      const std::size_t k = std::size_t(grid.linear_index(cell));
      if (gas.void_fraction(cell) < 1.0)
        for (std::size_t a = 0; a < 3; ++a) particle_velocity[3 * k + a] = a == 1 ? dome_velocity : 0.0;
    });
    io::write_hdf5_atomically(directory / io::gas_frame_file_name(frame), [&](const io::File& file) {
      io::write_run_provenance(file, {case_text, "case.toml", 1, "freeboard run case.toml"});
      io::write_gas_fields(file, grid, gas);
      if (!std::isnan(dome_velocity)) io::write_particle_velocity(file, grid, particle_velocity);
      io::write_interior_field(file.root().open_group("gas"), "tracer_marker", tracer,
                               {.unit = "1", .location = "cell"});
    });
  }
}

// The cells of one eruptions.csv column, row by row.
std::vector<std::string> csv_column(const std::filesystem::path& path, const std::string& name) {
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  std::stringstream header(line);
  int index = -1;
  for (int c = 0; std::getline(header, cell, ','); ++c)
    if (cell == name) index = c;
  REQUIRE(index >= 0);
  std::vector<std::string> column;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    for (int c = 0; std::getline(row, cell, ','); ++c)
      if (c == index) column.push_back(cell);
  }
  return column;
}

std::filesystem::path analysed_table(const std::filesystem::path& directory) {
  analyse::EruptionAnalysisOptions options;
  options.run_directory = directory;
  options.quiet = true;
  REQUIRE(analyse::analyse_eruptions(options) == 0);
  return directory / "from-snapshots" / "eruptions.csv";
}

}  // namespace

TEST_CASE("analyse eruptions: older gas frames without the particle velocity fall back to the surface rate, and say so",
          "[unit][analyse]") {
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_eruption_frames_test";
  write_frames(directory, std::nan(""));
  const auto table = analysed_table(directory);
  CHECK(csv_column(table, "apex_velocity_source") == std::vector<std::string>{"surface-rate"});
  CHECK(csv_column(table, "cause") == std::vector<std::string>{"connected"});

  // The same frames with the particles rising at 0.3 m/s: the shell's velocity, from the particles.
  write_frames(directory, 0.3);
  const auto with_particles = analysed_table(directory);
  CHECK(csv_column(with_particles, "apex_velocity_source") == std::vector<std::string>{"dome-particles"});
  const std::vector<std::string> apex = csv_column(with_particles, "apex_velocity_at_peak_release_m_per_s");
  REQUIRE(apex.size() == 1);
  CHECK(std::stod(apex[0]) == approx(0.3, 1e-9, 0.0));  // equal velocities, printed with 9 significant digits
  std::filesystem::remove_all(directory);
}
