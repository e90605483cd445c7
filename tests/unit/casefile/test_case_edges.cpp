// Edges of the case format: a tall, mostly empty box passes check (the DEM bins do not follow the box);
// a gas grid too large for the machine is refused with the estimate and the key; a segment or
// injection that covers no gas face is refused with its width and the face width, and one rounded to
// whole faces gives a note; a DEM case needs none of the gas rules; the initial gas state and the
// coupling mode are keys.
#include <catch2/catch.hpp>

#include <string>

#include "case_error_message.hpp"
#include "casefile/case_notes.hpp"
#include "casefile/memory_estimate.hpp"

using Catch::Matchers::Contains;
using freeboard::testing::case_error_message;
namespace casefile = freeboard::casefile;

namespace {

// A 33 mm slab on 10 x 17 x 1 gas cells of 3.3 mm, with one inflow at the bottom: the distributor and
// a second segment from `from_x` to `to_x`.
std::string slab_with_segment(const std::string& from_x, const std::string& to_x) {
  return "[domain]\nsize = [0.033, 0.06, 0.0096]\n[flow]\ncells = [10, 17, 1]\n"
         "[particles]\ncount = 100\nfill_box_max = [0.033, 0.01, 0.0096]\n"
         "[[boundary]]\nside = \"y-low\"\nkind = \"inflow\"\n"
         "  [[boundary.segment]]\n  from = [0.0, 0.0, 0.0]\n  to = [0.033, 0.0, 0.0096]\n  superficial_velocity = 0.3\n"
         "  [[boundary.segment]]\n  from = [" +
         from_x + ", 0.0, 0.0]\n  to = [" + to_x + ", 0.0, 0.0096]\n  superficial_velocity = 3.0\n";
}

}  // namespace

TEST_CASE("a 1 x 17 x 1 m column of 1.2 mm beads passes check", "[unit][casefile]") {
  // 5.7e9 DEM cells of the neighbour cutoff: the bins keep only the occupied ones (dem/cell_grid.hpp).
  CHECK(case_error_message("[run]\nmodel = \"dem\"\n[domain]\nsize = [1.0, 17.0, 1.0]\n"
                           "[particles]\ncount = 1000\nfill_box_max = [0.02, 0.02, 0.02]\n") == "(no error)");
  CHECK(case_error_message("[domain]\nsize = [1.0, 17.0, 1.0]\n"
                           "[particles]\ncount = 1000\nfill_box_max = [0.02, 0.02, 0.02]\n") == "(no error)");
}

TEST_CASE("a gas grid too large for the machine is refused with the estimate and flow.cells", "[unit][casefile]") {
  // 4096^3 = 6.9e10 cells: at least 2 kB each, 140 TB, more than any machine this runs on.
  REQUIRE(casefile::physical_memory_bytes() > 0.0);
  const std::string message = case_error_message("[flow]\ncells = [4096, 4096, 4096]\n");
  CHECK_THAT(message, Contains("case.toml:2: [flow] cells = [4096, 4096, 4096]: the run would need about") &&
                          Contains("the gas grid 68719476736 cells (flow.cells = [4096, 4096, 4096], 0 tracers)") &&
                          Contains("GiB") && Contains("more than this machine's"));
  // The estimate: 2048 B per cell plus the 3D fill-in 150 n^(1/3) B, and 1 kB per particle.
  casefile::CaseConfig config;
  config.flow.cells = {100, 100, 100};
  const casefile::MemoryEstimate estimate = casefile::memory_estimate(config);
  CHECK(estimate.gas_bytes == Approx(1e6 * (2048.0 + 150.0 * 100.0)).epsilon(1e-12));  // cbrt(1e6) = 100
  CHECK(estimate.particle_bytes == 20000.0 * 1024.0);
  // A DEM case has no gas grid.
  config.run.model = casefile::Model::dem;
  CHECK(casefile::memory_estimate(config).gas_bytes == 0.0);
}

TEST_CASE("an inflow segment that covers no gas face is refused with its width and the face width",
          "[unit][casefile]") {
  // 13.12 to 14.0 mm lies between the face centres at 11.55 and 14.85 mm of the 3.3 mm faces.
  CHECK(case_error_message(slab_with_segment("0.01312", "0.014")) ==
        "case.toml:16: [[boundary]] 1 [[boundary.segment]] 2 from = [0.01312, 0.0, 0.0], to = [0.014, 0.0, 0.0096]: "
        "the segment covers no gas face of the y-low side and would act on nothing: a face takes part when its "
        "centre lies in [from, to), and x width 0.88 mm covers 0 faces of 3.3 mm (flow.cells = [10, 17, 1] on "
        "domain.size = [0.033, 0.06, 0.0096] m); widen it or move it to hold a face centre");
  // Holding one centre (14.85 mm) is enough.
  CHECK(case_error_message(slab_with_segment("0.01312", "0.015")) == "(no error)");
}

