// The on-the-fly eruption analysis ([eruptions] on_the_fly, analyse/eruption_monitor.hpp) against
// `freeboard analyse eruptions` on the same run's frames, and across a stop and resume. The case is a
// shallow slice of the paper bed (9 x 40 cells, 3360 particles, a 3 cm bed): the 5.64 m/s jet opens a
// channel over the orifice that reaches the surface and erupts at 0.135 s. Also [eruptions] stop_after,
// which ends a run on the analysis's count.
#include <omp.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run/case_run.hpp"
#include "analyse/eruption_snapshot_analysis.hpp"
#include "run/run_checkpoint.hpp"
#include "casefile/case_config.hpp"
#include "io/dem_checkpoint.hpp"
#include "support/quiet_run.hpp"

using namespace freeboard;

namespace {

const char* const case_text = R"(
[run]
end_time = 0.16
time_step = 5e-6
[domain]
size = [0.02952, 0.144, 0.0096]
[flow]
cells = [9, 40, 1]
time_step = 1e-4
[particles]
count = 3360
fill_box_max = [0.02952, 0.03, 0.0096]
fill_jitter = 0.02
[output]
snapshot_interval = 0.0
checkpoint_interval = 0.05
gas_frame_interval = 0.0025
[eruptions]
on_the_fly = true
[[boundary]]
side = "y-low"
kind = "inflow"
  [[boundary.segment]]
  from = [0.0, 0.0, 0.0]
  to = [0.02952, 0.0, 0.0096]
  superficial_velocity = 0.794
  [[boundary.segment]]
  from = [0.00984, 0.0, 0.0]
  to = [0.01968, 0.0, 0.0096]
  superficial_velocity = 5.64
  start_time = 0.02
  ramp_time = 0.005
[[tracer]]
name = "orifice_gas"
diffusivity = 1.1e-5
  [[tracer.injection]]
  from = [0.00984, 0.0, 0.0]
  to = [0.01968, 0.0, 0.0096]
  start_time = 0.02
)";

std::string contents(const std::filesystem::path& path) {
  std::ifstream file(path);
  REQUIRE(file);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

double checkpoint_time(const std::filesystem::path& path) { return io::read_dem_checkpoint_file(path).loop.time; }

}  // namespace

TEST_CASE("the run's eruption tables are those of 'analyse eruptions' on its frames, also across a resume",
          "[regression][diagnostics]") {
  omp_set_num_threads(1);
  const casefile::CaseConfig config = casefile::read_case_text(case_text, "eruptions.toml");
  const auto base = std::filesystem::temp_directory_path() / "freeboard_eruptions_on_the_fly";
  const auto whole = base / "whole", stopped = base / "stopped", analysed = base / "analysed";
  std::filesystem::remove_all(base);

  REQUIRE(run::run_case(config, testing::quiet_run_options(whole)) == 0);
  const std::string table = contents(whole / "eruptions.csv");
  // At least one eruption, or the comparisons below would compare empty tables.
  REQUIRE(std::count(table.begin(), table.end(), '\n') >= 2);

  analyse::EruptionAnalysisOptions analysis;
  analysis.run_directory = whole;
  analysis.quiet = true;
  analysis.output_directory = analysed;
  REQUIRE(analyse::analyse_eruptions(analysis) == 0);
  CHECK(contents(analysed / "eruptions.csv") == table);
  CHECK(contents(analysed / "release_classes.csv") == contents(whole / "release_classes.csv"));

  // Stopped before the eruption, after 700 gas steps (0.07 s, inside the eruption's pre-window from
  // 0.066 s), and resumed: the resumed run replays its frames to 0.07 s and ends with the same tables.
  // The first part runs without the analysis and the resume switches it on, which a resume may do:
  // the replay alone must then rebuild it.
  casefile::CaseConfig without = config;
  without.eruptions.on_the_fly = false;
  run::RunOptions first = testing::quiet_run_options(stopped);
  first.max_steps = 700;
  REQUIRE(run::run_case(without, first) == 0);
  CHECK_FALSE(std::filesystem::exists(stopped / "eruptions.csv"));
  // The resume takes the case with the analysis on, as `run CASE --resume DIR` would check it.
  const auto checkpoint = stopped / "checkpoint.h5";
  const casefile::CaseConfig resumed_case =
      run::case_to_resume(checkpoint, run::read_checkpoint_origin(checkpoint), &config);
  REQUIRE(resumed_case.eruptions.on_the_fly);
  run::RunOptions resumed = testing::quiet_run_options(stopped);
  resumed.resume = true;
  REQUIRE(run::run_case(resumed_case, resumed) == 0);
  CHECK(contents(stopped / "eruptions.csv") == table);
  CHECK(contents(stopped / "release_classes.csv") == contents(whole / "release_classes.csv"));

  // [eruptions] stop_after = 1 ends the run as finished once the first eruption's window has closed (cut
  // to one rise time, to keep the test short), before a run.end_time of 0.4 s; a resume with the same
  // key ends at once.
  casefile::CaseConfig stop_early = config;
  stop_early.run.end_time = 0.4;
  stop_early.eruptions.stop_after = 1;
  stop_early.eruptions.settings.post_window_cap = 1.0;
  const auto early = base / "early";
  REQUIRE(run::run_case(stop_early, testing::quiet_run_options(early)) == 0);
  const double stop_time = checkpoint_time(early / "checkpoint.h5");
  CHECK(stop_time < 0.3);
  // The same first eruption (number, track, t_e), now with its window closed.
  auto first_fields = [](const std::string& text) {
    const std::size_t row = text.find('\n') + 1;
    std::size_t end = row;
    for (int comma = 0; comma < 3; ++comma) end = text.find(',', end) + 1;
    return text.substr(row, end - row);
  };
  const std::string early_table = contents(early / "eruptions.csv");
  CHECK(first_fields(early_table) == first_fields(table));
  run::RunOptions again = testing::quiet_run_options(early);
  again.resume = true;
  REQUIRE(run::run_case(stop_early, again) == 0);
  CHECK(checkpoint_time(early / "checkpoint.h5") == stop_time);  // not one step more
  CHECK(contents(early / "eruptions.csv") == early_table);
  std::filesystem::remove_all(base);
}
