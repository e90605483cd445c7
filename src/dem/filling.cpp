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

// Random sequential addition of spheres of the given diameters, in order; the cell hash has the
// largest diameter as its cell size, so that every possible overlap is in the 27 cells around a trial.
std::vector<Vec3> fill_random(const FillRegion& region, std::span<const double> diameters, std::uint64_t seed) {
  SplitMix64 random(seed);
  const std::int64_t count = std::int64_t(diameters.size());
  const double diameter = *std::max_element(diameters.begin(), diameters.end());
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
    const double radius = 0.5 * diameters[positions.size()];
    Vec3 trial;
    for (int a = 0; a < 3; ++a) trial[a] = random.uniform(region.lower[a] + radius, region.upper[a] - radius);
    bool free = true;
    for (int dx = -1; dx <= 1 && free; ++dx)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dz = -1; dz <= 1 && free; ++dz) {
          auto [first, last] = cells.equal_range(key(trial, dx, dy, dz));
          for (auto it = first; it != last && free; ++it) {
            const Vec3 d = positions[it->second] - trial;
            const double touching = radius + 0.5 * diameters[it->second];
            free = dot(d, d) >= touching * touching;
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
  if (pattern == FillPattern::random)
    return fill_random(region, std::vector<double>(std::size_t(count), diameter), seed);
  const std::int64_t capacity = lattice_capacity(region, diameter, jitter);
  FREEBOARD_CHECK(count <= capacity, CaseError,
                  "lattice fill: " << count << " particles do not fit, the box holds " << capacity);
  return fill_lattice(region, count, diameter, jitter, seed);
}

}  // namespace freeboard::dem

namespace freeboard::dem {

std::vector<Vec3> fill_positions(const FillRegion& region, std::span<const double> diameters, double jitter,
                                 FillPattern pattern, std::uint64_t seed) {
  if (diameters.empty()) return {};
  if (pattern == FillPattern::random) return fill_random(region, diameters, seed);
  const double largest = *std::max_element(diameters.begin(), diameters.end());
  return fill_positions(region, std::int64_t(diameters.size()), largest, jitter, pattern, seed);
}

Particles fill_species(const std::vector<Species>& species, std::int64_t total, const FillRegion& region, double jitter,
                       FillPattern pattern, std::uint64_t seed) {
  // 1. Every species' diameters, species after species, from a stream of its own.
  const std::vector<std::int64_t> counts = species_counts(species, total);
  SplitMix64 size_random(seed ^ 0x5DEECE66Dull);
  std::vector<double> diameters;
  std::vector<std::uint16_t> kinds;
  for (std::size_t s = 0; s < species.size(); ++s) {
    const std::vector<double> drawn = draw_diameters(species[s], counts[s], size_random);
    diameters.insert(diameters.end(), drawn.begin(), drawn.end());
    kinds.insert(kinds.end(), drawn.size(), std::uint16_t(s));
  }
  // 2. Mixed (Fisher-Yates), so that a lattice filled from the bottom up is not layered by species.
  SplitMix64 shuffle_random(seed ^ 0x9E3779B97F4A7C15ull);
  for (std::size_t i = diameters.size(); i > 1; --i) {
    const std::size_t j = std::size_t(shuffle_random.next() % i);
    std::swap(diameters[i - 1], diameters[j]);
    std::swap(kinds[i - 1], kinds[j]);
  }
  // 3. Places, then the particles with their own mass and the frozen species held.
  const std::vector<Vec3> centres = fill_positions(region, diameters, jitter, pattern, seed);
  Particles particles;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Species& kind = species[kinds[i]];
    const double radius = 0.5 * diameters[i];
    particles.add(ParticleId(i), kinds[i], radius, sphere_mass(radius, kind.density), centres[i]);
    if (kind.frozen) particles.freeze(i);
  }
  return particles;
}

}  // namespace freeboard::dem
