// The initial particles of a case: listed particles with their velocities, frozen by flag, by species
// or by the freeze box; a filled mixture saved as a snapshot starts again with its species, masses and
// frozen flags.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>

#include "casefile/case_config.hpp"
#include "io/particle_snapshot.hpp"
#include "run/case_to_dem.hpp"

using namespace freeboard;

TEST_CASE("listed particles keep their state and are frozen by flag or by the freeze box", "[unit][run]") {
  const casefile::CaseConfig config = casefile::read_case_text(R"([particles]
freeze_box_min = [0.0, 0.0, 0.0]
freeze_box_max = [0.2001, 0.01, 0.0096]
[[particle]]
position = [0.1, 0.05, 0.0048]
velocity = [0.0, -0.5, 0.0]
diameter = 1.2e-3
density = 2600.0
[[particle]]
position = [0.1, 0.005, 0.0048]
diameter = 2.0e-3
density = 7800.0
[[particle]]
position = [0.05, 0.05, 0.0048]
diameter = 2.0e-3
density = 7800.0
frozen = true
)",
                                                               "case.toml");
  const dem::Particles particles = run::initial_particles(config);
  REQUIRE(particles.size() == 3);
  CHECK(particles.velocity[0] == Vec3{{0.0, -0.5, 0.0}});
  CHECK(particles.mass[1] == dem::sphere_mass(1.0e-3, 7800.0));
  CHECK_FALSE(particles.is_frozen(0));
  CHECK(particles.is_frozen(1));  // in the freeze box
  CHECK(particles.is_frozen(2));  // by its flag
}

TEST_CASE("a filled mixture saved as a snapshot starts again with its species, masses and frozen flags",
          "[unit][run]") {
  const casefile::CaseConfig config = casefile::read_case_text(R"([particles]
fill_box_max = [0.05, 0.05, 0.0096]
[[species]]
diameter = 1.2e-3
density = 2600.0
count = 40
[[species]]
diameter = 0.8e-3
density = 1200.0
count = 60
frozen = true
)",
                                                               "case.toml");
  const dem::Particles filled = run::initial_particles(config);
  REQUIRE(filled.size() == 100);
  std::size_t n_frozen = 0;
  for (std::size_t i = 0; i < filled.size(); ++i) {
    CHECK(filled.is_frozen(i) == (filled.species[i] == 1));
    CHECK(filled.mass[i] == dem::sphere_mass(filled.radius[i], filled.species[i] == 1 ? 1200.0 : 2600.0));
    n_frozen += filled.is_frozen(i) ? 1 : 0;
  }
  CHECK(n_frozen == 60);

  const auto directory =
      std::filesystem::temp_directory_path() / ("freeboard_case_to_dem_" + std::to_string(::getpid()));
  std::filesystem::create_directories(directory);
  const auto bed = directory / "mixture.h5";
  io::write_particle_snapshot(bed, filled, 0.0, 0, io::RunProvenance{});
  casefile::CaseConfig from_bed =
      casefile::read_case_text("[particles]\ninitial_bed = \"" + bed.string() + "\"\n", "bed.toml");
  const dem::Particles restarted = run::initial_particles(from_bed);
  CHECK(restarted.species == filled.species);
  CHECK(restarted.radius == filled.radius);
  CHECK(restarted.mass == filled.mass);
  CHECK(restarted.frozen == filled.frozen);
  CHECK(restarted.position == filled.position);
  std::filesystem::remove_all(directory);
}
