// same_bytes: whether two arrays hold the same bytes, for the restart tests, whose runs must reproduce
// the arithmetic exactly (a tolerance, or even ==, would let -0.0 pass for 0.0 and NaN fail itself).
#pragma once

#include <cstring>
#include <vector>

namespace freeboard::testing {

template <class Value>
bool same_bytes(const std::vector<Value>& a, const std::vector<Value>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Value)) == 0);
}

}  // namespace freeboard::testing
