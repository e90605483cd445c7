// The [[boundary]] entries: the default set, a full example, and each rule on entries and segments
// with a failing input whose message names the entry, the key and the value.
#include <catch2/catch.hpp>

#include "support/approx.hpp"
#include "case_error_message.hpp"
#include "casefile/case_config.hpp"

using Catch::Matchers::Contains;
using freeboard::Axis;
using freeboard::Vec3;
using freeboard::testing::approx;
using freeboard::testing::case_error_message;
using namespace freeboard::flow;
using namespace freeboard::casefile;

namespace {

InflowSegment segment(Vec3 from, Vec3 to, double superficial_velocity, double start_time = 0.0,
                      double ramp_time = 0.0) {
  InflowSegment result;
  result.from = from;
  result.to = to;
  result.superficial_velocity = superficial_velocity;
  result.start_time = start_time;
  result.ramp_time = ramp_time;
  return result;
}

BoundaryCondition wall(WallSlip slip, Vec3 velocity = {}) {
  BoundaryCondition result;
  result.kind = BoundaryKind::wall;
  result.slip = slip;
  result.wall_velocity = velocity;
  return result;
}

BoundaryCondition outlet(double pressure) {
  BoundaryCondition result;
  result.kind = BoundaryKind::outlet;
  result.pressure = pressure;
  return result;
}

BoundaryCondition inflow(std::vector<InflowSegment> segments) {
  BoundaryCondition result;
  result.kind = BoundaryKind::inflow;
  result.segments = std::move(segments);
  return result;
}

// The reference bed's set, written out from the numbers of the brief (docs/model.md §15 and §23).
BoundarySet reference_set() {
  BoundarySet set;
  set.at(Axis::x, Side::low) = wall(WallSlip::no_slip);
  set.at(Axis::x, Side::high) = wall(WallSlip::no_slip);
  set.at(Axis::y, Side::low) = inflow(
      {segment({{0, 0, 0}}, {{0.2001, 0, 0.0096}}, 0.665), segment({{0.09513, 0, 0}}, {{0.10497, 0, 0.0096}}, 3.64)});
  set.at(Axis::y, Side::high) = outlet(101325.0);
  set.at(Axis::z, Side::low) = wall(WallSlip::free_slip);
  set.at(Axis::z, Side::high) = wall(WallSlip::free_slip);
  return set;
}

const char* const full_example = R"([[boundary]]
side = "x-high"
kind = "wall"
wall_velocity = [0, 0.2, 0]

[[boundary]]
side = "y-high"
kind = "outlet"
pressure = 100000

[[boundary]]
side = "y-low"
kind = "inflow"
[[boundary.segment]]
from = [0, 0, 0]
to = [0.2001, 0, 0.0096]
superficial_velocity = 0.5
[[boundary.segment]]
from = [0.09, 0, 0]
to = [0.11, 0, 0.0096]
superficial_velocity = 5
start_time = 0.05
ramp_time = 0.1
)";

}  // namespace

TEST_CASE("without [[boundary]] entries the reference bed's set applies", "[unit][casefile]") {
  const CaseConfig config = read_case_text("", "empty.toml");
  // The orifice edges are (0.2001 -+ 0.00984) / 2, which round to the same doubles as 0.09513 and 0.10497.
  CHECK(config.boundaries == reference_set());
  CHECK(config.boundaries.has_outlet());
  // The outlet pressure default of the schema is that of flow::BoundaryCondition.
  CHECK(config.boundaries.at(Axis::y, Side::high).pressure == BoundaryCondition{}.pressure);
  // The orifice, the later segment, wins over the distributor where they overlap.
  const BoundaryCondition& distributor = config.boundaries.at(Axis::y, Side::low);
  CHECK(distributor.inflow_velocity({{0.1, 0, 0.005}}, 1, 0.0) == 3.64);
  CHECK(distributor.inflow_velocity({{0.05, 0, 0.005}}, 1, 0.0) == 0.665);
}

TEST_CASE("the default set follows the domain size", "[unit][casefile]") {
  const CaseConfig config =
      read_case_text("[domain]\nsize = [0.1, 0.3, 0.005]\n[flow]\ncells = [30, 90, 1]\n", "case.toml");
  const auto& segments = config.boundaries.at(Axis::y, Side::low).segments;
  REQUIRE(segments.size() == 2);
  CHECK(segments[0].to == Vec3{{0.1, 0, 0.005}});
  // The 9.84 mm orifice stays centred: 0.05 -+ 0.00492 m (a few ulp of decimal arithmetic).
  CHECK(segments[1].from[0] == approx(0.04508, 1e-15, 0));
  CHECK(segments[1].to[0] == approx(0.05492, 1e-15, 0));
  CHECK(segments[1].to[2] == 0.005);
}

