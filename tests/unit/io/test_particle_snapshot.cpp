// Particle snapshots: exact round trip, id order whatever the slot order, units on every dataset.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/particle_snapshot.hpp"
#include "io_test_support.hpp"

using namespace freeboard;
using freeboard::testing::TemporaryDirectory;

namespace {

const io::RunProvenance test_provenance = testing::provenance_for_tests("[run]\n", 1);

// The same particles with slot k moved to slot order[k] (what a re-sort by cell does).
dem::Particles reordered(const dem::Particles& particles, const std::vector<std::size_t>& order) {
  dem::Particles result;
  for (const std::size_t slot : order) {
    result.id.push_back(particles.id[slot]);
    result.species.push_back(particles.species[slot]);
    result.radius.push_back(particles.radius[slot]);
    result.mass.push_back(particles.mass[slot]);
    result.position.push_back(particles.position[slot]);
    result.velocity.push_back(particles.velocity[slot]);
    result.angular_velocity.push_back(particles.angular_velocity[slot]);
    result.force.push_back(particles.force[slot]);
    result.torque.push_back(particles.torque[slot]);
  }
  return result;
}

void check_same_state(const dem::Particles& read, const dem::Particles& expected) {
  CHECK(read.id == expected.id);
  CHECK(read.species == expected.species);
  CHECK(read.radius == expected.radius);
  CHECK(read.position == expected.position);
  CHECK(read.velocity == expected.velocity);
  CHECK(read.angular_velocity == expected.angular_velocity);
}

}  // namespace

TEST_CASE("a particle snapshot reads back exactly, with time and step", "[unit][io]") {
  const TemporaryDirectory directory("snapshot_round_trip");
  const auto path = directory / io::particle_snapshot_file_name(42);
  dem::Particles particles = freeboard::testing::ordinary_particles(17);  // ids already in slot order
  // Each particle its own density (mass), species 0 and 1, two of them frozen: a bed of a mixture.
  for (std::size_t k = 0; k < particles.size(); ++k) particles.mass[k] = 1.3e-6 * (1.0 + 0.01 * double(k));
  particles.freeze(3);
  particles.freeze(11);
  io::write_particle_snapshot(path, particles, 0.125, 1250, test_provenance);

  const io::ParticleSnapshot snapshot = io::read_particle_snapshot(path);
  CHECK(snapshot.time == 0.125);
  CHECK(snapshot.step == 1250);
  check_same_state(snapshot.particles, particles);
  CHECK(snapshot.has_mass);
  CHECK(snapshot.particles.mass == particles.mass);
  CHECK(snapshot.particles.frozen == particles.frozen);
  // Force and torque are not stored: sized to the count and zero, history empty.
  CHECK(snapshot.particles.force == std::vector<Vec3>(17, Vec3{}));
  CHECK(snapshot.particles.torque == std::vector<Vec3>(17, Vec3{}));
  CHECK(snapshot.particles.history.velocity[0].empty());
  CHECK(snapshot.particles.n_history_levels == 0);
}

TEST_CASE("a snapshot is written in id order whatever the slot order", "[unit][io]") {
  const TemporaryDirectory directory("snapshot_id_order");
  const std::size_t n = 23;
  const dem::Particles sorted = freeboard::testing::ordinary_particles(n);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::reverse(order.begin(), order.begin() + 11);
  std::rotate(order.begin(), order.begin() + 5, order.end());
  const dem::Particles permuted = reordered(sorted, order);
  REQUIRE_FALSE(std::is_sorted(permuted.id.begin(), permuted.id.end()));

  io::write_particle_snapshot(directory / "sorted.h5", sorted, 1.0, 10, test_provenance);
  io::write_particle_snapshot(directory / "permuted.h5", permuted, 1.0, 10, test_provenance);
  const dem::Particles from_sorted = io::read_particle_snapshot(directory / "sorted.h5").particles;
  const dem::Particles from_permuted = io::read_particle_snapshot(directory / "permuted.h5").particles;
  check_same_state(from_sorted, sorted);
  check_same_state(from_permuted, sorted);
}

