// What a resume may change without touching the physics: gas frames (output.gas_frame_interval: one
// light file with /gas and the tracers at every multiple of the interval, numbered without gaps, also
// when the run is stopped and resumed with another interval), the start of the time averages (a
// resumed run with a later averages.start_time averages afresh from it) and the neighbour skin (the
// same run to round-off) and the end time (a finished run taken further keeps the averages of the
// window it was run for).
#include <omp.h>

#include <catch2/catch.hpp>

#include <filesystem>

#include "run/case_run.hpp"
#include "run/finished_run_averages.hpp"
#include "run/run_checkpoint.hpp"
#include "core/error.hpp"
#include "casefile/case_config.hpp"
#include "io/gas_fields.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/hdf5_file.hpp"
#include "io/particle_snapshot.hpp"
#include "support/slab_case.hpp"

using namespace freeboard;

namespace {

std::string case_text(double gas_frame_interval, double averages_start = 1e4, const std::string& end_time = "0.012") {
  return testing::slab_case_text({end_time, 400, "0.02"}) + R"(
[output]
snapshot_interval = 0.0
checkpoint_interval = 1.0
gas_frame_interval = )" +
         std::to_string(gas_frame_interval) + "\n[averages]\nstart_time = " + std::to_string(averages_start) +
         "\n[[tracer]]\nname = \"marker\"\ninitial_mass_fraction = 0.5\n";
}

double frame_time(const std::filesystem::path& path) {
  const io::File file = io::File::open_read_only(path);
  return io::read_double_attribute(file.root().open_group("gas"), "time");
}

// Runs `first` in a fresh `directory` for `max_steps` gas steps (53: to 5.3 ms, stopped with a
// checkpoint; 0: to its end) and returns the options that resume it.
run::RunOptions run_and_stop(const std::filesystem::path& directory, const std::string& first, int max_steps = 53) {
  std::filesystem::remove_all(directory);
  run::RunOptions run;
  run.output_directory = directory;
  run.quiet = true;
  run.max_steps = max_steps;
  REQUIRE(run::run_case(casefile::read_case_text(first, "first.toml"), run) == 0);
  run.resume = true;
  run.max_steps = 0;
  return run;
}

double sampled_time(const std::filesystem::path& path) {
  const io::File file = io::File::open_read_only(path);
  return io::read_double_attribute(file.root().open_group("averages"), "sampled_time");
}

int window_files(const std::filesystem::path& directory) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    if (entry.path().filename().string().rfind("averages-", 0) == 0) ++count;
  return count;
}

}  // namespace

TEST_CASE("gas frames come at every multiple of their interval, across a resume with a new interval",
          "[regression][io]") {
  omp_set_num_threads(1);
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_gas_frames_test";
  const run::RunOptions run = run_and_stop(directory, case_text(2e-3));
  REQUIRE(run::run_case(casefile::read_case_text(case_text(1e-3), "second.toml"), run) == 0);

  // 0, 2, 4 ms before the stop; 6, 7, ..., 12 ms after it.
  std::vector<double> expected = {0.0, 2e-3, 4e-3};
  for (int k = 6; k <= 12; ++k) expected.push_back(k * 1e-3);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const auto path = directory / io::gas_frame_file_name(std::int64_t(k));
    REQUIRE(std::filesystem::exists(path));
    // Frame times are step ends: within half a gas step (5e-5 s) of the multiple.
    CHECK(frame_time(path) == Approx(expected[k]).margin(5e-5));
    const io::File file = io::File::open_read_only(path);
    CHECK_FALSE(file.root().has("particles"));
    CHECK(file.root().open_group("gas").has("tracer_marker"));
    CHECK(file.root().open_group("gas").has("particle_velocity"));  // the dome's motion for the eruption analysis
  }
  CHECK_FALSE(std::filesystem::exists(directory / io::gas_frame_file_name(std::int64_t(expected.size()))));
  std::filesystem::remove_all(directory);
}

TEST_CASE("a resume with a later averages.start_time averages afresh from it", "[regression][diagnostics]") {
  omp_set_num_threads(1);
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_resume_averages_test";
  const run::RunOptions run = run_and_stop(directory, case_text(0.0, 0.002));  // 3.3 ms into the first window
  // The command line's check: the later start time is accepted, a change to the physics is refused.
  const auto checkpoint = directory / "checkpoint.h5";
  const casefile::CaseConfig later = casefile::read_case_text(case_text(0.0, 0.008), "second.toml");
  CHECK_NOTHROW(run::case_to_resume(checkpoint, run::read_checkpoint_origin(checkpoint), &later));
  std::string other = case_text(0.0, 0.008);
  other.replace(other.find("count = 400"), 11, "count = 401");
  const casefile::CaseConfig changed = casefile::read_case_text(other, "third.toml");
  CHECK_THROWS_AS(run::case_to_resume(checkpoint, run::read_checkpoint_origin(checkpoint), &changed), CaseError);
  REQUIRE(run::run_case(later, run) == 0);
  const io::File file = io::File::open_read_only(directory / "averages.h5");
  const io::Group averages = file.root().open_group("averages");
  // Samples are the gas steps of 1e-4 s that end after 8 ms (the step ending at 8 ms may count: its
  // accumulated time lies a round-off above or below), each of them sampled up to 12 ms, none before.
  CHECK(io::read_double_attribute(averages, "start_time") == 0.008);
  const double first = io::read_double_attribute(averages, "first_sample_time");
  CHECK(first >= 0.008 - 1e-12);
  CHECK(first <= 0.0081 + 1e-12);
  CHECK(io::read_double_attribute(averages, "sampled_time") == Approx(0.012 - first + 1e-4).margin(1e-12));
  std::filesystem::remove_all(directory);
}

