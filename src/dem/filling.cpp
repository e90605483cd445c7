// Filling: lattice with jitter and random sequential addition.
#include "dem/filling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "core/error.hpp"
#include "core/random.hpp"

namespace freeboard::dem {

namespace {

std::array<std::int64_t, 3> sites_per_axis(const FillRegion& region, double diameter, double jitter) {
  const double spacing = diameter * (1.0 + jitter);
  std::array<std::int64_t, 3> sites{};
  for (int a = 0; a < 3; ++a) {
    // The first site sits half a spacing in, so that the jittered sphere stays inside the region.
    const double length = region.upper[a] - region.lower[a] - diameter * (1.0 + jitter);
    sites[a] = length < 0.0 ? 0 : std::int64_t(std::floor(length / spacing + 1e-9)) + 1;
  }
  return sites;
}

std::vector<Vec3> fill_lattice(const FillRegion& region, std::int64_t count, double diameter, double jitter,
                               std::uint64_t seed) {
  const auto sites = sites_per_axis(region, diameter, jitter);
  const double spacing = diameter * (1.0 + jitter);
  const double wobble = 0.5 * jitter * diameter;
  SplitMix64 random(seed);
  std::vector<Vec3> positions;
  positions.reserve(std::size_t(count));
  // Bottom-up: whole horizontal layers (x, z) first, then the next y.
  for (std::int64_t iy = 0; iy < sites[1] && std::int64_t(positions.size()) < count; ++iy)
    for (std::int64_t iz = 0; iz < sites[2] && std::int64_t(positions.size()) < count; ++iz)
      for (std::int64_t ix = 0; ix < sites[0] && std::int64_t(positions.size()) < count; ++ix) {
        const std::int64_t site[3] = {ix, iy, iz};
        Vec3 centre;
        for (int a = 0; a < 3; ++a)
          centre[a] = region.lower[a] + 0.5 * spacing + double(site[a]) * spacing + random.uniform(-wobble, wobble);
        positions.push_back(centre);
      }
  return positions;
}

std::vector<Vec3> fill_random(const FillRegion& region, std::int64_t count, double diameter, std::uint64_t seed) {
  SplitMix64 random(seed);
  const double radius = 0.5 * diameter;
  auto key = [diameter](const Vec3& x, int dx, int dy, int dz) {
    const std::int64_t cx = std::int64_t(std::floor(x[0] / diameter)) + dx;
    const std::int64_t cy = std::int64_t(std::floor(x[1] / diameter)) + dy;
    const std::int64_t cz = std::int64_t(std::floor(x[2] / diameter)) + dz;
    return (cx * 73856093) ^ (cy * 19349663) ^ (cz * 83492791);
  };
  std::unordered_multimap<std::int64_t, std::uint32_t> cells;
  std::vector<Vec3> positions;
  const std::int64_t max_attempts = 200 * count + 1000;
  for (std::int64_t attempt = 0; attempt < max_attempts && std::int64_t(positions.size()) < count; ++attempt) {
    Vec3 trial;
    for (int a = 0; a < 3; ++a) trial[a] = random.uniform(region.lower[a] + radius, region.upper[a] - radius);
    bool free = true;
    for (int dx = -1; dx <= 1 && free; ++dx)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dz = -1; dz <= 1 && free; ++dz) {
          auto [first, last] = cells.equal_range(key(trial, dx, dy, dz));
          for (auto it = first; it != last && free; ++it) {
            const Vec3 d = positions[it->second] - trial;
            free = dot(d, d) >= diameter * diameter;
          }
        }
    if (!free) continue;
    cells.emplace(key(trial, 0, 0, 0), std::uint32_t(positions.size()));
    positions.push_back(trial);
  }
  FREEBOARD_CHECK(std::int64_t(positions.size()) == count, CaseError,
                  "random fill placed only " << positions.size() << " of " << count
                                             << " particles; use the lattice fill or a larger fill box");
  return positions;
}

}  // namespace

std::int64_t lattice_capacity(const FillRegion& region, double diameter, double jitter) {
  const auto sites = sites_per_axis(region, diameter, jitter);
  return sites[0] * sites[1] * sites[2];
}

std::vector<Vec3> fill_positions(const FillRegion& region, std::int64_t count, double diameter, double jitter,
                                 FillPattern pattern, std::uint64_t seed) {
  if (pattern == FillPattern::random) return fill_random(region, count, diameter, seed);
  const std::int64_t capacity = lattice_capacity(region, diameter, jitter);
  FREEBOARD_CHECK(count <= capacity, CaseError,
                  "lattice fill: " << count << " particles do not fit, the box holds " << capacity);
  return fill_lattice(region, count, diameter, jitter, seed);
}

}  // namespace freeboard::dem
