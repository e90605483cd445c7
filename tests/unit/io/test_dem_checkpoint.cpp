// DEM checkpoints: every array, contact record and counter comes back bit for bit, in slot order.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>

#include "io/atomic_file.hpp"
#include "io/dem_checkpoint.hpp"
#include "io/hdf5_dataset.hpp"
#include "io_test_support.hpp"

using namespace freeboard;
using freeboard::testing::same_bits;
using freeboard::testing::TemporaryDirectory;

namespace {

const io::RunProvenance test_provenance = testing::provenance_for_tests("[run]\nend_time = 1.0\n", 2);

std::vector<dem::ContactRecord> awkward_contacts() {
  return {{3, 10, freeboard::testing::awkward_vec3(0)},
          {10, 3, freeboard::testing::awkward_vec3(1)},
          {0, dem::wall_partner(0), freeboard::testing::awkward_vec3(2)},
          {4294967040u - 1, dem::wall_partner(5), freeboard::testing::awkward_vec3(3)}};
}

io::TimeLoopState awkward_loop_state() {
  io::TimeLoopState loop;
  loop.time = 0.30000000000000004;  // 0.1 + 0.2: the last bit matters for the next output time
  loop.step = 123456789012LL;
  loop.n_steps_since_sort = 37;
  loop.counters = {{"outputs_written", 12}, {"checkpoints_written", 3}, {"negative", -5}, {"", 0}};
  return loop;
}

void check_same_bits(const dem::Particles& read, const dem::Particles& written) {
  CHECK(same_bits(read.id, written.id));
  CHECK(same_bits(read.species, written.species));
  CHECK(same_bits(read.radius, written.radius));
  CHECK(same_bits(read.mass, written.mass));
  CHECK(read.frozen == written.frozen);
  CHECK(same_bits(read.position, written.position));
  CHECK(same_bits(read.velocity, written.velocity));
  CHECK(same_bits(read.angular_velocity, written.angular_velocity));
  CHECK(same_bits(read.force, written.force));
  CHECK(same_bits(read.torque, written.torque));
  for (int level = 0; level < 2; ++level) {
    CHECK(same_bits(read.history.velocity[level], written.history.velocity[level]));
    CHECK(same_bits(read.history.acceleration[level], written.history.acceleration[level]));
    CHECK(same_bits(read.history.angular_acceleration[level], written.history.angular_acceleration[level]));
  }
  CHECK(read.n_history_levels == written.n_history_levels);
  CHECK(same_bits(read.forcing.coefficient, written.forcing.coefficient));
  CHECK(same_bits(read.forcing.velocity, written.forcing.velocity));
  CHECK(same_bits(read.forcing.force, written.forcing.force));
}

}  // namespace

TEST_CASE("a DEM checkpoint restores every particle array bit for bit, in slot order", "[unit][io]") {
  const TemporaryDirectory directory("checkpoint_particles");
  const auto path = directory / "checkpoint.h5";
  const dem::Particles particles = freeboard::testing::awkward_particles(19, true);
  REQUIRE_FALSE(std::is_sorted(particles.id.begin(), particles.id.end()));
  io::write_dem_checkpoint_file(path, particles, {}, awkward_loop_state(), test_provenance);

  const io::DemCheckpoint checkpoint = io::read_dem_checkpoint_file(path);
  check_same_bits(checkpoint.particles, particles);
  CHECK(checkpoint.contacts.empty());
}

TEST_CASE("a DEM checkpoint keeps the frozen flags, and writes none for a bed without frozen particles", "[unit][io]") {
  const TemporaryDirectory directory("checkpoint_frozen");
  dem::Particles particles = freeboard::testing::awkward_particles(7, true);
  io::write_dem_checkpoint_file(directory / "free.h5", particles, {}, awkward_loop_state(), test_provenance);
  CHECK_FALSE(io::File::open_read_only(directory / "free.h5")
                  .root()
                  .open_group("checkpoint")
                  .open_group("particles")
                  .has("frozen"));
  particles.frozen.assign(7, 0);
  particles.frozen[2] = 1;
  io::write_dem_checkpoint_file(directory / "frozen.h5", particles, {}, awkward_loop_state(), test_provenance);
  check_same_bits(io::read_dem_checkpoint_file(directory / "frozen.h5").particles, particles);
}

TEST_CASE("a DEM checkpoint before the first step keeps empty histories", "[unit][io]") {
  const TemporaryDirectory directory("checkpoint_no_history");
  const auto path = directory / "checkpoint.h5";
  const dem::Particles particles = freeboard::testing::awkward_particles(7, false);
  io::write_dem_checkpoint_file(path, particles, {}, io::TimeLoopState{}, test_provenance);
  const io::DemCheckpoint checkpoint = io::read_dem_checkpoint_file(path);
  check_same_bits(checkpoint.particles, particles);
  CHECK(checkpoint.loop.counters.empty());
}