TEST_CASE("a full [[boundary]] example parses to the expected boundary set", "[unit][casefile]") {
  const CaseConfig config = read_case_text(full_example, "case.toml");
  BoundarySet expected = reference_set();
  expected.at(Axis::x, Side::high) = wall(WallSlip::no_slip, {{0, 0.2, 0}});
  expected.at(Axis::y, Side::high) = outlet(1e5);
  expected.at(Axis::y, Side::low) = inflow(
      {segment({{0, 0, 0}}, {{0.2001, 0, 0.0096}}, 0.5), segment({{0.09, 0, 0}}, {{0.11, 0, 0.0096}}, 5.0, 0.05, 0.1)});
  CHECK(config.boundaries == expected);
  // Before the jet starts its faces blow with the plate; half-way up the ramp (0.1 s lies 0.05 s into
  // the 0.1 s ramp) the jet is half-way from the plate's 0.5 to its 5.0 m/s.
  const BoundaryCondition& plate = config.boundaries.at(Axis::y, Side::low);
  const Vec3 in_jet{{0.1, 0.0, 0.005}};
  CHECK(plate.inflow_velocity(in_jet, 1, 0.0) == 0.5);
  CHECK(plate.inflow_velocity(in_jet, 1, 0.1) == approx(2.75, 1e-12, 0));  // a few ulp from (0.1 - 0.05) / 0.1
  CHECK(plate.inflow_velocity(in_jet, 1, 1.0) == 5.0);
  // The echo writes all six sides and reads back to the same set.
  const CaseConfig reread = read_case_text(config.resolved_text, "resolved.toml");
  CHECK(reread.boundaries == config.boundaries);
  CHECK(reread.resolved_text == config.resolved_text);
}

TEST_CASE("periodic sides in a pair are accepted", "[unit][casefile]") {
  const CaseConfig config = read_case_text(
      "[[boundary]]\nside = \"z-low\"\nkind = \"periodic\"\n[[boundary]]\nside = \"z-high\"\nkind = \"periodic\"\n",
      "case.toml");
  CHECK(config.boundaries.is_periodic(Axis::z));
  CHECK_FALSE(config.boundaries.is_periodic(Axis::x));
}

TEST_CASE("a periodic side without its opposite side is rejected", "[unit][casefile]") {
  CHECK(case_error_message("[[boundary]]\nside = \"x-high\"\nkind = \"periodic\"\n") ==
        "case.toml:3: [[boundary]] 1 kind = \"periodic\": periodic sides come in pairs, but the opposite side x-low is "
        "a wall (the default set)");
  CHECK(
      case_error_message("[[boundary]]\nside = \"y-low\"\nkind = \"periodic\"\n"
                         "[[boundary]]\nside = \"y-high\"\nkind = \"outlet\"\n") ==
      "case.toml:3: [[boundary]] 1 kind = \"periodic\": periodic sides come in pairs, but the opposite side y-high is "
      "an outlet ([[boundary]] 2)");
}

TEST_CASE("a side given twice is rejected", "[unit][casefile]") {
  CHECK(case_error_message("[[boundary]]\nside = \"x-low\"\nkind = \"wall\"\n"
                           "[[boundary]]\nside = \"x-low\"\nkind = \"wall\"\nslip = \"free-slip\"\n") ==
        "case.toml:5: [[boundary]] 2 side = \"x-low\": each side at most once, and [[boundary]] 1 (line 2) already "
        "sets it");
}

TEST_CASE("a key of another kind of boundary is rejected", "[unit][casefile]") {
  CHECK(case_error_message("[[boundary]]\nside = \"x-low\"\nkind = \"wall\"\n"
                           "[[boundary]]\nside = \"x-high\"\nkind = \"wall\"\npressure = -5\n") ==
        "case.toml:7: [[boundary]] 2 pressure = -5: only for kind = \"outlet\"; this entry has kind = \"wall\"");
  CHECK(case_error_message("[[boundary]]\nside = \"y-high\"\nkind = \"outlet\"\nslip = \"free-slip\"\n") ==
        "case.toml:4: [[boundary]] 1 slip = \"free-slip\": only for kind = \"wall\"; this entry has kind = \"outlet\"");
  CHECK(case_error_message("[[boundary]]\nside = \"y-high\"\nkind = \"periodic\"\nwall_velocity = [1, 0, 0]\n"
                           "[[boundary]]\nside = \"y-low\"\nkind = \"periodic\"\n") ==
        "case.toml:4: [[boundary]] 1 wall_velocity = [1, 0, 0]: only for kind = \"wall\"; this entry has kind = "
        "\"periodic\"");
  CHECK(
      case_error_message("[[boundary]]\nside = \"x-low\"\nkind = \"wall\"\n"
                         "[[boundary.segment]]\nfrom = [0, 0, 0]\nto = [0, 0.1, 0.0096]\nsuperficial_velocity = 1\n") ==
      "case.toml:4: [[boundary]] 1 [[boundary.segment]]: only for kind = \"inflow\"; this entry has kind = \"wall\"");
}

