// Defaults, the `freeboard defaults` template and the echo of resolved values.
#include <catch2/catch.hpp>

#include "casefile/case_config.hpp"
#include "casefile/case_schema.hpp"

using Catch::Matchers::Contains;
using namespace freeboard::casefile;

namespace {

// Equal typed values; source_path and resolved_text are compared separately where they matter.
bool same_values(const CaseConfig& a, const CaseConfig& b) {
  return a.run == b.run && a.domain == b.domain && a.particles == b.particles && a.contact == b.contact &&
         a.neighbour == b.neighbour && a.output == b.output;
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
)";

}  // namespace

TEST_CASE("an empty case file gives the declared defaults", "[unit][casefile]") {
  const CaseConfig config = read_case_text("", "empty.toml");
  CHECK(config.source_path == "empty.toml");
  CHECK(config.run.end_time == 0.1);
  CHECK(config.run.time_step == 2.5e-6);
  CHECK(config.run.integrator == Integrator::adams_bashforth_3);
  CHECK_FALSE(config.run.force_time_step);
  CHECK(config.run.seed == 1);
  CHECK(config.domain.size == freeboard::Vec3{{0.2001, 0.5328, 0.0096}});
  CHECK(config.domain.gravity == freeboard::Vec3{{0.0, -9.81, 0.0}});
  CHECK(config.domain.lid);
  CHECK(config.particles.count == 20000);
  CHECK(config.particles.diameter == 1.2e-3);
  CHECK(config.particles.density == 2600.0);
  CHECK(config.particles.initial_bed.empty());
  CHECK(config.particles.fill == FillPattern::lattice);
  CHECK(config.particles.fill_box_min == freeboard::Vec3{{0.0, 0.0, 0.0}});
  CHECK(config.particles.fill_box_max == config.domain.size);
  CHECK(config.particles.fill_jitter == 0.1);
  CHECK(config.contact.normal_stiffness == 1000.0);
  CHECK(config.contact.tangential_stiffness == 500.0);
  CHECK(config.contact.restitution == 0.94);
  CHECK(config.contact.friction == 0.3);
  CHECK(config.contact.tangential_damping_ratio == 0.5);
  CHECK(config.contact.wall_restitution == 0.94);
  CHECK(config.contact.wall_friction == 0.3);
  CHECK_FALSE(config.contact.limit_force);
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
  for (const auto& section : case_sections()) CHECK_THAT(text, Contains("[" + section.name + "]\n"));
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
}

TEST_CASE("the resolved text re-parses to the same config", "[unit][casefile]") {
  const CaseConfig config = read_case_text(varied_case, "varied.toml");
  CHECK(config.run.integrator == Integrator::velocity_verlet);
  CHECK(config.output.directory == "out \"quoted\" dir");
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
