// Reading a case file from disk: the file name in every message, missing files.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "casefile/case_config.hpp"
#include "core/error.hpp"

using Catch::Matchers::Contains;
using freeboard::CaseError;
using freeboard::casefile::read_case_file;

namespace {

// Writes `text` to a file in the test's working directory and returns its path.
std::string write_case(const std::string& name, const std::string& text) {
  std::ofstream(name) << text;
  return name;
}

std::string error_of_file(const std::string& path) {
  try {
    (void)read_case_file(path);
  } catch (const CaseError& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a case file is read from disk", "[unit][casefile]") {
  const std::string path = write_case("casefile_good.toml", "[particles]\ncount = 100\n");
  const auto config = read_case_file(path);
  CHECK(config.source_path == path);
  CHECK(config.particles.count == 100);
  std::filesystem::remove(path);
}

TEST_CASE("a missing case file is a CaseError naming the path", "[unit][casefile]") {
  CHECK_THAT(error_of_file("no/such/case.toml"), Contains("no/such/case.toml: cannot open the case file"));
  CHECK_THAT(error_of_file("."), Contains(".: cannot read the case file: it is a directory"));
}

TEST_CASE("problems in a case file name the file and line", "[unit][casefile]") {
  const std::string path = write_case("casefile_bad.toml", "[contact]\n\nrestitution = 1.5\n");
  CHECK(error_of_file(path) == "casefile_bad.toml:3: [contact] restitution = 1.5: must be in (0, 1]");
  std::filesystem::remove(path);
}

TEST_CASE("a syntax error in a case file names the file, line and column", "[unit][casefile]") {
  const std::string path = write_case("casefile_syntax.toml", "[run]\nend_time = 0.1\nseed = = 3\n");
  CHECK_THAT(error_of_file(path), Contains("casefile_syntax.toml:3:") && Contains("TOML syntax error"));
  std::filesystem::remove(path);
}
