// Defaults, the `freeboard defaults` template and the echo of resolved values.
#include <catch2/catch.hpp>

#include <regex>
#include <sstream>

#include "casefile/case_config.hpp"
#include "casefile/case_schema.hpp"

using Catch::Matchers::Contains;
using namespace freeboard::casefile;

namespace {

// Equal typed values; source_path and resolved_text are compared separately where they matter.
bool same_values(const CaseConfig& a, const CaseConfig& b) {
  return a.run == b.run && a.domain == b.domain && a.gas == b.gas && a.flow == b.flow && a.boundaries == b.boundaries &&
         a.particles == b.particles && a.particle_contact == b.particle_contact && a.wall_contact == b.wall_contact &&
         a.neighbour == b.neighbour && a.output == b.output;
}

// `text` with the commented-out TOML lines of the template ("# [[boundary]]", "# side = ...") made live.
std::string uncommented(const std::string& text) {
  std::istringstream lines(text);
  std::string result;
  for (std::string line; std::getline(lines, line);) {
    static const std::regex commented_toml(R"(# (\[\[|[a-z_]+ = ).*)");
    result += (std::regex_match(line, commented_toml) ? line.substr(2) : line) + "\n";
  }
  return result;
}

// A case that differs from the defaults in every section, with values that do not print exactly in
// binary, so that the echo has to round-trip them bit for bit.
const char* const varied_case = R"(
[run]
end_time = 0.3
time_step = 1.1e-6
integrator = "velocity-verlet"
seed = 42
[domain]
size = [0.1, 0.3, 0.0096]
gravity = [0, -9.7, 0.1]
lid = false
[particles]
count = 1234
diameter = 1.1e-3
fill = "random"
fill_box_min = [0.01, 0.02, 0]
fill_box_max = [0.09, 0.2, 0.0096]
fill_jitter = 0.05
initial_bed = ""
[contact]
normal_stiffness = 2000
restitution = 0.9
limit_force = true
[neighbour]
skin = 1e-4
sort_interval = 0
[output]
snapshot_interval = 0.05
directory = "out \"quoted\" dir"
[gas]
equation_of_state = "incompressible"
temperature = 310.3
molar_mass = 0.029
viscosity = 1.7e-5
density = 1.2
[flow]
cells = [30, 91, 2]
time_step = 9.9e-5
time_scheme = "bdf2"
coupling = "simplec"
convection = "barton"
velocity_relaxation = 0.3
pressure_relaxation = 0.7
mass_tolerance = 1e-7
momentum_tolerance = 3e-6
max_outer_iterations = 77
linear_solver = "iterative"
linear_tolerance = 1e-9
cfl_limit = 0.45
[[boundary]]
side = "x-high"
kind = "wall"
wall_velocity = [0, 0.1, 0.03]
[[boundary]]
side = "y-high"
kind = "outlet"
pressure = 101000.7
[[boundary]]
side = "y-low"
kind = "inflow"
[[boundary.segment]]
from = [0.01, 0, 0.001]
to = [0.09, 0, 0.0091]
superficial_velocity = 0.7
start_time = 0.01
ramp_time = 0.03
[[boundary]]
side = "z-low"
kind = "periodic"
[[boundary]]
side = "z-high"
kind = "periodic"
)";

}  // namespace

