// FNV-1a, 64 bits (Fowler, Noll, Vo; offset basis 0xcbf29ce484222325, prime 0x100000001b3): a fast
// digest of a text, for telling two case texts apart and for the checksum of a stored string.
#pragma once

#include <cstdint>
#include <string_view>

namespace freeboard {

inline std::uint64_t fnv1a_64(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char character : text) {
    hash ^= std::uint64_t(static_cast<unsigned char>(character));
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace freeboard