TEST_CASE("boundary values are checked like any key, with the entry named", "[unit][casefile]") {
  CHECK(case_error_message("[[boundary]]\nside = \"y-high\"\nkind = \"outlet\"\npressure = -5\n") ==
        "case.toml:4: [[boundary]] 1 pressure = -5: must be in (0, 1e+08]");
  CHECK(case_error_message("[[boundary]]\nside = \"x-lo\"\nkind = \"wal\"\n") ==
        "case.toml:2: [[boundary]] 1 side = \"x-lo\": must be one of 'x-low', 'x-high', 'y-low', 'y-high', 'z-low', "
        "'z-high'; did you mean 'x-low'?\n"
        "case.toml:3: [[boundary]] 1 kind = \"wal\": must be one of 'wall', 'inflow', 'outlet', 'periodic'; did you "
        "mean 'wall'?");
  CHECK(case_error_message("[[boundary]]\nside = \"x-low\"\nkind = \"wall\"\nslip = \"slip\"\n") ==
        "case.toml:4: [[boundary]] 1 slip = \"slip\": must be one of 'no-slip', 'free-slip'");
  CHECK(case_error_message("[[boundary]]\nside = \"x-low\"\nkind = \"wall\"\nwall_velocity = [0, 2000, 0]\n") ==
        "case.toml:4: [[boundary]] 1 wall_velocity = [0, 2000, 0]: each component must be in [-1000, 1000] (y = 2000 "
        "is not)");
}

TEST_CASE("side and kind are required in every entry", "[unit][casefile]") {
  CHECK(case_error_message("[run]\nend_time = 0.1\n[[boundary]]\npressure = 1e5\n") ==
        "case.toml:3: [[boundary]] 1 side: missing required key (one of the listed strings)\n"
        "case.toml:3: [[boundary]] 1 kind: missing required key (one of the listed strings)");
}

TEST_CASE("unknown keys in entries and segments are rejected with the nearest key", "[unit][casefile]") {
  CHECK(case_error_message("[[boundary]]\nside = \"y-high\"\nkind = \"outlet\"\npresure = 1e5\n") ==
        "case.toml:4: [[boundary]] 1 presure: unknown key; did you mean 'pressure'?");
  CHECK(case_error_message("[[boundary]]\nside = \"y-low\"\nkind = \"inflow\"\n[[boundary.segment]]\n"
                           "from = [0, 0, 0]\nto = [0.1, 0, 0.0096]\nsuperficial_velocity = 1\nramp_tme = 0.1\n") ==
        "case.toml:8: [[boundary]] 1 [[boundary.segment]] 1 ramp_tme: unknown key; did you mean 'ramp_time'?");
  CHECK(case_error_message(
            "[[boundary]]\nside = \"y-low\"\nkind = \"inflow\"\n[[boundary.segmnt]]\nfrom = [0, 0, 0]\n") ==
        "case.toml:4: [[boundary]] 1 segmnt: unknown key; did you mean 'segment'?");
  // A key of a plain section written in an entry points to its section.
  CHECK(case_error_message("[[boundary]]\nside = \"y-high\"\nkind = \"outlet\"\nviscosity = 1e-5\n") ==
        "case.toml:4: [[boundary]] 1 viscosity: unknown key; did you mean '[gas] viscosity'?");
}

TEST_CASE("[boundary] must be an array of tables", "[unit][casefile]") {
  CHECK(case_error_message("[boundary]\nside = \"x-low\"\nkind = \"wall\"\n") ==
        "case.toml:1: [[boundary]]: expected [[boundary]] entries (an array of tables), got a table");
}

TEST_CASE("a segment's superficial velocity is required and range-checked", "[unit][casefile]") {
  CHECK(case_error_message("[[boundary]]\nside = \"y-low\"\nkind = \"inflow\"\n[[boundary.segment]]\n"
                           "from = [0, 0, 0]\nto = [0.1, 0, 0.0096]\n") ==
        "case.toml:4: [[boundary]] 1 [[boundary.segment]] 1 superficial_velocity: missing required key (a real number "
        "in m/s)");
  CHECK(case_error_message("[[boundary]]\nside = \"y-low\"\nkind = \"inflow\"\n[[boundary.segment]]\n"
                           "from = [0, 0, 0]\nto = [0.1, 0, 0.0096]\nsuperficial_velocity = 2000\nramp_time = -1\n") ==
        "case.toml:7: [[boundary]] 1 [[boundary.segment]] 1 superficial_velocity = 2000: must be in [-1000, 1000]\n"
        "case.toml:8: [[boundary]] 1 [[boundary.segment]] 1 ramp_time = -1: must be in [0, 10000]");
}