TEST_CASE("a resume with another neighbour skin goes on with the same particles to round-off", "[regression][dem]") {
  omp_set_num_threads(1);
  const auto straight = std::filesystem::temp_directory_path() / "freeboard_resume_skin_straight";
  const auto resumed = std::filesystem::temp_directory_path() / "freeboard_resume_skin_resumed";
  run_and_stop(straight, case_text(0.0), 0);
  // Stopped at 5.3 ms, resumed with twice the default skin (0.48 mm) to 12 ms.
  const run::RunOptions resume = run_and_stop(resumed, case_text(0.0));
  const casefile::CaseConfig wider =
      casefile::read_case_text(case_text(0.0) + "[neighbour]\nskin = 4.8e-4\n", "wider.toml");
  REQUIRE(wider.neighbour.skin == 4.8e-4);
  REQUIRE(run::run_case(wider, resume) == 0);

  const io::ParticleSnapshot a = io::read_particle_snapshot(straight / "final.h5");
  const io::ParticleSnapshot b = io::read_particle_snapshot(resumed / "final.h5");
  REQUIRE(a.particles.size() == b.particles.size());
  double largest_difference = 0.0;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    REQUIRE(a.particles.id[i] == b.particles.id[i]);
    largest_difference = std::max(largest_difference, norm(a.particles.position[i] - b.particles.position[i]));
  }
  // Near misses add no force and each row sums its contacts in ascending order, so the wider list sums
  // the same forces in the same order until a re-sort (timed by rebuilds, binned by skin-sized cells)
  // permutes the slots; then round-off, which 1340 DEM steps of a settling bed grow far below a
  // nanometre, while a contact the restored list missed would move particles by micrometres.
  CHECK(largest_difference < 1e-9);
  const io::File file = io::File::open_read_only(resumed / "final.h5");
  const std::string used = io::read_string_dataset(file.root().open_group("run"), "case_text");
  CHECK(casefile::read_case_text(used, "final.h5").neighbour.skin == 4.8e-4);  // the wider list ran
  std::filesystem::remove_all(straight);
  std::filesystem::remove_all(resumed);
}

TEST_CASE("a finished run taken to a later end time keeps the averages of the window it was run for",
          "[regression][diagnostics]") {
  omp_set_num_threads(1);
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_finished_averages_test";
  const run::RunOptions run = run_and_stop(directory, case_text(0.0, 0.002), 0);
  const double first_window = sampled_time(directory / "averages.h5");
  REQUIRE(first_window == Approx(0.010).margin(1.5e-4));  // 2-12 ms, give or take the step at 2 ms

  REQUIRE(run::run_case(casefile::read_case_text(case_text(0.0, 0.002, "0.015"), "longer.toml"), run) == 0);
  const auto kept = directory / "averages-0.002-0.012s.h5";
  REQUIRE(std::filesystem::exists(kept));
  CHECK(sampled_time(kept) == first_window);
  // The averages go on over the whole longer window, the 3 ms after 12 ms added to the first 10.
  CHECK(sampled_time(directory / "averages.h5") == Approx(first_window + 0.003).margin(1e-12));

  // Taken further once more: the second window is kept beside the first, which stays as it was.
  REQUIRE(run::run_case(casefile::read_case_text(case_text(0.0, 0.002, "0.016"), "longest.toml"), run) == 0);
  CHECK(sampled_time(directory / "averages-0.002-0.015s.h5") == Approx(first_window + 0.003).margin(1e-12));
  CHECK(sampled_time(kept) == first_window);
  CHECK(window_files(directory) == 2);
  std::filesystem::remove_all(directory);
}

TEST_CASE("a run stopped before its end keeps no window when it is resumed", "[regression][diagnostics]") {
  omp_set_num_threads(1);
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_stopped_averages_test";
  const run::RunOptions run = run_and_stop(directory, case_text(0.0, 0.002));
  REQUIRE(run::run_case(casefile::read_case_text(case_text(0.0, 0.002, "0.015"), "longer.toml"), run) == 0);
  CHECK(window_files(directory) == 0);
  std::filesystem::remove_all(directory);
}
