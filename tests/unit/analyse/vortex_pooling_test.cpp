// `freeboard pool vortices` (analyse/vortex_pooling.hpp): of two eruption-vortex tables written by the
// run's own table code (analyse/vortex_tables.hpp), the rows with a complete window and t_e >= T are
// kept as written behind their table's index, and the toroidal-pair fraction, its Wilson interval,
// the mean delay and the status counts are those of the kept rows alone; a table with a status the
// matcher does not know is refused.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "analyse/vortex_pooling.hpp"
#include "analyse/vortex_tables.hpp"
#include "core/error.hpp"
#include "diagnostics/release_frequencies.hpp"
#include "support/text_lines.hpp"

using namespace freeboard;
using freeboard::testing::lines_of;

namespace {

const std::filesystem::path directory = std::filesystem::temp_directory_path() / "freeboard_vortex_pooling_test";

struct Row {
  double eruption_time;
  bool is_complete;
  diagnostics::SignatureStatus status;
  double delay;
};

std::filesystem::path write_table(const std::string& name, const std::vector<Row>& rows) {
  std::vector<diagnostics::EruptionEvent> events;
  std::vector<diagnostics::EruptionVortexMatch> matches;
  for (const Row& row : rows) {
    diagnostics::EruptionEvent event;
    event.eruption_time = row.eruption_time;
    diagnostics::EruptionVortexMatch match;
    match.eruption = events.size();
    match.status = row.status;
    match.is_window_complete = row.is_complete;
    match.delay = row.delay;
    events.push_back(event);
    matches.push_back(match);
  }
  std::filesystem::create_directories(directory);
  const auto path = directory / name;
  std::ofstream out(path, std::ios::trunc);
  io::write_csv(out, analyse::eruption_vortex_table(matches, events));
  return path;
}
}  // namespace

TEST_CASE("pooled vortices: complete windows after T from every table, the pair fraction of those", "[unit][analyse]") {
  using diagnostics::SignatureStatus;
  std::filesystem::remove_all(directory);
  const auto first = write_table("first.csv", {{0.7, true, SignatureStatus::toroidal_pair, 0.05},  // before T
                                               {1.2, true, SignatureStatus::toroidal_pair, 0.10},
                                               {1.5, false, SignatureStatus::toroidal_pair, 0.02}});  // cut by the end
  const auto second = write_table("second.csv", {{1.1, true, SignatureStatus::off_axis, 0.03},
                                                 {2.0, true, SignatureStatus::toroidal_pair, 0.20},
                                                 {2.4, true, SignatureStatus::no_pair_in_window, 0.0}});
  const auto out = directory / "pooled";
  const analyse::VortexPool pool = analyse::pool_vortex_tables({out, {first, second}, 1.0});

  const std::vector<std::string> rows = lines_of(out / "eruption_vortices.csv");
  REQUIRE(rows.size() == 5);
  CHECK(rows[0] == "table," + lines_of(first)[0]);
  CHECK(rows[1] == "0," + lines_of(first)[2]);
  CHECK(rows[2] == "1," + lines_of(second)[1]);
  CHECK(rows[4] == "1," + lines_of(second)[3]);

  // Kept: 1.2 s (pair), 1.1 s (off-axis), 2.0 s (pair), 2.4 s (none): 2 of 4, delays 0.10 and 0.20.
  CHECK(pool.rows.n_incomplete == 1);
  CHECK(pool.rows.n_before == 1);
  CHECK(pool.frequency.n_eruptions == 4);
  CHECK(pool.frequency.n_with_signature == 2);
  CHECK(pool.frequency.fraction == 0.5);
  CHECK(pool.frequency.interval.lower == diagnostics::wilson_interval(2, 4).lower);
  CHECK(pool.mean_delay == Approx(0.15).epsilon(1e-12));  // two delays written to 9+ digits and averaged
  const auto count_of = [&](SignatureStatus status) { return pool.status_counts[std::size_t(status)]; };
  CHECK(count_of(SignatureStatus::toroidal_pair) == 2);
  CHECK(count_of(SignatureStatus::off_axis) == 1);
  CHECK(count_of(SignatureStatus::no_pair_in_window) == 1);
  CHECK(count_of(SignatureStatus::not_level) == 0);
}

TEST_CASE("pooled vortices: a missing table is bad input, an unknown status an IoError", "[unit][analyse]") {
  std::filesystem::remove_all(directory);
  const auto table = write_table("table.csv", {{1.2, true, diagnostics::SignatureStatus::off_axis, 0.0}});
  CHECK_THROWS_AS(analyse::pool_vortex_tables({directory / "out", {table, directory / "no-such.csv"}, 0.0}), CaseError);
  std::vector<std::string> lines = lines_of(table);
  lines[1].replace(lines[1].rfind(",off-axis"), std::string(",off-axis").size(), ",sideways");
  std::ofstream(directory / "bad.csv") << lines[0] << "\n" << lines[1] << "\n";
  CHECK_THROWS_AS(analyse::pool_vortex_tables({directory / "out", {table, directory / "bad.csv"}, 0.0}), IoError);
  CHECK_FALSE(std::filesystem::exists(directory / "out" / "eruption_vortices.csv"));
  std::filesystem::remove_all(directory);
}
