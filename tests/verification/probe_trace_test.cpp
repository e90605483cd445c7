// Probes and force parts against the files they must agree with (run/probe_writer.hpp,
// output.particle_forces):
// 1. the particle probes at a snapshot's time are that snapshot's position, velocity and angular
//    velocity of the particle, bit for bit (both written with 17 digits or as doubles), and the probe's
//    force is the snapshot's contact + drag + pressure-gradient force of the particle within the
//    round-off of the split (contact_force is the total less the gas parts);
// 2. the point probes at a gas frame's time are the frame's values of the cell holding the point:
//    pressure, void fraction, tracer mass fraction and the cell-centred interstitial velocity, bit for
//    bit;
// 3. the snapshots with force parts list them in particles.xmf;
// 4. probes and force parts change nothing else: the checkpoint of the run equals, in every particle
//    and gas array, that of the same case without them.
// The small coupled slab (tests/support/slab_case.hpp) with a tracer through the jet, 100 gas steps.
#include <omp.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "casefile/case_config.hpp"
#include "flow/cell_centred_velocity.hpp"
#include "io/column_table.hpp"
#include "io/dem_checkpoint.hpp"
#include "io/gas_checkpoint.hpp"
#include "io/gas_fields.hpp"
#include "io/grid_datasets.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/particle_snapshot.hpp"
#include "run/case_run.hpp"
#include "run/probe_writer.hpp"
#include "run/simulation.hpp"
#include "support/quiet_run.hpp"
#include "support/same_bytes.hpp"
#include "support/slab_case.hpp"

using namespace freeboard;
using testing::same_bytes;

namespace {

// The case, with or without the probes and force parts.
std::string case_text(bool is_probed) {
  return testing::slab_case_text({"0.01", 800, "0.03"}) +
         "[output]\nsnapshot_interval = 0.002\ngas_frame_interval = 0.001\ncheckpoint_interval = 0.0\n" +
         (is_probed ? "particle_forces = true\n" : "") + R"([[tracer]]
name = "jet"
  [[tracer.injection]]
  from = [0.0116, 0.0, 0.0]
  to = [0.0214, 0.0, 0.0096]
)";
}

const std::string probes = R"(
[probes]
interval = 0.0005
[[particle_probe]]
id = 5
[[particle_probe]]
id = 431
[[particle_probe]]
id = 799
[[point_probe]]
name = "bed"
position = [0.0165, 0.01, 0.0048]
[[point_probe]]
name = "corner"
position = [0.033, 0.06, 0.0096]
)";

io::ColumnTable read_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  return io::read_csv(in, path.string());
}

const std::vector<double>& column(const io::ColumnTable& table, const char* name) {
  return io::find_column(table, name, "probe table").values;
}

// The rows of `table` whose time is within half a gas step of `time` (the gas frames carry the gas
// clock, the probes the DEM clock; they differ by round-off).
std::vector<std::size_t> rows_at(const io::ColumnTable& table, double time) {
  std::vector<std::size_t> rows;
  const std::vector<double>& times = column(table, "time_s");
  for (std::size_t r = 0; r < times.size(); ++r)
    if (std::abs(times[r] - time) < 0.5e-4) rows.push_back(r);
  return rows;
}

std::filesystem::path run_into(const std::string& name, const std::string& text) {
  const auto directory = std::filesystem::temp_directory_path() / ("freeboard_probe_trace_test_" + name);
  std::filesystem::remove_all(directory);
  const casefile::CaseConfig config = casefile::read_case_text(text, name + ".toml");
  REQUIRE(run::run_case(config, testing::quiet_run_options(directory)) == 0);
  return directory;
}

void check_particle_probes(const std::filesystem::path& directory, int n_snapshots) {
  const io::ColumnTable table = read_table(directory / "probe_particles.csv");
  int n_compared = 0;
  for (int k = 0; k < n_snapshots; ++k) {
    const auto path = directory / io::particle_snapshot_file_name(k);
    const io::ParticleSnapshot snapshot = io::read_particle_snapshot(path);
    const io::File file = io::File::open_read_only(path);
    const io::Group group = file.root().open_group("particles");
    const bool has_forces = group.has("contact_force");
    CHECK(has_forces == (k > 0));  // none before the first step
    std::vector<Vec3> parts[3];
    if (has_forces)
      for (int p = 0; p < 3; ++p)
        parts[p] = io::read_vec3_dataset(group, p == 0   ? "contact_force"
                                                : p == 1 ? "drag_force"
                                                         : "pressure_gradient_force");
    const std::vector<std::size_t> rows = rows_at(table, snapshot.time);
    REQUIRE(rows.size() == 3);
    for (const std::size_t r : rows) {
      const auto id = std::size_t(column(table, "id")[r]);
      REQUIRE(snapshot.particles.id[id] == id);  // a filled bed: row id holds particle id
      CHECK(column(table, "time_s")[r] == snapshot.time);
      for (int a = 0; a < 3; ++a) {
        const std::string axis = std::string(1, "xyz"[a]);
        CHECK(column(table, ("position_" + axis + "_m").c_str())[r] == snapshot.particles.position[id][a]);
        CHECK(column(table, ("velocity_" + axis + "_m_per_s").c_str())[r] == snapshot.particles.velocity[id][a]);
        CHECK(column(table, ("angular_velocity_" + axis + "_rad_per_s").c_str())[r] ==
              snapshot.particles.angular_velocity[id][a]);
        if (!has_forces) continue;
        const double force = column(table, ("force_" + axis + "_n").c_str())[r];
        const double sum = parts[1][id][a] + parts[2][id][a] + parts[0][id][a];
        // contact = total - gas, so gas + contact is the total within an ulp of the larger terms.
        const double scale = std::abs(parts[1][id][a]) + std::abs(parts[2][id][a]) + std::abs(parts[0][id][a]);
        CHECK(std::abs(sum - force) <= 4e-16 * scale);
      }
      ++n_compared;
    }
  }
  CHECK(n_compared == 3 * n_snapshots);
}

