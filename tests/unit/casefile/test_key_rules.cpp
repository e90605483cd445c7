// Per-key rules of the case file: each kind of bad input is rejected with a message that names the
// file, line, key, value and rule (STYLE.md: each validation rule has a failing-input test).
#include <catch2/catch.hpp>

#include "case_error_message.hpp"

using Catch::Matchers::Contains;
using freeboard::testing::case_error_message;

TEST_CASE("an unknown key is rejected with the nearest declared key", "[unit][casefile]") {
  const std::string message = case_error_message("[contact]\nfriction = 0.3\nrestitutoin = 0.9\n");
  CHECK(message == "case.toml:3: [contact] restitutoin: unknown key; did you mean 'restitution'?");
}

TEST_CASE("an unknown key that belongs to another section points there", "[unit][casefile]") {
  const std::string message = case_error_message("[contact]\ndiameter = 0.001\n");
  CHECK(message == "case.toml:2: [contact] diameter: unknown key; did you mean '[particles] diameter'?");
}

TEST_CASE("an unknown section is rejected with the nearest declared section", "[unit][casefile]") {
  CHECK(case_error_message("[contakt]\nfriction = 0.3\n") ==
        "case.toml:1: [contakt]: unknown section; did you mean [contact]?");
  CHECK_THAT(case_error_message("[[inlet]]\nkind = \"wall\"\n"),
             Contains(
                 "[inlet]: unknown section; the sections are [run], [domain], [gas], [flow], [coupling], [particles]"));
  // A repeated section is suggested with the header it is written with.
  CHECK(case_error_message("[[boundary_x]]\nkind = \"wall\"\n") ==
        "case.toml:1: [boundary_x]: unknown section; did you mean [[boundary]]?");
}

TEST_CASE("a key outside any section is rejected with the section it belongs to", "[unit][casefile]") {
  CHECK(case_error_message("end_time = 1.0\n") ==
        "case.toml:1: end_time = 1.0: key outside any section; did you mean '[run] end_time'?");
}

TEST_CASE("a declared section that is not a table is rejected", "[unit][casefile]") {
  CHECK(case_error_message("run = 1\n") ==
        "case.toml:1: run = 1: expected the section [run] (a table), got an integer");
}

TEST_CASE("a string where a real is declared is a type error", "[unit][casefile]") {
  CHECK(case_error_message("[run]\nend_time = \"long\"\n") ==
        "case.toml:2: [run] end_time = \"long\": expected a real number in s, got a string");
}

TEST_CASE("a real where an integer is declared is a type error, even a whole one", "[unit][casefile]") {
  CHECK(case_error_message("[particles]\ncount = 2.5\n") ==
        "case.toml:2: [particles] count = 2.5: expected an integer, got a real number");
  CHECK(case_error_message("[particles]\ncount = 20000.0\n") ==
        "case.toml:2: [particles] count = 20000.0: expected an integer, got a real number");
}

TEST_CASE("an integer where a real is declared is accepted", "[unit][casefile]") {
  const auto config =
      freeboard::casefile::read_case_text("[contact]\nnormal_stiffness = 2000\nrestitution = 1\n", "case.toml");
  CHECK(config.particle_contact.normal_stiffness == 2000.0);
  CHECK(config.particle_contact.restitution == 1.0);
}

TEST_CASE("booleans and strings are type-checked", "[unit][casefile]") {
  CHECK(case_error_message("[domain]\nlid = \"yes\"\n") ==
        "case.toml:2: [domain] lid = \"yes\": expected true or false, got a string");
  CHECK(case_error_message("[output]\ndirectory = 3\n") ==
        "case.toml:2: [output] directory = 3: expected a string, got an integer");
}

TEST_CASE("a vector must be an array of exactly 3 numbers", "[unit][casefile]") {
  CHECK(case_error_message("[domain]\ngravity = [0, -9.81]\n") ==
        "case.toml:2: [domain] gravity = [0, -9.81]: expected an array of 3 numbers in m/s^2, got 2 elements");
  CHECK(case_error_message("[domain]\ngravity = [0, \"down\", 0]\n") ==
        "case.toml:2: [domain] gravity = [0, \"down\", 0]: expected an array of 3 numbers in m/s^2, y is a string");
  CHECK(case_error_message("[domain]\ngravity = -9.81\n") ==
        "case.toml:2: [domain] gravity = -9.81: expected an array of 3 numbers in m/s^2, got a real number");
}

