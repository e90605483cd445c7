// Provenance: /run carries the case text, the code's identity and the run's settings.
#include <catch2/catch.hpp>

#include <regex>

#include "core/build_info.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/provenance.hpp"
#include "io_test_support.hpp"

using namespace freeboard;
using freeboard::testing::TemporaryDirectory;

TEST_CASE("the /run group holds the case text, git hash, version, flags, threads and command line", "[unit][io]") {
  const TemporaryDirectory directory("provenance");
  const auto path = directory / "run.h5";
  const io::RunProvenance provenance{.case_text = "[run]\nend_time = 0.5 # s\n\n[domain]\nsize = [0.1, 0.3, 0.0096]\n",
                                     .case_path = "cases/reference_bed/case.toml",
                                     .threads = 2,
                                     .command_line = "freeboard run cases/reference_bed/case.toml --threads 2"};
  io::write_hdf5_atomically(path, [&](const io::File& file) { io::write_run_provenance(file, provenance); });

  const io::File file = io::File::open_read_only(path);
  const io::Group run = file.root().open_group("run");
  CHECK(io::read_string_dataset(run, "case_text") == provenance.case_text);
  CHECK(io::read_string_attribute(run, "case_path") == provenance.case_path);
  CHECK(io::read_string_attribute(run, "git_hash") == build_info().git_hash);
  CHECK_FALSE(io::read_string_attribute(run, "git_hash").empty());
  CHECK(io::read_string_attribute(run, "version") == build_info().version);
  CHECK(io::read_string_attribute(run, "build_flags") == build_info().build_flags);
  CHECK(io::read_int64_attribute(run, "threads") == 2);
  CHECK(io::read_string_attribute(run, "command_line") == provenance.command_line);
  const std::string creation_time = io::read_string_attribute(run, "creation_time");
  CHECK(std::regex_match(creation_time, std::regex(R"(\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}Z)")));
}

TEST_CASE("the UTC timestamp is ISO 8601 with a Z suffix", "[unit][io]") {
  const std::string now = io::utc_timestamp_now();
  CHECK(std::regex_match(now, std::regex(R"(\d{4}-(0[1-9]|1[0-2])-\d{2}T\d{2}:\d{2}:\d{2}Z)")));
}
