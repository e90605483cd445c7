// The file name of a kept averaging window: one name per window, read back exactly.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "run/finished_run_averages.hpp"

using namespace freeboard::run;

TEST_CASE("a kept averaging window is named by its start and end in seconds", "[unit][app]") {
  CHECK(window_averages_file_name(1.0, 3.0) == "averages-1.0-3.0s.h5");
  CHECK(window_averages_file_name(0.002, 0.012) == "averages-0.002-0.012s.h5");
  CHECK(seconds_label(2.5) == "2.5");
  CHECK(seconds_label(10.0) == "10.0");
  // A sum of steps is rarely a short decimal: the label keeps every digit, so that two windows that
  // differ by a round-off never share a file.
  const double sum = 0.1 + 0.2;
  CHECK(seconds_label(sum) == "0.30000000000000004");
  CHECK(std::strtod(seconds_label(sum).c_str(), nullptr) == sum);
  CHECK(seconds_label(0.3) == "0.3");
}
