// The probes ([probes], [[particle_probe]], [[point_probe]]) and output.particle_forces: an example
// parses to the expected probes and echoes back to the same config; each rule of
// casefile/probe_checks.hpp has a failing input whose message names the entry, the key and the value.
#include <catch2/catch.hpp>

#include "case_error_message.hpp"
#include "casefile/case_config.hpp"

using Catch::Matchers::Contains;
using freeboard::testing::case_error_message;
using namespace freeboard::casefile;

namespace {

const std::string probes = R"([output]
particle_forces = true
[probes]
interval = 0.001
[[particle_probe]]
id = 7
[[particle_probe]]
id = 0
[[point_probe]]
name = "plenum"
position = [0.1, 0.05, 0.0048]
[[point_probe]]
name = "freeboard_2"
position = [0.2001, 0.5328, 0.0]
)";

}  // namespace

TEST_CASE("without probes a case has none and writes no forces", "[unit][casefile]") {
  const CaseConfig config = read_case_text("", "case.toml");
  CHECK_FALSE(config.probes.has_probes());
  CHECK(config.probes.interval == 0.0);
  CHECK_FALSE(config.output.particle_forces);
}

TEST_CASE("probe entries parse to their ids and points, in file order, and echo back", "[unit][casefile]") {
  const CaseConfig config = read_case_text(probes, "case.toml");
  CHECK(config.output.particle_forces);
  CHECK(config.probes.interval == 0.001);
  CHECK(config.probes.particle_ids == std::vector<std::int64_t>{7, 0});
  REQUIRE(config.probes.points.size() == 2);
  CHECK(config.probes.points[0] == PointProbeConfig{"plenum", freeboard::Vec3{{0.1, 0.05, 0.0048}}});
  // A point on the domain's upper corner lies inside the closed box.
  CHECK(config.probes.points[1].name == "freeboard_2");
  CHECK(read_case_text(config.resolved_text, "echo.toml").probes == config.probes);
}

TEST_CASE("a point probe outside the domain is refused, naming the entry, the key and the axis", "[unit][casefile]") {
  const std::string message = case_error_message("[[point_probe]]\nname = \"low\"\nposition = [0.1, -0.01, 0.0048]\n");
  CHECK_THAT(message, Contains("case.toml:3: [[point_probe]] 1 position = [0.1, -0.01, 0.0048]"));
  CHECK_THAT(message, Contains("inside the domain"));
  CHECK_THAT(message, Contains("y = -0.01 m not in [0, 0.5328]"));
}

TEST_CASE("a particle probe of an id the filled bed lacks is refused, naming the key", "[unit][casefile]") {
  const std::string message = case_error_message("[particles]\ncount = 100\n[[particle_probe]]\nid = 100\n");
  CHECK_THAT(message, Contains("case.toml:4: [[particle_probe]] 1 id = 100"));
  CHECK_THAT(message, Contains("particles.count - 1 = 99"));
  // The ids of a bed read from a file are not known here; the run checks them.
  CHECK(case_error_message("[particles]\ninitial_bed = \"bed.h5\"\n[[particle_probe]]\nid = 100\n") == "(no error)");
}

TEST_CASE("repeated probes, bad point names and points without gas are refused", "[unit][casefile]") {
  CHECK_THAT(case_error_message("[[particle_probe]]\nid = 3\n[[particle_probe]]\nid = 3\n"),
             Contains(
                 "[[particle_probe]] 2 id = 3: each particle at most once, and [[particle_probe]] 1 already has it"));
  CHECK_THAT(case_error_message("[[point_probe]]\nname = \"a\"\nposition = [0.1, 0.1, 0.0]\n"
                                "[[point_probe]]\nname = \"a\"\nposition = [0.1, 0.2, 0.0]\n"),
             Contains("[[point_probe]] 2 name = \"a\": each probe name at most once"));
  CHECK_THAT(case_error_message("[[point_probe]]\nname = \"Bed,1\"\nposition = [0.1, 0.1, 0.0]\n"),
             Contains("[[point_probe]] 1 name = \"Bed,1\": a probe name is lower-case letters"));
  CHECK_THAT(case_error_message("[run]\nmodel = \"dem\"\n[[point_probe]]\nname = \"a\"\nposition = [0.1, 0.1, 0.0]\n"),
             Contains("a point probe reads the gas: it needs run.model = \"cfd-dem\""));
  CHECK_THAT(case_error_message("[probes]\ninterval = -1.0\n"), Contains("[probes] interval = -1.0"));
}
