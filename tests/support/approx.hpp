// approx: the one floating-point comparison of the test suite.
//
// `approx(expected, abs, rel)` accepts |actual - expected| <= max(abs, rel * |expected|). Every use
// states the reason for its tolerance in a comment beside it (STYLE.md, Tests).
#pragma once

#include <catch2/catch.hpp>

namespace freeboard::testing {

inline Catch::Detail::Approx approx(double expected, double abs_tolerance, double rel_tolerance) {
  return Catch::Detail::Approx(expected).margin(abs_tolerance).epsilon(rel_tolerance);
}

}  // namespace freeboard::testing
