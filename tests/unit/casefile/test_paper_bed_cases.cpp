// The reference bed's cases (cases/paper-bed): the three jet cases are one case with three orifice
// velocities, and they hold Table 1 of the reference paper; the settle case fills the same bed.
#include <catch2/catch.hpp>

#include "casefile/case_config.hpp"

using namespace freeboard;
using namespace freeboard::casefile;

namespace {

CaseConfig paper_case(const std::string& name) {
  return read_case_file(std::string(FREEBOARD_SOURCE_DIR) + "/cases/paper-bed/" + name);
}

double orifice_velocity(const CaseConfig& config) {
  return config.boundaries.at(Axis::y, flow::Side::low).segments.at(1).superficial_velocity;
}

}  // namespace

TEST_CASE("the paper-bed jet cases differ in the orifice velocity and output folder only", "[unit][casefile]") {
  const CaseConfig base = paper_case("jet-5.64.toml");
  for (const char* name : {"jet-3.64.toml", "jet-8.64.toml"}) {
    CaseConfig variant = paper_case(name);
    CHECK(orifice_velocity(variant) != orifice_velocity(base));
    variant.boundaries.at(Axis::y, flow::Side::low).segments.at(1).superficial_velocity = orifice_velocity(base);
    variant.output.directory = base.output.directory;
    variant.source_path = base.source_path;
    variant.resolved_text = base.resolved_text;
    CHECK(variant == base);
  }
  CHECK(orifice_velocity(paper_case("jet-3.64.toml")) == 3.64);
  CHECK(orifice_velocity(base) == 5.64);
  CHECK(orifice_velocity(paper_case("jet-8.64.toml")) == 8.64);
}

TEST_CASE("the long 5.64 m/s case is the 5.64 m/s case run to 21 eruptions or 10 s, so it can resume that run",
          "[unit][casefile]") {
  const CaseConfig base = paper_case("jet-5.64.toml");
  CaseConfig longer = paper_case("jet-5.64-long.toml");
  CHECK(base.run.end_time == 3.0);
  CHECK(longer.run.end_time == 10.0);
  CHECK(base.eruptions.stop_after == 0);
  CHECK(longer.eruptions.stop_after == 21);
  longer.run.end_time = base.run.end_time;
  longer.eruptions.stop_after = base.eruptions.stop_after;
  longer.source_path = base.source_path;
  longer.resolved_text = base.resolved_text;
  CHECK(longer == base);
}

TEST_CASE("the paper-bed cases hold Table 1 of the reference paper", "[unit][casefile]") {
  for (const char* name : {"settle.toml", "fluidisation.toml", "jet-5.64.toml"}) {
    const CaseConfig config = paper_case(name);
    INFO(name);
    CHECK(config.domain.size == Vec3{{0.2001, 0.5328, 0.0096}});
    CHECK(config.particles.diameter == 1.2e-3);
    CHECK(config.particles.density == 2600.0);
    const dem::ContactParameters& contact = config.particle_contact;
    // k_n [N/m], k_t [N/m], e, mu of Table 1
    CHECK(std::array{contact.normal_stiffness, contact.tangential_stiffness, contact.restitution, contact.friction} ==
          std::array{1000.0, 500.0, 0.94, 0.3});
    CHECK(config.gas.temperature == 298.15);
    CHECK(config.gas.viscosity == 1.8e-5);
    CHECK(config.gas.molar_mass == 0.028);
    CHECK(config.flow.cells == Index3{61, 148, 1});
  }
  CHECK(paper_case("settle.toml").particles.count == 250000);
  const CaseConfig jet = paper_case("jet-5.64.toml");
  const flow::InflowSegment& orifice = jet.boundaries.at(Axis::y, flow::Side::low).segments.at(1);
  CHECK(orifice.to[0] - orifice.from[0] == Approx(9.84e-3).epsilon(1e-12));
  CHECK(0.5 * (orifice.to[0] + orifice.from[0]) == Approx(0.5 * 0.2001).epsilon(1e-12));
}
