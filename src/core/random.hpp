// SplitMix64: a small, fully specified random generator for reproducible particle placement.
//
// std::uniform_real_distribution is implementation defined, so results would differ between standard
// libraries; this generator (Steele, Lea & Flood 2014) and its [0, 1) conversion are exact and portable.
#pragma once

#include <cstdint>

namespace freeboard {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : m_state(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }

 private:
  std::uint64_t m_state;
};

}  // namespace freeboard
