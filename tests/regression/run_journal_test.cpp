// run.log: a run's banner (version, git hash, build flags, case path and the digest of its resolved
// text, threads, fresh or resumed and from when), its progress lines and its stop reason, appended
// across a resume; the key=value summary on stdout is not in it.
#include <omp.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "casefile/case_config.hpp"
#include "core/build_info.hpp"
#include "run/case_run.hpp"
#include "run/run_journal.hpp"
#include "support/quiet_run.hpp"
#include "support/slab_case.hpp"
#include "support/text_lines.hpp"

using namespace freeboard;

namespace {

std::size_t count_starting(const std::vector<std::string>& lines, const std::string& prefix) {
  std::size_t count = 0;
  for (const std::string& line : lines) count += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return count;
}

bool has_line(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

}  // namespace

TEST_CASE("run.log holds the banner, progress and stop reason of each start of a run", "[regression][run]") {
  omp_set_num_threads(1);
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_run_journal_test";
  std::filesystem::remove_all(directory);
  const std::string text = testing::slab_case_text({"0.002", 400, "0.02"}) +
                           "[output]\nsnapshot_interval = 0.001\ncheckpoint_interval = 0.001\n";
  const casefile::CaseConfig config = casefile::read_case_text(text, "slab.toml");
  run::RunOptions options = testing::quiet_run_options(directory, 12);
  options.command_line = "freeboard run slab.toml --max-steps 12";
  REQUIRE(run::run_case(config, options) == 0);

  std::vector<std::string> lines = testing::lines_of(directory / "run.log");
  REQUIRE(!lines.empty());
  CHECK(lines[0].rfind("== freeboard run, ", 0) == 0);
  const BuildInfo& build = build_info();
  CHECK(has_line(lines, "version: " + build.version + " (git " + build.git_hash + ")"));
  CHECK(has_line(lines, "build flags: " + build.build_flags));
  CHECK(has_line(lines, "command line: freeboard run slab.toml --max-steps 12"));
  char digest[32];
  std::snprintf(digest, sizeof(digest), "%016llx",
                static_cast<unsigned long long>(freeboard::fnv1a_64(config.resolved_text)));
  CHECK(has_line(lines, "case: slab.toml (resolved text FNV-1a 64: " + std::string(digest) + ")"));
  CHECK(has_line(lines, "threads: 1"));
  CHECK(has_line(lines, "start: fresh at t = 0 s, step 0"));
  // One progress line at the checkpoint at 1 ms and one at the final checkpoint; the estimate aims at
  // the 12th step (1.2 ms), not at run.end_time.
  CHECK(count_starting(lines, "progress: t = ") == 2);
  CHECK(lines[lines.size() - 2].rfind("progress: t = 0.001200 s of 0.001200 s, 12 steps in ", 0) == 0);
  CHECK(lines.back() == "stop: paused by --max-steps 12");

  options.resume = true;
  options.max_steps = 0;
  REQUIRE(run::run_case(config, options) == 0);
  lines = testing::lines_of(directory / "run.log");
  CHECK(count_starting(lines, "== freeboard run, ") == 2);
  CHECK(has_line(lines, "stop: paused by --max-steps 12"));
  CHECK(has_line(lines, "start: resumed at t = 0.0012 s, step 240"));
  CHECK(lines.back() == "stop: finished at run.end_time");
  // stdout keeps the summary; run.log holds no key=value lines.
  CHECK(count_starting(lines, "status=") == 0);
}
