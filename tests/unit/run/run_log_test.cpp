// The run logs: a resumed run continues each CSV log from its checkpoint without gaps, repeats or a
// cut-off line.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run/run_log.hpp"
#include "core/error.hpp"

using namespace freeboard;
using namespace freeboard::run;

namespace {

constexpr const char* header = "step,time_s,value\n";

std::filesystem::path scratch_log(const std::string& text) {
  const auto directory = std::filesystem::temp_directory_path() / "freeboard_run_log_test";
  std::filesystem::create_directories(directory);
  // One file per process: ctest runs the cases of this file side by side.
  const auto path = directory / ("log_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path, std::ios::trunc) << text;
  return path;
}

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("run log: a fresh log holds the header only, replacing an old file", "[unit][run]") {
  const auto path = scratch_log("old,stuff\n1,2\n");
  { std::ofstream log = open_run_log(path, header, 1, std::nullopt); }
  CHECK(contents(path) == header);
}

TEST_CASE("run log: resuming keeps the rows up to the checkpoint time and appends after them", "[unit][run]") {
  // Rows after the checkpoint (t = 0.2) came from the killed run and are replayed; the last is cut off.
  const auto path = scratch_log(std::string(header) +
                                "1,0.10000000000000001,a\n2,0.20000000000000001,b\n3,0.30000000000000004,c\n4,0.4");
  {
    std::ofstream log = open_run_log(path, header, 1, LogResume{0.20000000000000001, 0.1});
    log << "3,0.30000000000000004,replayed\n";
  }
  CHECK(contents(path) ==
        std::string(header) + "1,0.10000000000000001,a\n2,0.20000000000000001,b\n3,0.30000000000000004,replayed\n");
  CHECK_FALSE(std::filesystem::exists(path.string() + ".tmp"));
}

TEST_CASE("run log: the row of the checkpoint's step is kept when another clock wrote it", "[unit][run]") {
  // The bubble rows carry the gas clock, the checkpoint the DEM clock: at 3 s of the reference bed
  // (0.1 ms gas steps of 20 DEM steps) they read 3.0000000000019065 and 2.9999999999710107. That row
  // belongs to the checkpoint's step and is not replayed; the next step's row, 0.1 ms later, is.
  const auto path = scratch_log(std::string(header) +
                                "29999,2.9999000000019,a\n30000,3.0000000000019065,b\n30001,3.0001000000019,c\n");
  { std::ofstream log = open_run_log(path, header, 1, LogResume{2.9999999999710107, 1e-4}); }
  CHECK(contents(path) == std::string(header) + "29999,2.9999000000019,a\n30000,3.0000000000019065,b\n");
}

TEST_CASE("run log: a missing log is started afresh, a log of another kind is refused", "[unit][run]") {
  auto path = scratch_log("");
  std::filesystem::remove(path);
  { std::ofstream log = open_run_log(path, header, 1, LogResume{0.5, 0.1}); }
  CHECK(contents(path) == header);
  path = scratch_log("time_s,tracer\n0.1,x\n");
  CHECK_THROWS_AS(open_run_log(path, header, 1, LogResume{0.5, 0.1}), IoError);
  CHECK_THROWS_WITH(open_run_log(path, header, 1, LogResume{0.5, 0.1}), Catch::Matchers::Contains("time_s,tracer"));
  CHECK(contents(path) == "time_s,tracer\n0.1,x\n");
}
