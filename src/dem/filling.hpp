// Filling: initial particle positions in a box, without overlaps, reproducibly from a seed.
//
// Lattice: a simple cubic lattice of spacing s = d (1 + jitter) filled from the bottom up (y is
// vertical), each site offset by a uniform random amount of at most jitter·d/2 per axis, so no two
// particles overlap and a settling bed does not crystallise. Random: random sequential addition
// (uniform trial positions rejected on overlap, checked with a cell hash), which reaches solid
// fractions of about 0.3 and is meant for dilute initial states. Several sizes: the lattice takes the
// spacing of the largest, random addition the sum of the two radii as the overlap distance. A settled bed is then obtained by
// letting the particles fall under gravity (see `settle` in the app and the bench).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"
#include "dem/particles.hpp"
#include "dem/species.hpp"

namespace freeboard::dem {

enum class FillPattern { lattice, random };

struct FillRegion {
  Vec3 lower;  // [m]
  Vec3 upper;  // [m]
};

// Sites that fit in the region for the lattice pattern (the capacity the case check reports).
std::int64_t lattice_capacity(const FillRegion& region, double diameter, double jitter);

// Centres of `count` spheres of the given diameter [m]; throws CaseError if they do not fit.
std::vector<Vec3> fill_positions(const FillRegion& region, std::int64_t count, double diameter, double jitter,
                                 FillPattern pattern, std::uint64_t seed);

// Centres for spheres of the given diameters [m], one per particle in placement order: the lattice has
// the spacing of the largest diameter, random addition tests each pair against the sum of its radii.
std::vector<Vec3> fill_positions(const FillRegion& region, std::span<const double> diameters, double jitter,
                                 FillPattern pattern, std::uint64_t seed);

// A bed of several species (species.hpp): `total` particles shared by mass fraction, or each species'
// own count; diameters drawn per species, mixed, placed; ids 0..n-1, species the index in `species`,
// mass from each particle's diameter and its species' density, the frozen species held.
Particles fill_species(const std::vector<Species>& species, std::int64_t total, const FillRegion& region, double jitter,
                       FillPattern pattern, std::uint64_t seed);

}  // namespace freeboard::dem
