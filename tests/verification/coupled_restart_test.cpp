// A coupled run stopped and resumed from its checkpoint ends in bitwise the same state as an
// uninterrupted run: a run stopped and resumed gives bitwise the same state.
//
// A small slab with the default boundaries (distributor at U_mf, the 9.84 mm jet on from t = 0, so
// that particles fall, collide and re-sort) runs 200 gas steps of 20 DEM steps on two threads in one
// go, and again as 80 steps (--max-steps), a resume for 70 more, and a resume to the end. The two
// final checkpoints must agree in every particle array (slot order, forces, Adams-Bashforth
// histories, gas forcing), every contact spring, every gas field with its ghosts and time levels, and
// the two tracers (a jet and a pulse) with their carrier density and budget, and the running sums of
// the time averages (from 5 ms, so they span both resumes) and the bubble tracks: memcmp, no tolerance,
// because the restart must reproduce the arithmetic exactly. The probe logs (two particles, two
// points, every 0.3 ms), given a complete and a cut-off row after the first checkpoint as a killed run
// leaves them, must come out byte for byte those of the run in one go.
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "run/case_run.hpp"
#include "run/simulation.hpp"
#include "casefile/case_config.hpp"
#include "io/dem_checkpoint.hpp"
#include "io/average_fields.hpp"
#include "io/bubble_checkpoint.hpp"
#include "io/gas_checkpoint.hpp"
#include "io/tracer_checkpoint.hpp"
#include "support/same_bytes.hpp"
#include "support/slab_case.hpp"

using namespace freeboard;
using testing::same_bytes;

namespace {

const std::string case_text = testing::slab_case_text({"0.02", 800, "0.03"}) + R"(
[neighbour]
sort_interval = 50
[output]
snapshot_interval = 0.002
checkpoint_interval = 0.0
[averages]
start_time = 0.005
[bubbles]
interval = 0.001
[[tracer]]
name = "jet"
  [[tracer.injection]]
  from = [0.0116, 0.0, 0.0]
  to = [0.0214, 0.0, 0.0096]
[[tracer]]
name = "pulse"
initial_mass_fraction = 0.5
  [[tracer.injection]]
  from = [0.0, 0.0, 0.0]
  to = [0.033, 0.0, 0.0096]
  start_time = 0.005
  stop_time = 0.0075
[probes]
interval = 0.0003
[[particle_probe]]
id = 17
[[particle_probe]]
id = 640
[[point_probe]]
name = "jet"
position = [0.0165, 0.005, 0.0048]
[[point_probe]]
name = "freeboard"
position = [0.0165, 0.05, 0.0048]
)";

std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// What a run killed after its checkpoint leaves in a log: a complete row of a later step and a row cut
// off mid-line, which the resume must cut back.
void append_rows_after_checkpoint(const std::filesystem::path& path) {
  std::ofstream log(path, std::ios::app | std::ios::binary);
  log << "0.0084000000000000001,84,after,the,checkpoint\n0.00870000000000000";
}

int run_segment(const casefile::CaseConfig& config, const std::filesystem::path& out, bool resume,
                std::int64_t max_steps) {
  run::RunOptions options{out, 2, true, "coupled_restart_test", resume, max_steps, {}};
  return run::run_case(config, options);
}

}  // namespace

