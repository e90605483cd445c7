// The force parts of the snapshots (output.particle_forces, dem::ForceParts) against the balances they
// must meet:
// 1. Contacts: the pair forces are equal and opposite, so over all particles the contact forces sum to
//    the walls' share alone, Σ_i (F_contact,i − F_wall,i) = 0 to round-off, in a bed that falls from
//    its lattice onto the distributor (pairs and walls in contact).
// 2. Gas: on a fixed bed the gas's force on the particles, Σ_i (F_drag,i + F_pressure,i), balances the
//    pressure drop across the column, (p_bottom − p_top) A: with the gas momentum −ε ∇p − β (u − v) = 0
//    at steady state, drag and −V_p ∇p sum to −∫ ∇p dV (docs/model.md §18). 700 particles on a lattice
//    with 5 % gaps (no contacts) in the middle of the slab, gravity off so that they stay where they
//    are (they move less than 0.05 mm in the 10 ms), free-slip side walls, 0.5 m/s through the bottom.
//    Measured 5e-4 above (the gas's momentum flux across the bed and its 10 ms approach to steady
//    flow); 1e-3 bounds that. Taking the gas's face void fraction as the mean of its two cells, not
//    the particles' kernel-weighted volume, puts it 3.6 % above, and either part alone fails by far more.
#include <omp.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "casefile/case_config.hpp"
#include "io/gas_fields.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/particle_snapshot.hpp"
#include "run/case_run.hpp"
#include "support/approx.hpp"
#include "support/quiet_run.hpp"
#include "support/slab_case.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

struct Parts {
  std::vector<Vec3> contact, wall, drag, pressure_gradient;
};

Parts read_parts(const io::File& file) {
  const io::Group group = file.root().open_group("particles");
  return {io::read_vec3_dataset(group, "contact_force"), io::read_vec3_dataset(group, "wall_force"),
          io::read_vec3_dataset(group, "drag_force"), io::read_vec3_dataset(group, "pressure_gradient_force")};
}

std::filesystem::path run_into(const std::string& name, const std::string& text) {
  const auto directory = std::filesystem::temp_directory_path() / ("freeboard_force_balance_test_" + name);
  std::filesystem::remove_all(directory);
  const casefile::CaseConfig config = casefile::read_case_text(text, name + ".toml");
  REQUIRE(run::run_case(config, testing::quiet_run_options(directory)) == 0);
  return directory;
}

}  // namespace

TEST_CASE("the contact forces of a snapshot sum to the walls' share", "[verification][coupling]") {
  omp_set_num_threads(2);
  const auto directory =
      run_into("falling",
               testing::slab_case_text({"0.01", 800, "0.03"}) +
                   "[output]\nsnapshot_interval = 0.01\ncheckpoint_interval = 0.0\nparticle_forces = true\n");
  const Parts parts = read_parts(io::File::open_read_only(directory / io::particle_snapshot_file_name(1)));
  Vec3 pairs, wall, magnitude;
  std::size_t n_touching = 0, n_on_walls = 0;
  for (std::size_t i = 0; i < parts.contact.size(); ++i) {
    pairs += parts.contact[i] - parts.wall[i];
    wall += parts.wall[i];
    n_touching += norm(parts.contact[i] - parts.wall[i]) > 0.0;
    n_on_walls += norm(parts.wall[i]) > 0.0;
    for (int a = 0; a < 3; ++a) magnitude[a] += std::abs(parts.contact[i][a]);
  }
  INFO("particles touching another: " << n_touching << ", touching a wall: " << n_on_walls);
  CHECK(n_touching > 40);
  CHECK(n_on_walls > 5);
  // The bottom carries the bed: the walls push up.
  CHECK(wall[1] > 0.0);
  // Round-off of 800 sums of a few terms each, against the sum of their sizes.
  for (int a = 0; a < 3; ++a) CHECK(std::abs(pairs[a]) <= 1e-13 * magnitude[a]);
  std::filesystem::remove_all(directory);
}

TEST_CASE("the gas force on a fixed bed balances the pressure drop across the column", "[verification][coupling]") {
  omp_set_num_threads(2);
  const auto directory = run_into("fixed", R"([run]
end_time = 0.01
time_step = 5e-6
[domain]
size = [0.033, 0.06, 0.0096]
gravity = [0.0, 0.0, 0.0]
[flow]
cells = [10, 17, 1]
time_step = 1e-4
[particles]
count = 700
fill_box_min = [0.0, 0.021, 0.0]
fill_box_max = [0.033, 0.035, 0.0096]
fill_jitter = 0.05
[output]
snapshot_interval = 0.01
checkpoint_interval = 0.0
particle_forces = true
[[boundary]]
side = "y-low"
kind = "inflow"
  [[boundary.segment]]
  from = [0.0, 0.0, 0.0]
  to = [0.033, 0.0, 0.0096]
  superficial_velocity = 0.5
[[boundary]]
side = "x-low"
kind = "wall"
slip = "free-slip"
[[boundary]]
side = "x-high"
kind = "wall"
slip = "free-slip"
)");
  const io::File file = io::File::open_read_only(directory / io::particle_snapshot_file_name(1));
  const Parts parts = read_parts(file);
  const io::SnapshotGas gas = io::read_gas_fields(file);
  Vec3 drag, pressure;
  for (std::size_t i = 0; i < parts.drag.size(); ++i) {
    drag += parts.drag[i];
    pressure += parts.pressure_gradient[i];
    CHECK(norm(parts.contact[i]) == 0.0);  // the lattice's gaps keep the particles apart
  }
  const StaggeredGrid& grid = gas.grid;
  double bottom = 0.0, top = 0.0;
  for (int i = 0; i < grid.n_cells[0]; ++i) {
    bottom += gas.state.pressure({i, 0, 0}) / grid.n_cells[0];
    top += gas.state.pressure({i, grid.n_cells[1] - 1, 0}) / grid.n_cells[0];
  }
  const double area = grid.length_along(Axis::x) * grid.length_along(Axis::z);
  const double pressure_drop_force = (bottom - top) * area;
  INFO("drag " << drag[1] << " N, pressure-gradient force " << pressure[1] << " N, (p_bottom - p_top) A "
               << pressure_drop_force << " N");
  CHECK(drag[1] > 0.0);
  CHECK(pressure[1] > 0.0);
  CHECK(drag[1] + pressure[1] == approx(pressure_drop_force, 0.0, 1e-3));
  // Across the slab the gas has no net push: the sideways parts are below 1 % of the vertical one.
  CHECK(std::abs(drag[0] + pressure[0]) < 0.01 * (drag[1] + pressure[1]));
  std::filesystem::remove_all(directory);
}
