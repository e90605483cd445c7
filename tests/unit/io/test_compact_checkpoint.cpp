// Compact checkpoints (io/compact_checkpoint.hpp): what they keep exactly (the solver groups copied
// compressed included), what they round to the nearest float, what they drop, and that no reader
// converts a float dataset silently.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "io/atomic_file.hpp"
#include "io/compact_checkpoint.hpp"
#include "io/dem_checkpoint.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/provenance.hpp"
#include "io_test_support.hpp"

using namespace freeboard;
using freeboard::testing::same_bits;
using freeboard::testing::TemporaryDirectory;

namespace {

const io::RunProvenance test_provenance = testing::provenance_for_tests("[run]\nend_time = 1.0\n", 2);

// Particles with values like a bed's (positions up to 0.5 m, speeds up to a few m/s) whose mantissas use
// every bit of a double, so that rounding to a float changes each of them.
dem::Particles bed_like_particles(std::size_t n) {
  dem::Particles particles = freeboard::testing::awkward_particles(n, true);
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      const double phase = std::sin(1.0 + 7.3 * double(i) + 1.1 * a);
      particles.position[i][a] = 0.25 + 0.2 * phase;
      particles.velocity[i][a] = 1.7 * phase * phase - 0.4;
      particles.angular_velocity[i][a] = -35.0 * phase;
    }
    particles.radius[i] = 6e-4 + 1e-7 * double(i % 3);
  }
  return particles;
}

std::vector<Vec3> rounded_to_float(const std::vector<Vec3>& values) {
  std::vector<Vec3> rounded = values;
  for (Vec3& value : rounded)
    for (int a = 0; a < 3; ++a) {
      // Through a volatile: GCC 12.2's SLP vectorizer drops the double-float-double round trip of
      // this loop at -O2 (0.1 came back unrounded); -fno-tree-slp-vectorize or a store keeps it.
      const volatile float single = static_cast<float>(value[a]);
      value[a] = double(single);
    }
  return rounded;
}

io::TimeLoopState loop_state() {
  io::TimeLoopState loop;
  loop.time = 0.30000000000000004;
  loop.step = 60000;
  loop.n_steps_since_sort = 37;
  loop.counters = {{"gas_frames", 61}, {"forces_are_current", 1}, {"snapshots", 7}};
  return loop;
}

// Two contacts, one with a wall; 1.1e-6 m has no exact float.
std::vector<dem::ContactRecord> test_contacts() {
  return {{0, 1, {{1.1e-6, 0.0, -2e-6}}}, {1, dem::wall_partner(3), {{0.0, 3e-7, 0.0}}}};
}

// A full checkpoint file with contacts, histories, forcing, the neighbour reference and a gas group.
void write_full_checkpoint(const std::filesystem::path& path, const dem::Particles& particles) {
  const std::vector<dem::ContactRecord> contacts = test_contacts();
  const std::vector<float> reference(3 * particles.size(), 0.125f);
  io::write_hdf5_atomically(path, [&](const io::File& file) {
    io::write_run_provenance(file, test_provenance);
    io::write_dem_checkpoint(file, particles, contacts, loop_state(), reference);
    // A stand-in for the gas group: a dataset, an attribute, and a shaped dataset in a subgroup.
    const io::Group gas = file.root().open_group("checkpoint").create_group("gas");
    io::write_dataset(gas, "pressure", std::vector<double>{101325.0, 0.1, -0.0}, {.unit = "Pa", .location = "cell"});
    io::write_int64_attribute(gas, "n_steps", 42);
    io::write_shaped_dataset(gas.create_group("levels"), "void_fraction",
                             std::vector<double>{0.4, 0.45, 1.0, -0.0, 1e-300, 0.999}, std::vector<std::size_t>{2, 3},
                             {.unit = "1", .location = "cell"});
  });
}

}  // namespace

TEST_CASE("a compact checkpoint keeps ids, radii and masses exactly and rounds the kinematics to floats",
          "[unit][io]") {
  const TemporaryDirectory directory("compact_checkpoint_particles");
  const dem::Particles particles = bed_like_particles(1000);
  write_full_checkpoint(directory / "checkpoint.h5", particles);
  io::write_compact_checkpoint(directory / "checkpoint.h5", directory / "compact.h5");

  const io::DemCheckpoint compact = io::read_dem_checkpoint_file(directory / "compact.h5");
  CHECK(compact.is_compact);
  const dem::Particles& read = compact.particles;
  CHECK(same_bits(read.id, particles.id));
  CHECK(same_bits(read.species, particles.species));
  CHECK(same_bits(read.radius, particles.radius));
  CHECK(same_bits(read.mass, particles.mass));
  CHECK(same_bits(read.position, rounded_to_float(particles.position)));
  CHECK(same_bits(read.velocity, rounded_to_float(particles.velocity)));
  CHECK(same_bits(read.angular_velocity, rounded_to_float(particles.angular_velocity)));
  // The rounding did change the values (so the comparison above is not of unrounded copies) by at most
  // half a float's last place, 2^-24 relative.
  CHECK_FALSE(same_bits(read.position, particles.position));
  double largest_relative_change = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (int a = 0; a < 3; ++a)
      largest_relative_change =
          std::max(largest_relative_change,
                   std::abs(read.position[i][a] - particles.position[i][a]) / std::abs(particles.position[i][a]));
  CHECK(largest_relative_change > 0.0);
  CHECK(largest_relative_change <= std::ldexp(1.0, -24));

  // Dropped: forces (zero, and not current), histories, forcing.
  CHECK(read.force == std::vector<Vec3>(particles.size(), Vec3{}));
  CHECK(read.torque == std::vector<Vec3>(particles.size(), Vec3{}));
  CHECK(read.n_history_levels == 0);
  CHECK(read.history.velocity[0].empty());
  CHECK(read.history.acceleration[1].empty());
  CHECK(read.forcing.coefficient.empty());
  // Kept: the contacts, their springs rounded like the kinematics.
  const std::vector<dem::ContactRecord> contacts = test_contacts();
  REQUIRE(compact.contacts.size() == contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    CHECK(compact.contacts[k].first == contacts[k].first);
    CHECK(compact.contacts[k].second == contacts[k].second);
    CHECK(same_bits(std::vector<Vec3>{compact.contacts[k].tangential_displacement},
                    rounded_to_float(std::vector<Vec3>{contacts[k].tangential_displacement})));
  }
  CHECK(compact.contacts[0].tangential_displacement[0] != contacts[0].tangential_displacement[0]);
  // The neighbour list is built around the stored (rounded) positions.
  REQUIRE(compact.neighbour_reference_position.size() == 3 * particles.size());
  CHECK(double(compact.neighbour_reference_position[3 * 7 + 1]) == read.position[7][1]);
}