TEST_CASE("an empty case file gives the declared defaults", "[unit][casefile]") {
  const CaseConfig config = read_case_text("", "empty.toml");
  CHECK(config.source_path == "empty.toml");
  CHECK(config.run.end_time == 0.1);
  CHECK(config.run.time_step == 2.5e-6);
  CHECK(config.run.integrator == freeboard::dem::IntegratorKind::adams_bashforth_3);
  CHECK_FALSE(config.run.force_time_step);
  CHECK(config.run.seed == 1);
  CHECK(config.domain.size == freeboard::Vec3{{0.2001, 0.5328, 0.0096}});
  CHECK(config.domain.gravity == freeboard::Vec3{{0.0, -9.81, 0.0}});
  CHECK(config.domain.lid);
  CHECK(config.particles.count == 20000);
  CHECK(config.particles.diameter == 1.2e-3);
  CHECK(config.particles.density == 2600.0);
  CHECK(config.particles.initial_bed.empty());
  CHECK(config.particles.fill == freeboard::dem::FillPattern::lattice);
  CHECK(config.particles.fill_box_min == freeboard::Vec3{{0.0, 0.0, 0.0}});
  CHECK(config.particles.fill_box_max == config.domain.size);
  CHECK(config.particles.fill_jitter == 0.1);
  CHECK(config.particle_contact.normal_stiffness == 1000.0);
  CHECK(config.particle_contact.tangential_stiffness == 500.0);
  CHECK(config.particle_contact.restitution == 0.94);
  CHECK(config.particle_contact.friction == 0.3);
  CHECK(config.particle_contact.tangential_damping_ratio == 0.5);
  CHECK(config.wall_contact.restitution == 0.94);
  CHECK(config.wall_contact.friction == 0.3);
  CHECK_FALSE(config.particle_contact.limit_force);
  CHECK(config.neighbour.skin == 2.4e-4);
  CHECK(config.neighbour.sort_interval == 2000);
  CHECK(config.output.snapshot_interval == 0.01);
  CHECK(config.output.directory == "output");
}

TEST_CASE("the fill box upper corner defaults to the domain size", "[unit][casefile]") {
  const CaseConfig config = read_case_text("[domain]\nsize = [0.1, 0.3, 0.01]\n", "case.toml");
  CHECK(config.particles.fill_box_max == freeboard::Vec3{{0.1, 0.3, 0.01}});
}

TEST_CASE("the defaults template parses, validates and gives the default config", "[unit][casefile]") {
  const std::string text = defaults_template();
  const CaseConfig from_template = read_case_text(text, "defaults.toml");
  const CaseConfig defaults = read_case_text("", "empty.toml");
  CHECK(same_values(from_template, defaults));
  CHECK(from_template.resolved_text == defaults.resolved_text);
  // Editing the domain size in the template still moves the fill box corner with it.
  std::string edited = text;
  const std::string size_line = "\nsize = [0.2001, 0.5328, 0.0096]\n";
  REQUIRE(edited.find(size_line) != std::string::npos);
  edited.replace(edited.find(size_line), size_line.size(), "\nsize = [0.1, 0.3, 0.01]\n");
  const CaseConfig smaller = read_case_text(edited, "edited.toml");
  CHECK(smaller.particles.fill_box_max == freeboard::Vec3{{0.1, 0.3, 0.01}});
}

TEST_CASE("the defaults template documents every declared key", "[unit][casefile]") {
  const std::string text = defaults_template();
  for (const auto& section : case_sections()) {
    const std::string header = section.is_repeated ? "[[" + section.name + "]]" : "[" + section.name + "]";
    CHECK_THAT(text, Contains(header + "\n"));
    CHECK_THAT(text, Contains("# " + section.help + "\n"));
  }
  for (const auto& key : case_keys()) {
    INFO(key.section << "." << key.name);
    CHECK_THAT(text, Contains("\n# " + key.help + "\n"));
    CHECK_THAT(text, Contains("\n" + key.name + " = ") || Contains("\n# " + key.name + " = "));
  }
  CHECK_THAT(text, Contains("# type: real; unit: -; range: (0, 1]; default: 0.94\nrestitution = 0.94\n"));
  CHECK_THAT(text, Contains("# type: vector of 3 reals; unit: m; default: the value of domain.size\n"
                            "# fill_box_max = [0.2001, 0.5328, 0.0096]\n"));
  CHECK_THAT(text, Contains("choices: \"adams-bashforth-3\", \"velocity-verlet\"; default: \"adams-bashforth-3\""));
  CHECK_THAT(text, Contains("MFiX DES_ETAT_FAC default"));
  CHECK_THAT(text, Contains("# type: vector of 3 integers; each component in [1, 4096]; default: [61, 148, 1]\n"
                            "cells = [61, 148, 1]\n"));
  CHECK_THAT(text, Contains("; default: 101325.0; only for kind = \"outlet\"\n# pressure = 101325.0\n"));
}