TEST_CASE("a DEM checkpoint restores the contact records with their tangential springs", "[unit][io]") {
  const TemporaryDirectory directory("checkpoint_contacts");
  const auto path = directory / "checkpoint.h5";
  const std::vector<dem::ContactRecord> contacts = awkward_contacts();
  io::write_dem_checkpoint_file(path, freeboard::testing::awkward_particles(3, true), contacts, io::TimeLoopState{},
                                test_provenance);

  const io::DemCheckpoint checkpoint = io::read_dem_checkpoint_file(path);
  REQUIRE(checkpoint.contacts.size() == contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    CHECK(checkpoint.contacts[k].first == contacts[k].first);
    CHECK(checkpoint.contacts[k].second == contacts[k].second);
    CHECK(std::memcmp(&checkpoint.contacts[k].tangential_displacement, &contacts[k].tangential_displacement,
                      sizeof(Vec3)) == 0);
  }
  CHECK(dem::is_wall_partner(checkpoint.contacts[2].second));
}

TEST_CASE("a DEM checkpoint restores time, step, steps since the sort and the named counters", "[unit][io]") {
  const TemporaryDirectory directory("checkpoint_loop_state");
  const auto path = directory / "checkpoint.h5";
  const io::TimeLoopState loop = awkward_loop_state();
  io::write_dem_checkpoint_file(path, freeboard::testing::awkward_particles(3, false), awkward_contacts(), loop,
                                test_provenance);

  const io::DemCheckpoint checkpoint = io::read_dem_checkpoint_file(path);
  CHECK(std::memcmp(&checkpoint.loop.time, &loop.time, sizeof(double)) == 0);
  CHECK(checkpoint.loop.step == loop.step);
  CHECK(checkpoint.loop.n_steps_since_sort == loop.n_steps_since_sort);
  CHECK(checkpoint.loop.counters == loop.counters);
}

TEST_CASE("a DEM checkpoint has /run and a unit and location on every dataset", "[unit][io]") {
  const TemporaryDirectory directory("checkpoint_annotations");
  const auto path = directory / "checkpoint.h5";
  io::write_dem_checkpoint_file(path, freeboard::testing::awkward_particles(3, true), awkward_contacts(),
                                awkward_loop_state(), test_provenance);
  const io::File file = io::File::open_read_only(path);
  const freeboard::testing::DatasetAnnotationCheck check = freeboard::testing::check_dataset_annotations(file);
  // case_text, 2 counters, 9 particle arrays, 6 history arrays, 3 forcing arrays, 3 contact arrays
  CHECK(check.n_datasets == 24);
  CHECK(check.missing.empty());
  for (const std::string& missing : check.missing) {
    UNSCOPED_INFO("missing attribute: " << missing);
  }
  CHECK(file.root().has("run"));
  const io::Group contacts = file.root().open_group("checkpoint").open_group("contacts");
  CHECK(io::read_annotation(contacts, "tangential_displacement").unit == "m");
  CHECK(io::read_annotation(contacts, "first").location == "contact");
}

TEST_CASE("the DEM state can share one open file with other checkpoint groups", "[unit][io]") {
  // The gas state goes into the same atomic write as /checkpoint/gas.
  const TemporaryDirectory directory("checkpoint_shared_file");
  const auto path = directory / "checkpoint.h5";
  const dem::Particles particles = freeboard::testing::awkward_particles(3, true);
  io::write_hdf5_atomically(path, [&](const io::File& file) {
    io::write_dem_checkpoint(file, particles, awkward_contacts(), awkward_loop_state());
    const io::Group gas = file.root().open_group("checkpoint").create_group("gas");
    io::write_dataset(gas, "pressure", std::vector<double>{101325.0}, {.unit = "Pa", .location = "cell"});
  });
  const io::File file = io::File::open_read_only(path);
  check_same_bits(io::read_dem_checkpoint(file).particles, particles);
}

TEST_CASE("a checkpoint with an inconsistent particle array is an IoError naming it", "[unit][io]") {
  const TemporaryDirectory directory("checkpoint_inconsistent");
  const auto path = directory / "checkpoint.h5";
  dem::Particles particles = freeboard::testing::awkward_particles(5, true);
  particles.mass.pop_back();
  io::write_dem_checkpoint_file(path, particles, {}, io::TimeLoopState{}, test_provenance);
  CHECK_THROWS_WITH(io::read_dem_checkpoint_file(path),
                    Catch::Contains("/checkpoint/particles/mass") && Catch::Contains("expected 5"));

  particles = freeboard::testing::awkward_particles(5, true);
  particles.history.acceleration[1].pop_back();
  io::write_dem_checkpoint_file(path, particles, {}, io::TimeLoopState{}, test_provenance);
  CHECK_THROWS_WITH(io::read_dem_checkpoint_file(path),
                    Catch::Contains("acceleration_n_minus_2") && Catch::Contains("expected 0 or 5"));
}
