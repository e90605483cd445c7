// Particle list files: a CSV and an HDF5 list read into particles; bad rows refused, naming the file,
// the line or row, the column or dataset, the value and the rule.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/error.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/hdf5_file.hpp"
#include "io/particle_list_file.hpp"
#include "io_test_support.hpp"

using namespace freeboard;
using Catch::Matchers::Contains;
using freeboard::testing::TemporaryDirectory;

namespace {

const io::ParticleListRules rules{Vec3{{0.1, 0.1, 0.01}}, 2, 2600.0};

std::filesystem::path write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::filesystem::path& path) {
  try {
    (void)io::read_particle_list(path, rules);
  } catch (const CaseError& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a CSV particle list reads its columns in any order, the optional ones defaulted", "[unit][io]") {
  const TemporaryDirectory directory("particle_list_csv");
  const auto path = write_text(directory / "bed.csv",
                               "# two glass beads and a frozen steel ball\n"
                               "diameter, x, y, z, vy, species, frozen\n"
                               "1.2e-3, 0.05, 0.05, 0.005, -0.5, 0, 0\n"
                               "\n"
                               "1.2e-3, 0.052, 0.05, 0.005, 0, 1, 0\n"
                               "4e-3, 0.05, 0.003, 0.005, 0, 1, 1\n");
  const std::vector<dem::ListedParticle> list = io::read_particle_list(path, rules);
  REQUIRE(list.size() == 3);
  CHECK(list[0].position == Vec3{{0.05, 0.05, 0.005}});
  CHECK(list[0].velocity == Vec3{{0.0, -0.5, 0.0}});
  CHECK(list[0].density == 2600.0);
  CHECK(list[1].species == 1);
  CHECK(list[2].diameter == 4e-3);
  CHECK(list[2].frozen);
  CHECK_FALSE(list[1].frozen);
}

TEST_CASE("a bad CSV particle list is refused with file, line, column, value and rule", "[unit][io]") {
  const TemporaryDirectory directory("particle_list_bad");
  CHECK_THAT(error_of(write_text(directory / "a.csv", "x, y, diameter\n0.05, 0.05, 1e-3\n")),
             Contains("a.csv:1: missing the column 'z'"));
  CHECK_THAT(error_of(write_text(directory / "b.csv", "x, y, z, diameter, colour\n")),
             Contains("b.csv:1: unknown column 'colour'"));
  const std::string message = error_of(write_text(directory / "c.csv",
                                                  "x, y, z, diameter, density\n"
                                                  "0.05, 0.05, 0.005, -1e-3, 2600\n"
                                                  "0.05, 0.0999, 0.005, 1e-3, 2600\n"
                                                  "0.05, 0.05, nan, 1e-3, 2600\n"
                                                  "0.05, 0.05, 0.005, 1e-3, heavy\n"));
  CHECK_THAT(message, Contains("c.csv:2: diameter = -0.001: must be a finite number in (0, 1] m"));
  CHECK_THAT(message, Contains("c.csv:3: y = 0.0999: the sphere must lie inside the domain, [5e-04, 0.0995] m"));
  CHECK_THAT(message, Contains("c.csv:4: z = nan"));
  CHECK_THAT(message, Contains("c.csv:5: density = 'heavy': not a number"));
  CHECK_THAT(error_of(write_text(directory / "d.csv", "x, y, z, diameter, species\n0.05, 0.05, 0.005, 1e-3, 2\n")),
             Contains("d.csv:2: species = 2: must be below the number of species, 2"));
}

TEST_CASE("an HDF5 particle list reads /particles and refuses bad rows by dataset and row", "[unit][io]") {
  const TemporaryDirectory directory("particle_list_h5");
  const auto path = directory / "bed.h5";
  {
    io::File file = io::File::create(path);
    {
      const io::Group group = file.root().create_group("particles");
      const std::vector<Vec3> positions = {{{0.05, 0.05, 0.005}}, {{0.05, 0.0999, 0.005}}};
      const std::vector<double> diameters = {1e-3, 1e-3}, densities = {2600.0, 7800.0};
      const std::vector<std::uint16_t> frozen = {0, 1};
      io::write_dataset(group, "position", positions, {.unit = "m", .location = "particle"});
      io::write_dataset(group, "diameter", diameters, {.unit = "m", .location = "particle"});
      io::write_dataset(group, "density", densities, {.unit = "kg/m^3", .location = "particle"});
      io::write_dataset(group, "frozen", frozen, {.unit = "1", .location = "particle"});
    }
    file.close();
  }
  CHECK_THAT(error_of(path), Contains("bed.h5, row 2: /particles/position[1] = 0.0999: the sphere must lie inside"));
  const auto other = directory / "missing.h5";
  {
    io::File file = io::File::create(other);
    (void)file.root().create_group("particles");
    file.close();
  }
  CHECK_THAT(error_of(other), Contains("missing.h5: not a particle list"));
}
