// `freeboard analyse` takes the same diagnostics from saved snapshots as the run takes on the fly: with
// a snapshot at every gas step (and a bubble frame at every gas step), the bubbles, tracks and bed
// surface it writes are the run's own, row for row, and its time averages equal the run's to round-off
// (the only difference: the sample weights are differences of snapshot times instead of the step).
#include <omp.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run/case_run.hpp"
#include "analyse/snapshot_analysis.hpp"
#include "casefile/case_config.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/hdf5_file.hpp"
#include "support/slab_case.hpp"

using namespace freeboard;

namespace {

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<double> averaged(const std::filesystem::path& path, const std::string& name,
                             std::vector<std::size_t> shape) {
  const io::File file = io::File::open_read_only(path);
  return io::read_shaped_dataset(file.root().open_group("averages"), name, shape);
}

}  // namespace

TEST_CASE("analyse: diagnostics from snapshots at every gas step equal the run's own", "[regression][diagnostics]") {
  omp_set_num_threads(1);
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_snapshot_analysis_test";
  std::filesystem::remove_all(directory);
  // A small jetted slab: the jet opens a void in the first few milliseconds.
  const casefile::CaseConfig config = casefile::read_case_text(testing::slab_case_text({"0.03", 2400, "0.02"}) + R"(
[output]
snapshot_interval = 1e-4
checkpoint_interval = 1.0
[bubbles]
interval = 1e-4
[averages]
start_time = 0.01
[[boundary]]
side = "y-low"
kind = "inflow"
  [[boundary.segment]]
  from = [0.0, 0.0, 0.0]
  to = [0.033, 0.0, 0.0096]
  superficial_velocity = 0.8
  [[boundary.segment]]
  from = [0.0132, 0.0, 0.0]
  to = [0.0198, 0.0, 0.0096]
  superficial_velocity = 5.64
)",
                                                               "snapshot_analysis_test.toml");
  run::RunOptions run;
  run.output_directory = directory;
  run.quiet = true;
  REQUIRE(run::run_case(config, run) == 0);
  analyse::AnalysisOptions analysis;
  analysis.run_directory = directory;
  analysis.quiet = true;
  REQUIRE(analyse::analyse_snapshots(analysis) == 0);

  // The frame at t = 0 comes from the first snapshot only (the run takes frames after its steps).
  std::string run_bubbles = contents(directory / "bubbles.csv");
  std::string run_surface = contents(directory / "bed_surface.csv");
  const std::string from_bubbles = contents(directory / "from-snapshots" / "bubbles.csv");
  std::string from_surface = contents(directory / "from-snapshots" / "bed_surface.csv");
  const std::size_t header_end = from_surface.find('\n') + 1;
  from_surface.erase(header_end, from_surface.find('\n', header_end) + 1 - header_end);
  CHECK(std::count(run_bubbles.begin(), run_bubbles.end(), '\n') > 10);  // the jet's void, many frames
  CHECK(from_bubbles == run_bubbles);
  CHECK(from_surface == run_surface);
  CHECK(contents(directory / "from-snapshots" / "bubble_tracks.csv").find("\n0,") != std::string::npos);

  const std::vector<std::size_t> cells = {1, 17, 10}, vectors = {1, 17, 10, 3};
  for (const auto& [name, shape] :
       {std::pair{"void_fraction", cells}, std::pair{"interstitial_velocity", vectors},
        std::pair{"superficial_velocity", vectors}, std::pair{"particle_velocity", vectors}}) {
    const std::vector<double> live = averaged(directory / "averages.h5", name, shape);
    const std::vector<double> from = averaged(directory / "from-snapshots" / "averages.h5", name, shape);
    REQUIRE(from.size() == live.size());
    double largest_difference = 0.0, largest = 0.0;
    for (std::size_t k = 0; k < live.size(); ++k) {
      if (std::isnan(live[k])) {
        CHECK(std::isnan(from[k]));
        continue;
      }
      largest_difference = std::max(largest_difference, std::fabs(from[k] - live[k]));
      largest = std::max(largest, std::fabs(live[k]));
    }
    INFO(name << ": largest difference " << largest_difference << " of " << largest);
    // Weights t_k - t_(k-1) against dt: relative round-off of the times, 1e-12 of 1e-4 s.
    CHECK(largest_difference <= 1e-9 * largest);
  }
  std::filesystem::remove_all(directory);
}
