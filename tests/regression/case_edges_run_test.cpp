// Runs at the edges of the case format: a tall column of beads runs in bounded memory (the DEM cell
// bins follow the particles, not the box), and the first gas frame shows the initial gas state the
// case asks for (flow.initial_velocity, flow.initial_pressure).
#include <omp.h>
#include <sys/resource.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "casefile/case_config.hpp"
#include "io/gas_fields.hpp"
#include "io/hdf5_file.hpp"
#include "run/case_run.hpp"
#include "support/quiet_run.hpp"
#include "support/slab_case.hpp"

using namespace freeboard;

TEST_CASE("a 1 x 17 x 1 m column of 1.2 mm beads runs a few steps in bounded memory", "[regression][run]") {
  omp_set_num_threads(1);
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_column_test";
  std::filesystem::remove_all(directory);
  // 5.7e9 lattice cells of the neighbour cutoff: binned over the box they took 23 GB.
  const casefile::CaseConfig config = casefile::read_case_text(
      "[run]\nmodel = \"dem\"\nend_time = 1e-5\n[domain]\nsize = [1.0, 17.0, 1.0]\n"
      "[particles]\ncount = 1000\nfill_box_max = [0.02, 0.02, 0.02]\n"
      "[output]\nsnapshot_interval = 0.0\ncheckpoint_interval = 0.0\n",
      "column.toml");
  CHECK(run::run_case(config, testing::quiet_run_options(directory)) == 0);
  CHECK(std::filesystem::exists(directory / "final.h5"));
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  // ru_maxrss is in kB: the whole test process, under 0.5 GB (about 20 MB measured for the run alone).
  CHECK(usage.ru_maxrss < 512 * 1024);
  std::filesystem::remove_all(directory);
}

TEST_CASE("the first gas frame shows flow.initial_velocity and flow.initial_pressure", "[regression][run]") {
  omp_set_num_threads(1);
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_initial_gas_test";
  std::filesystem::remove_all(directory);
  // The keys go into the slab's own [flow] table (a second [flow] header would be a TOML error).
  std::string merged = testing::slab_case_text({"2e-4", 100, "0.01"});
  merged.replace(merged.find("time_step = 1e-4\n[particles]"), std::string("time_step = 1e-4\n").size(),
                 "time_step = 1e-4\ninitial_velocity = [0.25, 0.4, 0.0]\ninitial_pressure = 150000.0\n");
  // A closed top, so that the uniform 1.5 bar is a state the box can hold (an outlet would hold 1 atm).
  merged +=
      "[output]\ngas_frame_interval = 1e-4\nsnapshot_interval = 0.0\n"
      "[[boundary]]\nside = \"y-high\"\nkind = \"wall\"\n";
  const casefile::CaseConfig config = casefile::read_case_text(merged, "initial.toml");
  REQUIRE(run::run_case(config, testing::quiet_run_options(directory)) == 0);
  const io::SnapshotGas first = io::read_gas_fields(io::File::open_read_only(directory / io::gas_frame_file_name(0)));
  CHECK(first.state.time == 0.0);
  const Index3 cells = first.grid.n_cells;
  int n_checked = 0;
  for (int i = 0; i < cells[0]; ++i)
    for (int j = 0; j < cells[1]; ++j) {
      CHECK(first.state.pressure({i, j, 0}) == 150000.0);
      // Interior faces only: the side walls hold u_x = 0, the distributor and the outlet their own.
      if (i > 0) CHECK(first.state.velocity[Axis::x]({i, j, 0}) == 0.25);
      if (j > 0) CHECK(first.state.velocity[Axis::y]({i, j, 0}) == 0.4);
      ++n_checked;
    }
  CHECK(n_checked == 170);
  // The walls keep their boundary condition.
  CHECK(first.state.velocity[Axis::x]({0, 5, 0}) == 0.0);
  CHECK(first.state.velocity[Axis::z]({3, 5, 0}) == 0.0);
  // A gas step later the box is still near 1.5 bar: the start was a pressure the run carried on from.
  const io::SnapshotGas second = io::read_gas_fields(io::File::open_read_only(directory / io::gas_frame_file_name(1)));
  CHECK(second.state.time == Approx(1e-4));
  CHECK(second.state.pressure({4, cells[1] - 1, 0}) == Approx(150000.0).epsilon(0.01));
  std::filesystem::remove_all(directory);
}