TEST_CASE("each vector component is range-checked", "[unit][casefile]") {
  CHECK(case_error_message("[domain]\nsize = [0.2, 0, 200]\n") ==
        "case.toml:2: [domain] size = [0.2, 0, 200]: each component must be in (0, 100] (y = 0, z = 200 are not)");
}

TEST_CASE("a value below its range is rejected with the range", "[unit][casefile]") {
  CHECK(case_error_message("[contact]\nfriction = -0.1\n") ==
        "case.toml:2: [contact] friction = -0.1: must be in [0, 10]");
  CHECK(case_error_message("[run]\nseed = -1\n") ==
        "case.toml:2: [run] seed = -1: must be in [0, 9223372036854775807]");
}

TEST_CASE("a value above its range is rejected with the range", "[unit][casefile]") {
  CHECK(case_error_message("[contact]\nrestitution = 1.5\n") ==
        "case.toml:2: [contact] restitution = 1.5: must be in (0, 1]");
  CHECK(case_error_message("[particles]\ncount = 100000001\n") ==
        "case.toml:2: [particles] count = 100000001: must be in [1, 100000000]");
}

TEST_CASE("an open end of a range excludes the end value itself", "[unit][casefile]") {
  CHECK(case_error_message("[contact]\nrestitution = 0\n") ==
        "case.toml:2: [contact] restitution = 0: must be in (0, 1]");
  // The closed end of the same range is allowed.
  CHECK(case_error_message("[contact]\nrestitution = 1.0\n") == "(no error)");
}

TEST_CASE("not-a-number is outside every range", "[unit][casefile]") {
  CHECK(case_error_message("[contact]\nfriction = nan\n") ==
        "case.toml:2: [contact] friction = nan: must be in [0, 10]");
}

TEST_CASE("a bad choice is rejected with the list of allowed choices", "[unit][casefile]") {
  CHECK(case_error_message("[run]\nintegrator = \"euler\"\n") ==
        "case.toml:2: [run] integrator = \"euler\": must be one of 'adams-bashforth-3', 'velocity-verlet'");
  CHECK(case_error_message("[run]\nintegrator = \"velocity-verlett\"\n") ==
        "case.toml:2: [run] integrator = \"velocity-verlett\": must be one of 'adams-bashforth-3', 'velocity-verlet'; "
        "did you mean 'velocity-verlet'?");
}

TEST_CASE("choices map to their enum values", "[unit][casefile]") {
  using namespace freeboard::casefile;
  const auto config =
      read_case_text("[run]\nintegrator = \"velocity-verlet\"\n[particles]\nfill = \"random\"\n", "case.toml");
  CHECK(config.run.integrator == freeboard::dem::IntegratorKind::velocity_verlet);
  CHECK(config.particles.fill == freeboard::dem::FillPattern::random);
}

TEST_CASE("several problems are reported together, one per line in file order", "[unit][casefile]") {
  const std::string message = case_error_message(
      "[run]\n"
      "end_time = \"long\"\n"
      "[contact]\n"
      "restitutoin = 0.9\n"
      "friction = -1\n"
      "[gaz]\n"
      "[particles]\n"
      "count = 2.5\n"
      "[soot]\n");
  CHECK(message ==
        "case.toml:2: [run] end_time = \"long\": expected a real number in s, got a string\n"
        "case.toml:4: [contact] restitutoin: unknown key; did you mean 'restitution'?\n"
        "case.toml:5: [contact] friction = -1: must be in [0, 10]\n"
        "case.toml:6: [gaz]: unknown section; did you mean [gas]?\n"
        "case.toml:8: [particles] count = 2.5: expected an integer, got a real number\n"
        "case.toml:9: [soot]: unknown section; the sections are [run], [domain], [gas], [flow], [coupling], "
        "[particles], [[species]], [[particle]], [contact], "
        "[neighbour], [output], [probes], [averages], [bubbles], [eruptions], [[boundary]], [tracers], [[tracer]], "
        "[[particle_probe]], [[point_probe]]");
}

TEST_CASE("a TOML syntax error names the file, line and column", "[unit][casefile]") {
  const std::string message = case_error_message("[run]\nend_time = 0.1\ntime_step = \n");
  CHECK_THAT(message, Contains("case.toml:3:") && Contains("TOML syntax error"));
}
