// run.log pieces: the case digest is FNV-1a 64 (published test vectors), and the progress estimate
// aims at the end of this start of the run.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "run/progress_report.hpp"
#include "run/run_journal.hpp"

using namespace freeboard;

TEST_CASE("the case digest is FNV-1a 64", "[unit][run]") {
  CHECK(freeboard::fnv1a_64("") == 0xcbf29ce484222325ULL);
  CHECK(freeboard::fnv1a_64("a") == 0xaf63dc4c8601ec8cULL);
  CHECK(freeboard::fnv1a_64("foobar") == 0x85944171f73967e8ULL);
}

TEST_CASE("a progress line gives time, steps, rates and the time left to the end of this start", "[unit][run]") {
  const auto path = std::filesystem::temp_directory_path() / "freeboard_progress_report_test.log";
  std::filesystem::remove(path);
  run::RunJournal journal(path);
  // 100 particles, 20 DEM steps per loop step; from t = 1 s to 1.5 s (the --max-steps end) at 0.01 s
  // of simulated time per wall second after 10 s: 40 s left.
  const run::ProgressReport report(journal, false, {1.5, 100, 20}, 1.0);
  CHECK(report.line(1.1, 50, 10.0) ==
        "t = 1.100000 s of 1.500000 s, 50 steps in 10 s, 5 steps/s, 1e+04 particle-steps/s, ETA 40 s");
}
