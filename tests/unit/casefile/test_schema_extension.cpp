// A section added by declarations alone: required keys, defaults taken from another key, template and
// echo, exercised on a made-up [gas] schema rather than the Freeboard one.
#include <catch2/catch.hpp>

#include <toml++/toml.h>

#include "casefile/case_text.hpp"
#include "casefile/problems.hpp"
#include "casefile/resolve_document.hpp"

using Catch::Matchers::Contains;
using namespace freeboard::casefile;

namespace {

const std::vector<SectionDeclaration> gas_sections = {{"gas", "Interstitial gas."}};
const std::vector<KeyDeclaration> gas_keys = {
    {.section = "gas",
     .name = "viscosity",
     .type = ValueType::real,
     .default_value = 1.8e-5,
     .is_required = true,
     .range = open_closed(0, 1),
     .unit = "Pa s",
     .help = "Dynamic viscosity."},
    {.section = "gas",
     .name = "inlet_velocity",
     .type = ValueType::vector,
     .default_value = freeboard::Vec3{{0, 1, 0}},
     .unit = "m/s",
     .help = "Superficial velocity at the inlet."},
    {.section = "gas",
     .name = "initial_velocity",
     .type = ValueType::vector,
     .default_from = "gas.inlet_velocity",
     .unit = "m/s",
     .help = "Velocity everywhere at t = 0."},
};

ResolvedValues resolve(const std::string& text, Problems& problems) {
  return resolve_document(toml::parse(std::string_view(text), std::string_view("gas.toml")), gas_sections, gas_keys,
                          problems);
}

}  // namespace

TEST_CASE("a missing required key is reported at its section", "[unit][casefile]") {
  Problems problems;
  (void)resolve("[gas]\ninlet_velocity = [0, 2, 0]\n", problems);
  CHECK(format_problems(problems, "gas.toml") ==
        "gas.toml:1: [gas] viscosity: missing required key (a real number in Pa s)");
}

TEST_CASE("a default taken from another key follows that key's resolved value", "[unit][casefile]") {
  Problems problems;
  const ResolvedValues values = resolve("[gas]\nviscosity = 2e-5\ninlet_velocity = [0, 2, 0]\n", problems);
  REQUIRE(problems.empty());
  CHECK(values.vector("gas", "initial_velocity") == freeboard::Vec3{{0, 2, 0}});
  CHECK(values.line("gas", "initial_velocity") == 0);
  CHECK(values.line("gas", "viscosity") == 2);
}

TEST_CASE("the template of a new section shows a required key's example and parses back", "[unit][casefile]") {
  Problems problems;
  const ResolvedValues values = resolve("[gas]\nviscosity = 1.8e-5\n", problems);
  REQUIRE(problems.empty());
  const std::string text = case_text(values, gas_sections, TextStyle::commented_template);
  CHECK_THAT(text, Contains("# Interstitial gas.\n[gas]\n"));
  CHECK_THAT(text, Contains("# Dynamic viscosity.\n# type: real; unit: Pa s; range: (0, 1]; required (no default; the "
                            "value below is an example)\nviscosity = 1.8e-05\n"));
  (void)resolve(text, problems);
  CHECK(problems.empty());
}