TEST_CASE("a snapshot of scrambled, non-contiguous ids keeps every value bit for bit", "[unit][io]") {
  const TemporaryDirectory directory("snapshot_awkward");
  const std::size_t n = 13;
  const dem::Particles particles = freeboard::testing::awkward_particles(n, false);
  io::write_particle_snapshot(directory / "awkward.h5", particles, -0.0, 0, test_provenance);
  const io::ParticleSnapshot snapshot = io::read_particle_snapshot(directory / "awkward.h5");
  CHECK(std::signbit(snapshot.time));

  std::vector<std::size_t> by_id(n);
  std::iota(by_id.begin(), by_id.end(), std::size_t(0));
  std::sort(by_id.begin(), by_id.end(),
            [&](std::size_t a, std::size_t b) { return particles.id[a] < particles.id[b]; });
  const dem::Particles expected = reordered(particles, by_id);
  CHECK(snapshot.particles.id == expected.id);
  CHECK(snapshot.particles.species == expected.species);
  CHECK(freeboard::testing::same_bits(snapshot.particles.radius, expected.radius));
  CHECK(freeboard::testing::same_bits(snapshot.particles.position, expected.position));
  CHECK(freeboard::testing::same_bits(snapshot.particles.velocity, expected.velocity));
  CHECK(freeboard::testing::same_bits(snapshot.particles.angular_velocity, expected.angular_velocity));
}

TEST_CASE("an empty particle set makes a valid snapshot", "[unit][io]") {
  const TemporaryDirectory directory("snapshot_empty");
  io::write_particle_snapshot(directory / "empty.h5", dem::Particles{}, 0.0, 0, test_provenance);
  const io::ParticleSnapshot snapshot = io::read_particle_snapshot(directory / "empty.h5");
  CHECK(snapshot.particles.size() == 0);
  CHECK(snapshot.particles.mass.empty());
}

TEST_CASE("a snapshot has /particles attributes, /run, and a unit and location on every dataset", "[unit][io]") {
  const TemporaryDirectory directory("snapshot_annotations");
  const auto path = directory / "snapshot.h5";
  io::write_particle_snapshot(path, freeboard::testing::ordinary_particles(4), 2.5, 7, test_provenance);
  const io::File file = io::File::open_read_only(path);

  const freeboard::testing::DatasetAnnotationCheck check = freeboard::testing::check_dataset_annotations(file);
  CHECK(check.n_datasets == 10);  // /run/case_text and nine per-particle datasets
  CHECK(check.missing.empty());
  for (const std::string& missing : check.missing) {
    UNSCOPED_INFO("missing attribute: " << missing);
  }

  const io::Group particles = file.root().open_group("particles");
  CHECK(io::read_int64_attribute(particles, "count") == 4);
  CHECK(io::read_int64_attribute(particles, "step") == 7);
  CHECK(io::read_double_attribute(particles, "time") == 2.5);
  for (const char* name : {"id", "species", "radius", "position", "velocity", "angular_velocity"}) {
    CHECK(io::read_annotation(particles, name).location == "particle");
  }
  CHECK(io::read_annotation(particles, "radius").unit == "m");
  CHECK(io::read_annotation(particles, "position").unit == "m");
  CHECK(io::read_annotation(particles, "velocity").unit == "m/s");
  CHECK(io::read_annotation(particles, "angular_velocity").unit == "rad/s");
  CHECK(io::read_annotation(particles, "id").unit == "1");
  CHECK(file.root().has("run"));
}

TEST_CASE("a snapshot whose datasets disagree with count is an IoError", "[unit][io]") {
  const TemporaryDirectory directory("snapshot_inconsistent");
  const auto path = directory / "bad.h5";
  {
    const io::File file = io::File::create(path);
    const io::Group group = file.root().create_group("particles");
    io::write_double_attribute(group, "time", 0.0);
    io::write_int64_attribute(group, "step", 0);
    io::write_int64_attribute(group, "count", 3);
    const io::Annotation annotation{.unit = "1", .location = "particle"};
    io::write_dataset(group, "id", std::vector<std::uint32_t>{1, 2}, annotation);
    io::write_dataset(group, "species", std::vector<std::uint16_t>{0, 0}, annotation);
    io::write_dataset(group, "radius", std::vector<double>{1.0, 1.0}, annotation);
    io::write_dataset(group, "position", std::vector<Vec3>(2), annotation);
    io::write_dataset(group, "velocity", std::vector<Vec3>(2), annotation);
    io::write_dataset(group, "angular_velocity", std::vector<Vec3>(2), annotation);
  }
  CHECK_THROWS_WITH(io::read_particle_snapshot(path), Catch::Contains("/particles/id") && Catch::Contains("count = 3"));
}

TEST_CASE("snapshot file names carry the zero-padded output number", "[unit][io]") {
  CHECK(io::particle_snapshot_file_name(0) == "particles_000000.h5");
  CHECK(io::particle_snapshot_file_name(42) == "particles_000042.h5");
  CHECK(io::particle_snapshot_file_name(1234567) == "particles_1234567.h5");
}
