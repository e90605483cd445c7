// The [[species]] and [[particle]] entries and the particle keys of [particles]: an example parses to
// the expected species and particles and echoes back to the same config; each rule has a failing
// input whose message names the entry or key and the value.
#include <catch2/catch.hpp>

#include "case_error_message.hpp"
#include "casefile/case_config.hpp"

using Catch::Matchers::Contains;
using freeboard::testing::case_error_message;
using namespace freeboard;
using namespace freeboard::casefile;

namespace {

const std::string two_species = R"([particles]
count = 3000
fill_box_max = [0.2001, 0.2, 0.0096]

[[species]]
distribution = "log-normal"
diameter = 1.2e-3
standard_deviation = 0.1e-3
minimum_diameter = 0.9e-3
maximum_diameter = 1.5e-3
density = 2600.0
mass_fraction = 0.7

[[species]]
distribution = "table"
diameters = [0.8e-3, 1.0e-3]
fractions = [0.4, 0.6]
fraction_basis = "mass"
density = 2500.0
mass_fraction = 0.3
frozen = true
)";

const std::string two_particles = R"([particles]
freeze_box_min = [0.0, 0.0, 0.0]
freeze_box_max = [0.2001, 0.01, 0.0096]

[[particle]]
position = [0.1, 0.05, 0.0048]
velocity = [0.0, -0.5, 0.0]
angular_velocity = [0.0, 0.0, 10.0]
diameter = 1.2e-3
density = 2600.0

[[particle]]
position = [0.1, 0.0475, 0.0048]
diameter = 2.0e-3
density = 7800.0
frozen = true
)";

}  // namespace

TEST_CASE("[[species]] entries fill dem::Species in file order and echo back", "[unit][casefile]") {
  const CaseConfig config = read_case_text(two_species, "case.toml");
  REQUIRE(config.particles.species.size() == 2);
  const dem::Species& first = config.particles.species[0];
  CHECK(first.distribution == dem::SizeDistribution::log_normal);
  CHECK(first.diameter == 1.2e-3);
  CHECK(first.standard_deviation == 0.1e-3);
  CHECK(first.maximum_diameter == 1.5e-3);
  CHECK(first.mass_fraction == 0.7);
  const dem::Species& second = config.particles.species[1];
  CHECK(second.distribution == dem::SizeDistribution::table);
  CHECK(second.diameters == std::vector<double>{0.8e-3, 1.0e-3});
  CHECK(second.fractions == std::vector<double>{0.4, 0.6});
  CHECK(second.fraction_basis == dem::FractionBasis::mass);
  CHECK(second.frozen);
  CaseConfig echoed = read_case_text(config.resolved_text, "echo.toml");
  echoed.source_path = config.source_path;
  CHECK(echoed == config);
}

TEST_CASE("[[particle]] entries fill the particle list and echo back", "[unit][casefile]") {
  const CaseConfig config = read_case_text(two_particles, "case.toml");
  REQUIRE(config.particles.list.size() == 2);
  CHECK(config.particles.list[0].velocity == Vec3{{0.0, -0.5, 0.0}});
  CHECK(config.particles.list[0].angular_velocity == Vec3{{0.0, 0.0, 10.0}});
  CHECK(config.particles.list[1].diameter == 2.0e-3);
  CHECK(config.particles.list[1].density == 7800.0);
  CHECK(config.particles.list[1].frozen);
  CHECK(config.particles.freeze_box_max == Vec3{{0.2001, 0.01, 0.0096}});
  CaseConfig echoed = read_case_text(config.resolved_text, "echo.toml");
  echoed.source_path = config.source_path;
  CHECK(echoed == config);
}

TEST_CASE("bad [[species]] and [[particle]] entries are refused, naming the entry, key and value", "[unit][casefile]") {
  // Mass fractions that do not sum to 1.
  std::string text = two_species;
  text.replace(text.find("mass_fraction = 0.3"), 19, "mass_fraction = 0.2");
  CHECK_THAT(case_error_message(text), Contains("[[species]] mass_fraction") && Contains("they sum to 0.9"));
  // A truncation that does not bracket the mean.
  text = two_species;
  text.replace(text.find("maximum_diameter = 1.5e-3"), 25, "maximum_diameter = 1.1e-3");
  CHECK_THAT(case_error_message(text), Contains("[[species]] 1 minimum_diameter = 9e-04, diameter = 0.0012, "
                                                "maximum_diameter = 0.0011") &&
                                           Contains("must increase"));
  // A table with fewer fractions than diameters, and a negative diameter in it.
  text = two_species;
  text.replace(text.find("fractions = [0.4, 0.6]"), 22, "fractions = [1.0]");
  CHECK_THAT(case_error_message(text), Contains("[[species]] 2 fractions") && Contains("1 fractions for 2 diameters"));
  text = two_species;
  text.replace(text.find("diameters = [0.8e-3, 1.0e-3]"), 28, "diameters = [0.8e-3, -1.0e-3]");
  CHECK_THAT(case_error_message(text),
             Contains("[[species]] 2 diameters = [8e-04, -0.001]") && Contains("element 2 = -0.001 is not"));
  // A key its distribution does not use.
  text = two_species;
  text.replace(text.find("fraction_basis = \"mass\""), 23, "standard_deviation = 1e-4");
  CHECK_THAT(case_error_message(text), Contains("[[species]] 2 standard_deviation") &&
                                           Contains("only for distribution = \"normal\" or \"log-normal\""));
  // A particle poking out of the domain, and one of a species the case does not have.
  text = two_particles;
  text.replace(text.find("position = [0.1, 0.0475, 0.0048]"), 32, "position = [0.1, 0.0475, 0.0095]");
  CHECK_THAT(case_error_message(text), Contains("[[particle]] 2 position = [0.1, 0.0475, 0.0095]") &&
                                           Contains("z = 0.0095 m is not in [0.001, 0.0086] m"));
  text = two_particles + "species = 3\n";
  CHECK_THAT(case_error_message(text),
             Contains("[[particle]] 2 species = 3") && Contains("below the number of species, 1"));
  // A missing diameter, and entries together with a particle file.
  text = two_particles;
  text.replace(text.find("diameter = 2.0e-3"), 17, "");
  CHECK_THAT(case_error_message(text), Contains("[[particle]] 2 diameter") && Contains("missing required key"));
  text = two_particles;
  text.replace(text.find("[particles]\n"), 12, "[particles]\nfile = \"bed.csv\"\n");
  CHECK_THAT(case_error_message(text),
             Contains("particles.file, [[particle]] entries") && Contains("give the initial bed one way"));
}