TEST_CASE("the defaults template holds the default boundaries, commented out, and they parse back",
          "[unit][casefile]") {
  const std::string text = defaults_template();
  CHECK_THAT(text, Contains("\n# [[boundary]]\n# side = \"y-low\"\n# kind = \"inflow\"\n"));
  CHECK_THAT(text, Contains("\n# [[boundary.segment]]\n# from = [0.09513, 0.0, 0.0]\n# to = [0.10497, 0.0, 0.0096]\n"
                            "# superficial_velocity = 3.64\n"));
  // Made live, the six entries are the default set itself, so the case does not change.
  const std::string live = uncommented(text);
  REQUIRE(live.find("\n[[boundary]]\nside = \"z-high\"\nkind = \"wall\"\nslip = \"free-slip\"\n") != std::string::npos);
  CaseConfig from_live = read_case_text(live, "live.toml");
  // The [[species]] and [[particle]] entries of the template are examples, not defaults.
  CHECK(from_live.particles.species.size() == 2);
  CHECK(from_live.particles.list.size() == 1);
  from_live.particles.species.clear();
  from_live.particles.list.clear();
  CHECK(same_values(from_live, read_case_text("", "empty.toml")));
}

TEST_CASE("the resolved text holds all six boundary sides", "[unit][casefile]") {
  const CaseConfig config =
      read_case_text("[[boundary]]\nside = \"x-low\"\nkind = \"wall\"\nslip = \"free-slip\"\n", "case.toml");
  CHECK_THAT(config.resolved_text, Contains("\n[[boundary]]\nside = \"x-low\"\nkind = \"wall\"\nslip = \"free-slip\"\n"
                                            "wall_velocity = [0.0, 0.0, 0.0]\n\n[[boundary]]\nside = \"x-high\"\n"));
  CHECK_THAT(config.resolved_text,
             Contains("\n[[boundary]]\nside = \"y-high\"\nkind = \"outlet\"\npressure = 101325.0\n"));
  CHECK_THAT(config.resolved_text,
             Contains("\n[[boundary.segment]]\nfrom = [0.0, 0.0, 0.0]\nto = [0.2001, 0.0, 0.0096]\n"
                      "superficial_velocity = 0.665\nstart_time = 0.0\nramp_time = 0.0\n"));
  CHECK_THAT(config.resolved_text, Contains("[flow]\ncells = [61, 148, 1]\ntime_step = 1e-04\n"));
  CHECK_THAT(config.resolved_text, Contains("[gas]\nequation_of_state = \"ideal-gas\"\ntemperature = 298.15\n"));
}

TEST_CASE("the resolved text re-parses to the same config", "[unit][casefile]") {
  const CaseConfig config = read_case_text(varied_case, "varied.toml");
  CHECK(config.run.integrator == freeboard::dem::IntegratorKind::velocity_verlet);
  CHECK(config.output.directory == "out \"quoted\" dir");
  CHECK(config.flow.settings.convection == freeboard::TvdLimiter::barton);
  CHECK(config.boundaries.is_periodic(freeboard::Axis::z));
  const CaseConfig reread = read_case_text(config.resolved_text, "resolved.toml");
  CHECK(same_values(reread, config));
  CHECK(reread.resolved_text == config.resolved_text);
}

TEST_CASE("the resolved text lists every key with its value, grouped by section", "[unit][casefile]") {
  const CaseConfig config = read_case_text("[contact]\nnormal_stiffness = 2000\n", "case.toml");
  CHECK_THAT(config.resolved_text, Contains("[run]\nend_time = 0.1\ntime_step = 2.5e-06\n"));
  CHECK_THAT(config.resolved_text, Contains("[contact]\nnormal_stiffness = 2000.0\n"));
  CHECK_THAT(config.resolved_text, Contains("fill_box_max = [0.2001, 0.5328, 0.0096]\n"));
}