TEST_CASE("a tracer injection that covers no gas face is refused", "[unit][casefile]") {
  const std::string text = slab_with_segment("0.0132", "0.0198") +
                           "[[tracer]]\nname = \"jet\"\n  [[tracer.injection]]\n  from = [0.0132, 0.0, 0.0]\n"
                           "  to = [0.014, 0.0, 0.0096]\n";
  CHECK_THAT(case_error_message(text),
             Contains("[[tracer]] 1 [[tracer.injection]] 1 from = [0.0132, 0.0, 0.0], to = [0.014, 0.0, 0.0096]: the "
                      "injection covers no gas face of the y-low side") &&
                 Contains("x width 0.8 mm covers 0 faces of 3.3 mm"));
}

TEST_CASE("a segment rounded to whole faces gives a note with its effective width and area", "[unit][casefile]") {
  // 13.2 to 20.5 mm holds the centres 14.85 and 18.15 mm: two faces, 6.6 mm instead of 7.3 mm.
  const casefile::CaseConfig rounded = casefile::read_case_text(slab_with_segment("0.0132", "0.0205"), "case.toml");
  const std::vector<std::string> notes = casefile::case_notes(rounded);
  REQUIRE(notes.size() == 1);
  CHECK(notes[0] ==
        "the y-low inflow's [[boundary.segment]] 2 (from = [0.0132, 0.0, 0.0], to = [0.0205, 0.0, 0.0096]) acts on "
        "whole gas faces: x width 7.3 mm covers 2 faces of 3.3 mm (effective width 6.6 mm), z width 9.6 mm covers 1 "
        "face of 9.6 mm (effective width 9.6 mm); effective inflow area 6.336e-05 m^2 instead of 7.008e-05 m^2");
  // Whole faces (13.2 to 19.8 mm is two faces exactly, the distributor all ten): no note.
  CHECK(casefile::case_notes(casefile::read_case_text(slab_with_segment("0.0132", "0.0198"), "case.toml")).empty());
  // The shipped reference-bed orifice, 9.84 mm on 0.2001 m / 61 faces, is 1 um off: below the threshold.
  CHECK(casefile::case_notes(casefile::CaseConfig{}).empty());
}

TEST_CASE("a DEM case needs none of the gas rules", "[unit][casefile]") {
  // 1e-4 s is 33.3 DEM steps of 3e-6 s: refused for cfd-dem, irrelevant for dem.
  CHECK_THAT(case_error_message("[run]\ntime_step = 3e-6\n"), Contains("[flow] time_step = 1e-04: must be a whole"));
  CHECK(case_error_message("[run]\nmodel = \"dem\"\ntime_step = 3e-6\n") == "(no error)");
  CHECK(case_error_message("[run]\nmodel = \"dem\"\n[flow]\ncells = [1, 1, 1]\ntime_step = 7e-6\n") == "(no error)");
  // A narrow segment on a DEM case acts on nothing either way, and no gas grid is built to tell.
  CHECK(case_error_message("[run]\nmodel = \"dem\"\n" + slab_with_segment("0.01312", "0.014")) == "(no error)");
}

TEST_CASE("the initial gas state and the coupling mode are keys", "[unit][casefile]") {
  const casefile::CaseConfig defaults = casefile::read_case_text("", "case.toml");
  CHECK(defaults.flow.initial_velocity == freeboard::Vec3{});
  CHECK(defaults.flow.initial_pressure == 0.0);
  CHECK(defaults.coupling.mode == freeboard::coupling::CouplingMode::two_way);
  const casefile::CaseConfig config = casefile::read_case_text(
      "[flow]\ninitial_velocity = [0.5, 1.5, 0.0]\ninitial_pressure = 2e5\n[coupling]\nmode = \"one-way\"\n",
      "case.toml");
  CHECK(config.flow.initial_velocity == freeboard::Vec3{{0.5, 1.5, 0.0}});
  CHECK(config.flow.initial_pressure == 2e5);
  CHECK(config.coupling.mode == freeboard::coupling::CouplingMode::one_way);
  CHECK_THAT(case_error_message("[coupling]\nmode = \"oneway\"\n"), Contains("[coupling] mode = \"oneway\""));
  CHECK_THAT(case_error_message("[flow]\ninitial_pressure = -1.0\n"), Contains("[flow] initial_pressure = -1.0"));
}
