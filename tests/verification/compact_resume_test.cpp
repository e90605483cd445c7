// A run carried to another checkout by its compact checkpoint (io/compact_checkpoint.hpp) continues the
// same physical state: the resumed solver holds the rounded particles and springs, the exact gas,
// tracers, averages and bubble tracks, and a gas forcing recomputed from that gas; its outputs continue the numbering, and
// the snapshot analyses read them from where they start.
//
// The slab of coupled_restart_test.cpp (800 particles, jet, two tracers) runs 200 gas steps in one go,
// and 100 steps followed by a compact checkpoint copied alone into a new directory and resumed there.
#include <omp.h>

#include <cmath>
#include <filesystem>

#include <catch2/catch.hpp>

#include "run/case_run.hpp"
#include "run/run_checkpoint.hpp"
#include "run/simulation.hpp"
#include "analyse/snapshot_series.hpp"
#include "casefile/case_config.hpp"
#include "io/compact_checkpoint.hpp"
#include "io/dem_checkpoint.hpp"
#include "io/gas_fields.hpp"
#include "io/particle_snapshot.hpp"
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
gas_frame_interval = 0.001
[averages]
start_time = 0.005
[bubbles]
interval = 0.001
[[tracer]]
name = "jet"
  [[tracer.injection]]
  from = [0.0116, 0.0, 0.0]
  to = [0.0214, 0.0, 0.0096]
)";

int run_segment(const casefile::CaseConfig& config, const std::filesystem::path& out, bool resume,
                std::int64_t max_steps) {
  run::RunOptions options{out, 2, true, "compact_resume_test", resume, max_steps, {}};
  return run::run_case(config, options);
}

double mean_height(const dem::Particles& particles) {
  double sum = 0.0;
  for (const Vec3& x : particles.position) sum += x[1];
  return sum / double(particles.size());
}

double kinetic_energy(const dem::Particles& particles) {
  double sum = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    sum += 0.5 * particles.mass[i] * dot(particles.velocity[i], particles.velocity[i]);
  return sum;
}

}  // namespace

TEST_CASE("a run resumed from its compact checkpoint continues the same state", "[coupling][verification][restart]") {
  omp_set_num_threads(2);
  const casefile::CaseConfig config = casefile::read_case_text(case_text, "compact_resume_test.toml");
  const auto base = std::filesystem::temp_directory_path() / "freeboard_compact_resume_test";
  std::filesystem::remove_all(base);
  REQUIRE(run_segment(config, base / "whole", false, 0) == 0);
  REQUIRE(run_segment(config, base / "half", false, 100) == 0);
  std::filesystem::create_directories(base / "carried");
  io::write_compact_checkpoint(base / "half" / "checkpoint.h5", base / "carried" / "checkpoint.h5");

  {  // the resumed solver holds the rounded particles, the exact gas and a recomputed forcing
    const run::ResumedRun exact = run::resume_from_checkpoint(base / "half" / "checkpoint.h5", config);
    const run::ResumedRun carried = run::resume_from_checkpoint(base / "carried" / "checkpoint.h5", config);
    CHECK_FALSE(exact.is_from_compact_checkpoint);
    CHECK(carried.is_from_compact_checkpoint);
    const dem::Particles& a = exact.simulation->dem().particles();
    const dem::Particles& b = carried.simulation->dem().particles();
    REQUIRE(a.size() == b.size());
    CHECK(same_bytes(a.id, b.id));
    for (std::size_t i = 0; i < a.size(); ++i)
      for (int axis = 0; axis < 3; ++axis) {
        CHECK(b.position[i][axis] == double(float(a.position[i][axis])));
        CHECK(b.velocity[i][axis] == double(float(a.velocity[i][axis])));
        CHECK(b.angular_velocity[i][axis] == double(float(a.angular_velocity[i][axis])));
      }
    CHECK(b.n_history_levels == 0);  // Adams-Bashforth starts afresh, as at t = 0
    CHECK_FALSE(carried.simulation->dem().forces_are_current());
    CHECK(
        same_bytes(exact.simulation->gas().state().pressure.values, carried.simulation->gas().state().pressure.values));
    CHECK(same_bytes(exact.simulation->gas().state().velocity[Axis::y].values,
                     carried.simulation->gas().state().velocity[Axis::y].values));
    // The forcing comes from the same gas at positions and velocities changed by at most 2^-24
    // relative; the drag law and the interpolation are smooth, so the forcing differs by a few times
    // that. Without the recomputation it would be missing (or the gas at rest's, off by order one).
    REQUIRE(b.forcing.coefficient.size() == b.size());
    double largest_coefficient = 0.0, largest_difference = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      largest_coefficient = std::max(largest_coefficient, std::abs(a.forcing.coefficient[i]));
      largest_difference = std::max(largest_difference, std::abs(a.forcing.coefficient[i] - b.forcing.coefficient[i]));
      for (int axis = 0; axis < 3; ++axis)
        CHECK(std::abs(a.forcing.velocity[i][axis] - b.forcing.velocity[i][axis]) <=
              1e-5 * (1.0 + std::abs(a.forcing.velocity[i][axis])));
    }
    CHECK(largest_coefficient > 0.0);
    CHECK(largest_difference <= 1e-5 * largest_coefficient);
  }

  {  // it runs to the end beside the uninterrupted run, numbering its outputs on
    REQUIRE(run_segment(config, base / "carried", true, 0) == 0);
    const io::DemCheckpoint whole = io::read_dem_checkpoint_file(base / "whole" / "checkpoint.h5");
    const io::DemCheckpoint carried = io::read_dem_checkpoint_file(base / "carried" / "checkpoint.h5");
    CHECK(carried.loop.step == whole.loop.step);
    CHECK(carried.loop.counters.at("gas_frames") == whole.loop.counters.at("gas_frames"));
    CHECK(carried.loop.counters.at("first_gas_frame") == 11);  // frames 0..10, to t = 10 ms, stayed behind
    // The two runs are the same bed 10 ms after the perturbation of the resume (floats and a
    // first-order start of the integrator): measured, the mean heights differ by 0.02 um and the
    // kinetic energies by 4e-3 (the particles are still landing on the distributor, where the
    // perturbation grows fastest). Resetting the tangential springs instead of keeping them gave
    // 0.16 um and 6e-3: the 0.1 um bound on the height separates a faithful resume from that, and
    // the energy bound catches a grossly wrong one (the velocities themselves are checked exactly above).
    const double height_difference = std::abs(mean_height(carried.particles) - mean_height(whole.particles));
    const double energy_whole = kinetic_energy(whole.particles);
    UNSCOPED_INFO("mean height difference " << height_difference << " m, kinetic energy " << energy_whole << " J vs "
                                            << kinetic_energy(carried.particles) << " J");
    CHECK(height_difference < 0.1e-6);
    CHECK(std::abs(kinetic_energy(carried.particles) - energy_whole) < 1e-2 * energy_whole);

    // The analyses of the carried directory start at its first frame and first snapshot.
    const analyse::SnapshotSeries frames =
        analyse::read_snapshot_series(base / "carried", "test", analyse::SeriesSource::gas_frames_if_any);
    REQUIRE(frames.is_gas_frames);
    CHECK(frames.paths.front().filename() == io::gas_frame_file_name(11));
    CHECK(frames.paths.back().filename() == io::gas_frame_file_name(20));
    const analyse::SnapshotSeries snapshots = analyse::read_snapshot_series(base / "carried", "test");
    CHECK(snapshots.paths.front().filename() == io::particle_snapshot_file_name(6));
  }
  std::filesystem::remove_all(base);
}