void check_point_probes(const std::filesystem::path& directory, int n_frames) {
  const io::ColumnTable table = read_table(directory / "probe_points.csv");
  const std::map<std::string, Vec3> positions = {{"bed", Vec3{{0.0165, 0.01, 0.0048}}},
                                                 {"corner", Vec3{{0.033, 0.06, 0.0096}}}};
  const std::vector<std::string>& names = io::find_column(table, "point", "probe table").texts;
  int n_compared = 0;
  for (int k = 0; k < n_frames; ++k) {
    const auto path = directory / io::gas_frame_file_name(k);
    const io::File file = io::File::open_read_only(path);
    const io::SnapshotGas gas = io::read_gas_fields(file);
    CellField tracer(gas.grid, 0.0);
    io::read_interior_field(file.root().open_group("gas"), "tracer_jet", tracer);
    const std::vector<std::size_t> rows = rows_at(table, gas.state.time);
    REQUIRE(rows.size() == 2);
    for (const std::size_t r : rows) {
      const Index3 cell = run::probe_cell(gas.grid, positions.at(names[r]));
      CHECK(column(table, "cell_i")[r] == cell[0]);
      CHECK(column(table, "cell_j")[r] == cell[1]);
      CHECK(column(table, "cell_k")[r] == cell[2]);
      CHECK(column(table, "pressure_pa")[r] == gas.state.pressure(cell));
      CHECK(column(table, "void_fraction")[r] == gas.state.void_fraction(cell));
      CHECK(column(table, "tracer_jet")[r] == tracer(cell));
      const Vec3 velocity = flow::interstitial_velocity_at(gas.state, cell);
      CHECK(column(table, "gas_velocity_x_m_per_s")[r] == velocity[0]);
      CHECK(column(table, "gas_velocity_y_m_per_s")[r] == velocity[1]);
      CHECK(column(table, "gas_velocity_z_m_per_s")[r] == velocity[2]);
      ++n_compared;
    }
  }
  CHECK(n_compared == 2 * n_frames);
  // The corner point lies on the domain's upper boundary: it belongs to the last cell.
  const auto corner = std::find(names.begin(), names.end(), "corner") - names.begin();
  CHECK(column(table, "cell_i")[std::size_t(corner)] == 9);
  CHECK(column(table, "cell_j")[std::size_t(corner)] == 16);
}

}  // namespace

TEST_CASE("probe traces are the snapshot and gas-frame values at the same times", "[verification][probes]") {
  omp_set_num_threads(2);
  const auto plain = run_into("plain", case_text(false));
  const auto probed = run_into("probed", case_text(true) + probes);
  // 4 of the 21 probe times are snapshot times besides t = 0, 10 are gas frame times besides t = 0.
  CHECK(read_table(probed / "probe_particles.csv").n_rows() == 3 * 21);
  check_particle_probes(probed, 6);
  check_point_probes(probed, 11);
  CHECK_FALSE(std::filesystem::exists(plain / "probe_particles.csv"));

  // The five snapshots after t = 0 list the four force datasets each.
  std::ifstream index(probed / "particles.xmf");
  std::stringstream xmf;
  xmf << index.rdbuf();
  std::size_t n_listed = 0;
  for (std::size_t at = xmf.str().find("Name=\"wall_force\""); at != std::string::npos;
       at = xmf.str().find("Name=\"wall_force\"", at + 1))
    ++n_listed;
  CHECK(n_listed == 5);

  const io::File plain_file = io::File::open_read_only(plain / "checkpoint.h5");
  const io::File probed_file = io::File::open_read_only(probed / "checkpoint.h5");
  const io::DemCheckpoint a = io::read_dem_checkpoint(plain_file);
  const io::DemCheckpoint b = io::read_dem_checkpoint(probed_file);
  CHECK(a.loop.counters == b.loop.counters);
  CHECK(same_bytes(a.particles.position, b.particles.position));
  CHECK(same_bytes(a.particles.velocity, b.particles.velocity));
  CHECK(same_bytes(a.particles.angular_velocity, b.particles.angular_velocity));
  CHECK(same_bytes(a.particles.force, b.particles.force));
  CHECK(same_bytes(a.particles.forcing.force, b.particles.forcing.force));
  const casefile::CaseConfig config = casefile::read_case_text(case_text(false), "plain.toml");
  const StaggeredGrid grid = run::gas_grid_from(config);
  const flow::FlowState gas_a = io::read_gas_checkpoint(plain_file.root().open_group("checkpoint"), grid);
  const flow::FlowState gas_b = io::read_gas_checkpoint(probed_file.root().open_group("checkpoint"), grid);
  CHECK(same_bytes(gas_a.pressure.values, gas_b.pressure.values));
  for (const Axis axis : all_axes) CHECK(same_bytes(gas_a.velocity[axis].values, gas_b.velocity[axis].values));
  std::filesystem::remove_all(plain);
  std::filesystem::remove_all(probed);
}
