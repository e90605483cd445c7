// `freeboard pool eruptions` (analyse/eruption_pooling.hpp): of two eruption tables, the rows with a
// complete window and t_e >= T are kept, as written, behind their table's index, and the class
// frequencies are those of the kept rows alone; tables of other columns are refused.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "analyse/eruption_pooling.hpp"
#include "analyse/eruption_table.hpp"
#include "core/error.hpp"
#include "diagnostics/release_frequencies.hpp"
#include "support/approx.hpp"
#include "support/text_lines.hpp"

using namespace freeboard;
using freeboard::testing::approx;
using freeboard::testing::lines_of;

namespace {

const std::filesystem::path directory = std::filesystem::temp_directory_path() / "freeboard_eruption_pooling_test";

diagnostics::EruptionEvent eruption(double time, diagnostics::ReleaseClass release_class, bool is_complete,
                                    double rise_velocity) {
  diagnostics::EruptionEvent event;
  event.eruption_time = time;
  event.release_class = release_class;
  event.is_window_complete = is_complete;
  event.rise_velocity = rise_velocity;
  event.track_frames = 20;
  event.half_width = 0.05;
  return event;
}

std::filesystem::path write_table(const std::string& name, std::vector<diagnostics::EruptionEvent> events) {
  std::filesystem::create_directories(directory);
  const auto path = directory / name;
  std::ofstream out(path, std::ios::trunc);
  io::write_csv(out, analyse::eruption_table(analyse::eruption_report(std::move(events), 2.0)));
  return path;
}
}  // namespace

TEST_CASE("pooled eruptions: complete windows after T from every table, classed together", "[unit][analyse]") {
  using diagnostics::ReleaseClass;
  std::filesystem::remove_all(directory);
  const auto first =
      write_table("first.csv", {eruption(0.7, ReleaseClass::flank, true, 0.4),  // start-up: before T
                                eruption(1.2, ReleaseClass::apex_biased, true, 0.6),
                                eruption(1.5, ReleaseClass::flank, false, 0.5)});  // cut by the segment's end
  const auto second = write_table("second.csv", {eruption(1.1, ReleaseClass::flank, true, 0.4),
                                                 eruption(2.0, ReleaseClass::flank, true, 0.8)});
  analyse::EruptionPoolOptions options{directory / "pooled", {first, second}, 1.0, 2.0};
  REQUIRE(analyse::pool_eruptions(options) == 0);

  const std::vector<std::string> rows = lines_of(directory / "pooled" / "eruptions.csv");
  REQUIRE(rows.size() == 4);
  CHECK(rows[0] == "table," + lines_of(first)[0]);
  CHECK(rows[1] == "0," + lines_of(first)[2]);  // the 1.2 s row of the first table, as written
  CHECK(rows[2] == "1," + lines_of(second)[1]);
  CHECK(rows[3] == "1," + lines_of(second)[2]);

  // Classes over the three kept rows: P2 1 of 3, P4 2 of 3 with alpha = u_b / u_i = (0.4 + 0.8) / 2 / 2.
  std::ifstream classes(directory / "pooled" / "release_classes.csv");
  const io::ColumnTable table = io::read_csv(classes, "release_classes.csv");
  const io::TableColumn& count = io::find_column(table, "count", "");
  const io::TableColumn& n = io::find_column(table, "n", "");
  const io::TableColumn& lower = io::find_column(table, "lower_95", "");
  const io::TableColumn& alpha = io::find_column(table, "mean_alpha", "");
  const auto row_of = [](ReleaseClass release_class) { return std::size_t(release_class); };
  CHECK(count.values[row_of(ReleaseClass::apex_biased)] == 1.0);
  CHECK(count.values[row_of(ReleaseClass::flank)] == 2.0);
  CHECK(count.values[row_of(ReleaseClass::nose_pocket)] == 0.0);
  CHECK(n.values[0] == 3.0);
  CHECK(lower.values[row_of(ReleaseClass::flank)] == approx(diagnostics::wilson_interval(2, 3).lower, 0.0, 1e-8));
  CHECK(alpha.values[row_of(ReleaseClass::flank)] == approx(0.3, 0.0, 1e-8));
  CHECK(alpha.values[row_of(ReleaseClass::apex_biased)] == approx(0.3, 0.0, 1e-8));
}

TEST_CASE("pooled eruptions: a missing table is bad input, a table of other columns an IoError", "[unit][analyse]") {
  std::filesystem::remove_all(directory);
  const auto table = write_table("table.csv", {eruption(1.2, diagnostics::ReleaseClass::homogeneous, true, 0.5)});
  CHECK_THROWS_AS(analyse::pool_eruptions({directory / "out", {table, directory / "no-such.csv"}, 0.0, 0.0}),
                  CaseError);
  std::ofstream(directory / "other.csv") << "eruption,eruption_time_s\n0,1.5\n";
  CHECK_THROWS_AS(analyse::pool_eruptions({directory / "out", {table, directory / "other.csv"}, 0.0, 0.0}), IoError);
  CHECK_FALSE(std::filesystem::exists(directory / "out" / "release_classes.csv"));
  std::filesystem::remove_all(directory);
}