TEST_CASE("a coupled run stopped and resumed twice continues bit for bit", "[coupling][verification][restart]") {
  omp_set_num_threads(2);
  const casefile::CaseConfig config = casefile::read_case_text(case_text, "coupled_restart_test.toml");
  const auto base = std::filesystem::temp_directory_path() / "freeboard_coupled_restart_test";
  std::filesystem::remove_all(base);
  REQUIRE(run_segment(config, base / "whole", false, 0) == 0);
  REQUIRE(run_segment(config, base / "pieces", false, 80) == 0);
  for (const char* log : {"probe_particles.csv", "probe_points.csv"})
    append_rows_after_checkpoint(base / "pieces" / log);
  REQUIRE(run_segment(config, base / "pieces", true, 70) == 0);
  REQUIRE(run_segment(config, base / "pieces", true, 0) == 0);

  const io::File whole_file = io::File::open_read_only(base / "whole" / "checkpoint.h5");
  const io::File pieces_file = io::File::open_read_only(base / "pieces" / "checkpoint.h5");
  const io::DemCheckpoint whole = io::read_dem_checkpoint(whole_file);
  const io::DemCheckpoint pieces = io::read_dem_checkpoint(pieces_file);
  CHECK(whole.loop.step == 4000);
  CHECK(pieces.loop.step == whole.loop.step);
  CHECK(std::memcmp(&pieces.loop.time, &whole.loop.time, sizeof(double)) == 0);
  CHECK(pieces.loop.counters == whole.loop.counters);
  const dem::Particles& a = whole.particles;
  const dem::Particles& b = pieces.particles;
  CHECK(same_bytes(a.id, b.id));
  CHECK(same_bytes(a.position, b.position));
  CHECK(same_bytes(a.velocity, b.velocity));
  CHECK(same_bytes(a.angular_velocity, b.angular_velocity));
  CHECK(same_bytes(a.force, b.force));
  CHECK(same_bytes(a.torque, b.torque));
  for (int level = 0; level < 2; ++level) {
    CHECK(same_bytes(a.history.velocity[level], b.history.velocity[level]));
    CHECK(same_bytes(a.history.acceleration[level], b.history.acceleration[level]));
    CHECK(same_bytes(a.history.angular_acceleration[level], b.history.angular_acceleration[level]));
  }
  REQUIRE(a.forcing.coefficient.size() == a.size());
  CHECK(same_bytes(a.forcing.coefficient, b.forcing.coefficient));
  CHECK(same_bytes(a.forcing.velocity, b.forcing.velocity));
  CHECK(same_bytes(a.forcing.force, b.forcing.force));
  REQUIRE(whole.contacts.size() == pieces.contacts.size());
  CHECK(whole.contacts.size() > 10);  // particles touch: their springs are part of the comparison
  for (std::size_t k = 0; k < whole.contacts.size(); ++k) {
    CHECK(whole.contacts[k].first == pieces.contacts[k].first);
    CHECK(whole.contacts[k].second == pieces.contacts[k].second);
    CHECK(std::memcmp(&whole.contacts[k].tangential_displacement, &pieces.contacts[k].tangential_displacement,
                      sizeof(Vec3)) == 0);
  }

  const StaggeredGrid grid = run::gas_grid_from(config);
  const flow::FlowState gas_a = io::read_gas_checkpoint(whole_file.root().open_group("checkpoint"), grid);
  const flow::FlowState gas_b = io::read_gas_checkpoint(pieces_file.root().open_group("checkpoint"), grid);
  CHECK(gas_a.n_steps == 200);
  CHECK(gas_b.n_steps == gas_a.n_steps);
  CHECK(same_bytes(gas_a.pressure.values, gas_b.pressure.values));
  CHECK(same_bytes(gas_a.density.values, gas_b.density.values));
  CHECK(same_bytes(gas_a.void_fraction.values, gas_b.void_fraction.values));
  CHECK(same_bytes(gas_a.void_density.values, gas_b.void_density.values));
  CHECK(same_bytes(gas_a.previous_void_density.values, gas_b.previous_void_density.values));
  CHECK(same_bytes(gas_a.before_previous_void_density.values, gas_b.before_previous_void_density.values));
  for (const Axis axis : all_axes) {
    CHECK(same_bytes(gas_a.velocity[axis].values, gas_b.velocity[axis].values));
    CHECK(same_bytes(gas_a.mass_flux[axis].values, gas_b.mass_flux[axis].values));
    CHECK(same_bytes(gas_a.previous_velocity[axis].values, gas_b.previous_velocity[axis].values));
    CHECK(same_bytes(gas_a.before_previous_velocity[axis].values, gas_b.before_previous_velocity[axis].values));
  }
  const std::vector<std::string> names = {"jet", "pulse"};
  const scalar::TracerCheckpoint tracers_a =
      io::read_tracer_checkpoint(whole_file.root().open_group("checkpoint"), names);
  const scalar::TracerCheckpoint tracers_b =
      io::read_tracer_checkpoint(pieces_file.root().open_group("checkpoint"), names);
  CHECK(tracers_b.n_steps == 200);
  CHECK(same_bytes(tracers_a.carrier_density, tracers_b.carrier_density));
  for (std::size_t k = 0; k < names.size(); ++k)
    CHECK(same_bytes(tracers_a.mass_fraction[k], tracers_b.mass_fraction[k]));
  CHECK(same_bytes(tracers_a.injected, tracers_b.injected));
  CHECK(same_bytes(tracers_a.outflow, tracers_b.outflow));
  CHECK(tracers_a.injected.at(0) > 0.0);  // the jet tracer came in: its transport is part of the comparison

  const diagnostics::TimeAverageSums sums_a = io::read_average_checkpoint(whole_file.root().open_group("checkpoint"));
  const diagnostics::TimeAverageSums sums_b = io::read_average_checkpoint(pieces_file.root().open_group("checkpoint"));
  CHECK(sums_a.n_samples == 150);
  CHECK(sums_b.n_samples == sums_a.n_samples);
  CHECK(std::memcmp(&sums_a.sampled_time, &sums_b.sampled_time, sizeof(double)) == 0);
  CHECK(same_bytes(sums_a.void_fraction, sums_b.void_fraction));
  CHECK(same_bytes(sums_a.interstitial_velocity, sums_b.interstitial_velocity));
  CHECK(same_bytes(sums_a.superficial_velocity, sums_b.superficial_velocity));
  CHECK(same_bytes(sums_a.particle_momentum, sums_b.particle_momentum));
  CHECK(same_bytes(sums_a.particle_volume, sums_b.particle_volume));
  CHECK(std::filesystem::exists(base / "pieces" / "averages.h5"));

  const auto tracks_a = io::read_bubble_checkpoint(whole_file.root().open_group("checkpoint"));
  const auto tracks_b = io::read_bubble_checkpoint(pieces_file.root().open_group("checkpoint"));
  REQUIRE(tracks_a.size() == tracks_b.size());
  for (std::size_t t = 0; t < tracks_a.size(); ++t) {
    CHECK(tracks_a[t].is_open == tracks_b[t].is_open);
    CHECK(same_bytes(tracks_a[t].times, tracks_b[t].times));
    REQUIRE(tracks_a[t].states.size() == tracks_b[t].states.size());
    for (std::size_t k = 0; k < tracks_a[t].states.size(); ++k)
      CHECK(std::memcmp(&tracks_a[t].states[k].centroid, &tracks_b[t].states[k].centroid, sizeof(Vec3)) == 0);
  }
  UNSCOPED_INFO("bubble tracks: " << tracks_a.size());

  // The probe logs, resumed twice and cut back once, are those of the run in one go, byte for byte.
  for (const char* log : {"probe_particles.csv", "probe_points.csv"}) {
    INFO(log);
    const std::string whole_log = text_of(base / "whole" / log);
    CHECK(std::count(whole_log.begin(), whole_log.end(), '\n') == 1 + 2 * 67);  // t = 0 and 66 multiples of 0.3 ms
    CHECK(text_of(base / "pieces" / log) == whole_log);
  }

  // The gas moved: the comparison is not of two states at rest.
  double largest_speed = 0.0;
  for (double u : gas_a.velocity[Axis::y].values) largest_speed = std::max(largest_speed, std::abs(u));
  CHECK(largest_speed > 1.0);
  std::filesystem::remove_all(base);
}
