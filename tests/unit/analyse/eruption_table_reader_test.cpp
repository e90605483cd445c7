// The eruption table reads back: the events written by eruption_table (analyse/eruption_table.hpp) to
// eruptions.csv come back from read_eruption_table with their t_e bit for bit, track frames and class
// exactly, and the dome, bubble and window to the table's 9 digits; a missing file is bad input naming it, a missing column names it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "analyse/eruption_table.hpp"
#include "analyse/eruption_table_reader.hpp"
#include "core/error.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_eruption_table_reader_test";
  std::filesystem::create_directories(directory);
  return directory / name;
}

}  // namespace

TEST_CASE("eruptions.csv reads back into the events it was written from", "[unit][analyse]") {
  std::vector<diagnostics::EruptionEvent> events(2);
  // Values like the 5.64 m/s run's eruption, with more digits than the table keeps.
  events[0].track_id = 2;
  events[0].eruption_time = 0.69999999999993923;
  events[0].apex_x = 0.0606860656123;
  events[0].apex_height = 0.342028452;
  events[0].half_width = 0.0836483607;
  events[0].minimum_thickness = 0.00561944457;
  events[0].bubble_diameter = 0.159289433;
  events[0].rise_velocity = 0.354694863;
  events[0].pre_window = 0.449088638;
  events[0].post_window = 0.465;
  events[0].is_window_complete = false;
  events[0].track_frames = 130;
  events[0].release_class = diagnostics::ReleaseClass::flank;
  events[1].track_id = 7;
  events[1].track_frames = 2;
  events[1].release_class = diagnostics::ReleaseClass::no_release;
  events[1].eruption_time = 1.0050000000000001;
  events[1].cause = diagnostics::EruptionCause::thin_dome;
  events[1].apex_x = 0.1;
  events[1].apex_height = 0.3;
  events[1].half_width = 0.02;
  events[1].minimum_thickness = 0.0024;
  events[1].bubble_diameter = 0.05;
  events[1].rise_velocity = 0.5;
  events[1].pre_window = 0.1;
  events[1].post_window = 0.2;
  const analyse::EruptionReport report = analyse::eruption_report(events, 1.86);
  const auto path = scratch("eruptions.csv");
  std::ofstream(path, std::ios::trunc) << [&] {
    std::ostringstream csv;
    io::write_csv(csv, analyse::eruption_table(report));
    return csv.str();
  }();
  const std::vector<diagnostics::EruptionEvent> read = analyse::read_eruption_table(path);
  REQUIRE(read.size() == 2);
  for (std::size_t e = 0; e < 2; ++e) {
    INFO("eruption " << e);
    CHECK(read[e].track_id == events[e].track_id);
    CHECK(read[e].track_frames == events[e].track_frames);
    CHECK(read[e].release_class == events[e].release_class);
    CHECK(read[e].cause == events[e].cause);
    CHECK(read[e].is_window_complete == events[e].is_window_complete);
    CHECK(read[e].eruption_time == events[e].eruption_time);  // a time column: 17 digits
    // Real columns: 9 significant digits.
    CHECK(read[e].apex_x == approx(events[e].apex_x, 0.0, 1e-9));
    CHECK(read[e].apex_height == approx(events[e].apex_height, 0.0, 1e-9));
    CHECK(read[e].half_width == approx(events[e].half_width, 0.0, 1e-9));
    CHECK(read[e].minimum_thickness == approx(events[e].minimum_thickness, 0.0, 1e-9));
    CHECK(read[e].bubble_diameter == approx(events[e].bubble_diameter, 0.0, 1e-9));
    CHECK(read[e].rise_velocity == approx(events[e].rise_velocity, 0.0, 1e-9));
    CHECK(read[e].pre_window == approx(events[e].pre_window, 0.0, 1e-9));
    CHECK(read[e].post_window == approx(events[e].post_window, 0.0, 1e-9));
  }
}

TEST_CASE("a missing eruption table is bad input, a table without a column names it", "[unit][analyse]") {
  CHECK_THROWS_AS(analyse::read_eruption_table(scratch("no-such.csv")), CaseError);
  CHECK_THROWS_WITH(analyse::read_eruption_table(scratch("no-such.csv")), Catch::Contains("no-such.csv"));
  const auto path = scratch("vortex_pairs.csv");
  std::ofstream(path, std::ios::trunc) << "pair,left_track\n0,1\n";
  CHECK_THROWS_AS(analyse::read_eruption_table(path), IoError);
  CHECK_THROWS_WITH(analyse::read_eruption_table(path), Catch::Contains("eruption_time_s"));
}