TEST_CASE("a compact checkpoint keeps the loop state, marks the forces stale and the first gas frame", "[unit][io]") {
  const TemporaryDirectory directory("compact_checkpoint_loop");
  write_full_checkpoint(directory / "checkpoint.h5", bed_like_particles(10));
  io::write_compact_checkpoint(directory / "checkpoint.h5", directory / "compact.h5");
  const io::DemCheckpoint compact = io::read_dem_checkpoint_file(directory / "compact.h5");
  const io::TimeLoopState loop = loop_state();
  CHECK(std::memcmp(&compact.loop.time, &loop.time, sizeof(double)) == 0);
  CHECK(compact.loop.step == loop.step);
  CHECK(compact.loop.n_steps_since_sort == loop.n_steps_since_sort);
  CHECK(compact.loop.counters.at("snapshots") == 7);
  CHECK(compact.loop.counters.at("gas_frames") == 61);
  CHECK(compact.loop.counters.at("first_gas_frame") == 61);  // the frames written so far stay behind
  CHECK(compact.loop.counters.at("forces_are_current") == 0);

  // /run and the solver groups beside the particles are copied unchanged, attributes included.
  const io::File file = io::File::open_read_only(directory / "compact.h5");
  CHECK(io::read_string_dataset(file.root().open_group("run"), "case_text") == test_provenance.case_text);
  const io::Group gas = file.root().open_group("checkpoint").open_group("gas");
  CHECK(same_bits(io::read_double_dataset(gas, "pressure"), std::vector<double>{101325.0, 0.1, -0.0}));
  CHECK(io::read_annotation(gas, "pressure").unit == "Pa");
  CHECK(io::read_int64_attribute(gas, "n_steps") == 42);
  CHECK(same_bits(io::read_shaped_dataset(gas.open_group("levels"), "void_fraction", std::vector<std::size_t>{2, 3}),
                  std::vector<double>{0.4, 0.45, 1.0, -0.0, 1e-300, 0.999}));
}

TEST_CASE("a compact checkpoint is a fraction of the full one, and compacting it again changes nothing", "[unit][io]") {
  const TemporaryDirectory directory("compact_checkpoint_size");
  write_full_checkpoint(directory / "checkpoint.h5", bed_like_particles(20000));
  io::write_compact_checkpoint(directory / "checkpoint.h5", directory / "compact.h5");
  io::write_compact_checkpoint(directory / "compact.h5", directory / "compact_again.h5");
  // 47 doubles per particle in the full file; 9 floats (most of them incompressible mantissas) and
  // four nearly constant arrays in the compact one (two contacts only): a quarter is a loose bound.
  const auto full_bytes = std::filesystem::file_size(directory / "checkpoint.h5");
  const auto compact_bytes = std::filesystem::file_size(directory / "compact.h5");
  UNSCOPED_INFO("full " << full_bytes << " B, compact " << compact_bytes << " B");
  CHECK(compact_bytes < full_bytes / 4);
  const io::DemCheckpoint once = io::read_dem_checkpoint_file(directory / "compact.h5");
  const io::DemCheckpoint twice = io::read_dem_checkpoint_file(directory / "compact_again.h5");
  CHECK(same_bits(twice.particles.position, once.particles.position));
  CHECK(same_bits(twice.particles.angular_velocity, once.particles.angular_velocity));
  CHECK(twice.loop.counters == once.loop.counters);
}

TEST_CASE("single-precision datasets are read only by their own reader", "[unit][io]") {
  const TemporaryDirectory directory("single_precision_reader");
  const auto path = directory / "values.h5";
  const std::vector<Vec3> values = {{{0.1, -2.5, 1e-3}}, {{3.0, 0.0, -0.0}}};
  io::write_hdf5_atomically(path, [&](const io::File& file) {
    io::write_single_precision_dataset(file.root(), "single", values, {.unit = "m", .location = "particle"});
    io::write_dataset(file.root(), "double", values, {.unit = "m", .location = "particle"});
  });
  const io::File file = io::File::open_read_only(path);
  CHECK(same_bits(io::read_single_precision_vec3_dataset(file.root(), "single"), rounded_to_float(values)));
  CHECK_THROWS_WITH(io::read_vec3_dataset(file.root(), "single"),
                    Catch::Contains("/single") && Catch::Contains("expected"));
  CHECK_THROWS_WITH(io::read_single_precision_vec3_dataset(file.root(), "double"),
                    Catch::Contains("/double") && Catch::Contains("expected"));
}