TEST_CASE("an inflow needs a segment", "[unit][casefile]") {
  CHECK(case_error_message("[[boundary]]\nside = \"y-low\"\nkind = \"inflow\"\n") ==
        "case.toml:3: [[boundary]] 1 kind = \"inflow\": an inflow needs at least one [[boundary.segment]]; without one "
        "the side is closed");
}

TEST_CASE("a segment outside its side of the domain is rejected", "[unit][casefile]") {
  CHECK(case_error_message("[[boundary]]\nside = \"y-low\"\nkind = \"inflow\"\n[[boundary.segment]]\n"
                           "from = [0.1, 0, 0]\nto = [0.3, 0, 0.0096]\nsuperficial_velocity = 1\n") ==
        "case.toml:5: [[boundary]] 1 [[boundary.segment]] 1 from = [0.1, 0.0, 0.0], to = [0.3, 0.0, 0.0096]: the "
        "segment must lie on the y-low side of the domain: x from 0.1 to 0.3 m is not inside [0, 0.2001] m "
        "(domain.size = [0.2001, 0.5328, 0.0096])");
  // The normal component (y on the y-low side) is ignored; only x and z count.
  CHECK(case_error_message("[[boundary]]\nside = \"y-low\"\nkind = \"inflow\"\n[[boundary.segment]]\n"
                           "from = [0, -5, 0]\nto = [0.2, 7, 0.0096]\nsuperficial_velocity = 1\n") == "(no error)");
  // On an x side the tangential axes are y and z.
  CHECK_THAT(case_error_message("[[boundary]]\nside = \"x-low\"\nkind = \"inflow\"\n[[boundary.segment]]\n"
                                "from = [0, 0, -0.001]\nto = [0, 0.1, 0.0096]\nsuperficial_velocity = 1\n"),
             Contains("the segment must lie on the x-low side of the domain: z from -0.001 to 0.0096 m is not inside "
                      "[0, 0.0096] m"));
}

TEST_CASE("a segment's from must be below its to along the side", "[unit][casefile]") {
  CHECK(
      case_error_message("[[boundary]]\nside = \"y-low\"\nkind = \"inflow\"\n[[boundary.segment]]\n"
                         "from = [0.1, 0, 0.0096]\nto = [0.05, 0, 0.0096]\nsuperficial_velocity = 1\n") ==
      "case.toml:5: [[boundary]] 1 [[boundary.segment]] 1 from = [0.1, 0.0, 0.0096], to = [0.05, 0.0, 0.0096]: from "
      "must be below to along the axes tangential to the y-low side: x from 0.1 to 0.05 m; z from 0.0096 to 0.0096 m");
}

TEST_CASE("a wall moves along itself only, and only when no-slip", "[unit][casefile]") {
  CHECK(case_error_message("[[boundary]]\nside = \"x-low\"\nkind = \"wall\"\nwall_velocity = [0.1, 0, 0]\n") ==
        "case.toml:4: [[boundary]] 1 wall_velocity = [0.1, 0.0, 0.0]: a wall moves only along itself: the x component, "
        "normal to the x-low side, must be 0");
  CHECK(case_error_message("[[boundary]]\nside = \"x-low\"\nkind = \"wall\"\nslip = \"free-slip\"\n"
                           "wall_velocity = [0, 0.1, 0]\n") ==
        "case.toml:5: [[boundary]] 1 wall_velocity = [0.0, 0.1, 0.0]: a moving wall must be no-slip; with slip = "
        "\"free-slip\" the wall exerts no tangential stress and its velocity has no effect");
}

TEST_CASE("boundary problems are reported with the other cross-field problems", "[unit][casefile]") {
  const std::string message = case_error_message(
      "[run]\ntime_step = 3e-6\n[[boundary]]\nside = \"y-low\"\nkind = \"inflow\"\n[[boundary]]\nside = \"y-low\"\n"
      "kind = \"outlet\"\n");
  CHECK_THAT(message, Contains("case.toml:2: [flow] time_step") &&
                          Contains("\ncase.toml:5: [[boundary]] 1 kind = \"inflow\": an inflow needs") &&
                          Contains("\ncase.toml:7: [[boundary]] 2 side = \"y-low\": each side at most once"));
}
