// The [tracers] section and the [[tracer]] entries: a full example parses to the expected tracers and
// echoes back to the same config; each rule has a failing input whose message names the entry, the
// key and the value.
#include <catch2/catch.hpp>

#include "case_error_message.hpp"
#include "casefile/case_config.hpp"

using Catch::Matchers::Contains;
using freeboard::Axis;
using freeboard::testing::case_error_message;
using namespace freeboard::casefile;

namespace {

const std::string two_tracers = R"([tracers]
integrator = "imex"
limiter = "barton"
courant_limit = 0.4

[[tracer]]
name = "orifice_gas"
diffusivity = 1.06e-5

  [[tracer.injection]]
  from = [0.09513, 0.0, 0.0]
  to = [0.10497, 0.0, 0.0096]

[[tracer]]
name = "pulse_2"
initial_mass_fraction = 0.25

  [[tracer.injection]]
  from = [0.09513, 0.0, 0.0]
  to = [0.10497, 0.0, 0.0096]
  mass_fraction = 0.5
  start_time = 0.1
  stop_time = 0.15
)";

}  // namespace

TEST_CASE("without [[tracer]] entries a case has no tracer and the tracer defaults", "[unit][casefile]") {
  const CaseConfig config = read_case_text("", "case.toml");
  CHECK(config.tracers.empty());
  CHECK(config.tracer_settings == freeboard::scalar::TracerSettings{});
}

TEST_CASE("two [[tracer]] entries parse to their names, properties and injections", "[unit][casefile]") {
  const CaseConfig config = read_case_text(two_tracers, "case.toml");
  CHECK(config.tracer_settings.integrator == freeboard::scalar::TracerIntegrator::imex);
  CHECK(config.tracer_settings.limiter == freeboard::TvdLimiter::barton);
  CHECK(config.tracer_settings.courant_limit == 0.4);
  REQUIRE(config.tracers.size() == 2);
  CHECK(config.tracers[0].name == "orifice_gas");
  CHECK(config.tracers[0].diffusivity == 1.06e-5);
  CHECK(config.tracers[0].initial_mass_fraction == 0.0);
  REQUIRE(config.tracers[0].injections.size() == 1);
  const freeboard::scalar::TracerInjection& jet = config.tracers[0].injections[0];
  CHECK(jet.axis == Axis::y);
  CHECK_FALSE(jet.is_high_side);
  CHECK(jet.from[0] == 0.09513);
  CHECK(jet.to[0] == 0.10497);
  CHECK(jet.mass_fraction == 1.0);
  CHECK(jet.start_time == 0.0);
  CHECK(jet.stop_time == 1e4);
  CHECK(config.tracers[1].name == "pulse_2");
  CHECK(config.tracers[1].diffusivity == 1.1e-5);
  CHECK(config.tracers[1].initial_mass_fraction == 0.25);
  CHECK(config.tracers[1].injections.at(0).mass_fraction == 0.5);
  CHECK(config.tracers[1].injections.at(0).start_time == 0.1);
  CHECK(config.tracers[1].injections.at(0).stop_time == 0.15);
}

TEST_CASE("the echo of a case with tracers reads back to the same config", "[unit][casefile]") {
  const CaseConfig config = read_case_text(two_tracers, "case.toml");
  CaseConfig echoed = read_case_text(config.resolved_text, "echo.toml");
  echoed.source_path = config.source_path;
  CHECK(echoed == config);
  CHECK_THAT(config.resolved_text, Contains("[[tracer.injection]]"));
}

TEST_CASE("a tracer name must be an identifier and unique", "[unit][casefile]") {
  const std::string bad_name = case_error_message("[[tracer]]\nname = \"Orifice gas\"\n");
  CHECK_THAT(bad_name, Contains("case.toml:2"));
  CHECK_THAT(bad_name, Contains("[[tracer]] 1 name = \"Orifice gas\""));
  CHECK_THAT(bad_name, Contains("lower-case letters, digits and underscores"));
  const std::string twice = case_error_message("[[tracer]]\nname = \"a\"\n[[tracer]]\nname = \"a\"\n");
  CHECK_THAT(twice, Contains("case.toml:4"));
  CHECK_THAT(twice, Contains("[[tracer]] 2 name = \"a\""));
  CHECK_THAT(twice, Contains("[[tracer]] 1 (line 2) already has it"));
  CHECK_THAT(case_error_message("[[tracer]]\ndiffusivity = 1e-5\n"), Contains("name"));
}

TEST_CASE("a tracer enters through an inflow side, on the side, for a positive time", "[unit][casefile]") {
  const std::string on_wall = case_error_message(R"([[tracer]]
name = "a"
  [[tracer.injection]]
  side = "x-low"
  from = [0.0, 0.0, 0.0]
  to = [0.0, 0.1, 0.0096]
)");
  CHECK_THAT(on_wall, Contains("[[tracer]] 1 [[tracer.injection]] 1 side = \"x-low\""));
  CHECK_THAT(on_wall, Contains("through an inflow side, but x-low is a wall"));
  const std::string outside = case_error_message(R"([[tracer]]
name = "a"
  [[tracer.injection]]
  from = [0.1, 0.0, 0.0]
  to = [0.3, 0.0, 0.0096]
)");
  CHECK_THAT(outside, Contains("the injection must lie on the y-low side"));
  CHECK_THAT(outside, Contains("x from 0.1 to 0.3 m is not inside [0, 0.2001] m"));
  const std::string backwards = case_error_message(R"([[tracer]]
name = "a"
  [[tracer.injection]]
  from = [0.09513, 0.0, 0.0]
  to = [0.10497, 0.0, 0.0096]
  start_time = 0.2
  stop_time = 0.1
)");
  CHECK_THAT(backwards, Contains("case.toml:7"));
  CHECK_THAT(backwards, Contains("stop_time = 0.1"));
  CHECK_THAT(backwards, Contains("must stop after it starts (start_time = 0.2)"));
}

TEST_CASE("tracers need the gas phase", "[unit][casefile]") {
  const std::string message = case_error_message("[run]\nmodel = \"dem\"\n[[tracer]]\nname = \"a\"\n");
  CHECK_THAT(message, Contains("[[tracer]] 1"));
  CHECK_THAT(message, Contains("need run.model = \"cfd-dem\", not \"dem\""));
}

TEST_CASE("tracer values are checked like any key, with the entry named", "[unit][casefile]") {
  const std::string message = case_error_message(R"([tracers]
integrator = "rk4"
[[tracer]]
name = "a"
diffusivity = -1.0
  [[tracer.injection]]
  from = [0.09513, 0.0, 0.0]
  to = [0.10497, 0.0, 0.0096]
  mass_fraction = 1.5
  colour = "red"
)");
  CHECK_THAT(message, Contains("integrator = \"rk4\""));
  CHECK_THAT(message, Contains("diffusivity = -1"));
  CHECK_THAT(message, Contains("mass_fraction = 1.5"));
  CHECK_THAT(message, Contains("colour"));
}