TEST_CASE("a fill of species is checked with its largest diameter and its total count", "[unit][casefile]") {
  std::string text = two_species;
  text.replace(text.find("count = 3000"), 12, "count = 300000");
  CHECK_THAT(case_error_message(text), Contains("[particles] count = 300000") &&
                                           Contains("more than the fill box holds") &&
                                           Contains("the largest species diameter"));
}

TEST_CASE("[[species]] contact values override [contact] for their species and echo back", "[unit][casefile]") {
  std::string text = two_species;
  text.replace(text.find("frozen = true\n"), 14, "restitution = 0.6\nwall_friction = 0.1\n");
  text += "[contact]\nrestitution = 0.9\nfriction = 0.4\n";
  const CaseConfig config = read_case_text(text, "case.toml");
  REQUIRE(config.particles.species.size() == 2);
  CHECK_FALSE(config.particles.species[0].contact.sets_any());
  const dem::SpeciesContact& own = config.particles.species[1].contact;
  CHECK(own.restitution == 0.6);
  CHECK(own.wall_friction == 0.1);
  CHECK_FALSE(own.friction.has_value());
  CHECK_FALSE(own.wall_restitution.has_value());
  // The echo states every species' values, the [contact] ones where the entry sets none.
  CHECK_THAT(config.resolved_text, Contains("restitution = 0.9\n") && Contains("restitution = 0.6\n"));
  CaseConfig echoed = read_case_text(config.resolved_text, "echo.toml");
  echoed.source_path = config.source_path;
  CHECK(echoed == config);
  // A value equal to the [contact] one is the [contact] value.
  text.replace(text.find("restitution = 0.6\n"), 18, "restitution = 0.9\n");
  CHECK_FALSE(read_case_text(text, "case.toml").particles.species[1].contact.restitution.has_value());
}

TEST_CASE("out-of-range [[species]] contact values are refused, naming the entry and key", "[unit][casefile]") {
  std::string text = two_species;
  text.replace(text.find("frozen = true\n"), 14, "restitution = 1.5\n");
  CHECK_THAT(case_error_message(text), Contains("[[species]] 2 restitution = 1.5") && Contains("(0, 1]"));
  text = two_species + "friction = -0.1\n";
  CHECK_THAT(case_error_message(text), Contains("[[species]] 2 friction = -0.1") && Contains("[0, 10]"));
  text = two_species;
  text.replace(text.find("mass_fraction = 0.7\n"), 20, "mass_fraction = 0.7\nwall_restitution = 0.0\n");
  CHECK_THAT(case_error_message(text), Contains("[[species]] 1 wall_restitution = 0") && Contains("(0, 1]"));
  text = two_species + "wall_friction = 11.0\n";
  CHECK_THAT(case_error_message(text), Contains("[[species]] 2 wall_friction = 11") && Contains("[0, 10]"));
}

TEST_CASE("[[species]] stiffness and moduli are read, echoed and bound the time step", "[unit][casefile]") {
  std::string text = two_species;
  text.replace(text.find("frozen = true\n"), 14,
               "normal_stiffness = 4000.0\nyoung_modulus = 4e7\npoisson_ratio = 0.3\n");
  const CaseConfig config = read_case_text(text, "case.toml");
  const dem::SpeciesContact& own = config.particles.species[1].contact;
  CHECK(own.normal_stiffness == 4000.0);
  CHECK(own.young_modulus == 4e7);
  CHECK(own.poisson_ratio == 0.3);
  CHECK_FALSE(own.tangential_stiffness.has_value());
  CaseConfig echoed = read_case_text(config.resolved_text, "echo.toml");
  echoed.source_path = config.source_path;
  CHECK(echoed == config);
  // A species 100 times stiffer than [contact]: its contact, of the lightest particle (0.8 mm, 2500
  // kg/m^3), sets t_c, and the message names its key and line.
  text.replace(text.find("normal_stiffness = 4000.0"), 25, "normal_stiffness = 1e5");
  const std::string message = case_error_message(text);
  CHECK_THAT(message,
             Contains("[run] time_step = 2.5e-06: above t_c/10") &&
                 Contains("from [[species]] 2 normal_stiffness = 1e+05 N/m, [[species]] 2 restitution = 0.94") &&
                 Contains("the lightest particle of the [[species]] entries, of diameter 8e-04 m"));
  CHECK_THAT(message, Contains("case.toml:21:"));
  text = two_species;
  text.replace(text.find("frozen = true\n"), 14, "tangential_stiffness = -1.0\n");
  CHECK_THAT(case_error_message(text), Contains("[[species]] 2 tangential_stiffness = -1") && Contains("[0, 1e+12]"));
}
