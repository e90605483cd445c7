// Filling places non-overlapping particles inside the box, reproducibly, and refuses impossible fills.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.hpp"
#include "core/random.hpp"
#include "dem/filling.hpp"
#include "dem/species.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using freeboard::testing::approx;

TEST_CASE("lattice and random fills place non-overlapping spheres inside the region", "[unit][dem][filling]") {
  const double d = 1.2e-3;
  const dem::FillRegion region{{{0.0, 0.0, 0.0}}, {{0.02, 0.02, 0.0096}}};
  for (auto pattern : {dem::FillPattern::lattice, dem::FillPattern::random}) {
    const auto centres = dem::fill_positions(region, 400, d, 0.1, pattern, 4);
    REQUIRE(centres.size() == 400);
    for (std::size_t i = 0; i < centres.size(); ++i) {
      for (int a = 0; a < 3; ++a) {
        CHECK(centres[i][a] >= region.lower[a] + 0.5 * d - 1e-15);
        CHECK(centres[i][a] <= region.upper[a] - 0.5 * d + 1e-15);
      }
      for (std::size_t j = i + 1; j < centres.size(); ++j) CHECK(norm(centres[j] - centres[i]) >= d * (1 - 1e-12));
    }
    CHECK(centres == dem::fill_positions(region, 400, d, 0.1, pattern, 4));
  }
  CHECK_THROWS_AS(dem::fill_positions(region, 100000, d, 0.1, dem::FillPattern::lattice, 4), CaseError);
}

TEST_CASE("a fill of a listed size distribution reproduces its moments", "[unit][dem][filling]") {
  // Mass fractions 0.2, 0.5, 0.3 of 0.8, 1.0 and 1.4 mm: number fractions w_k / d_k^3 normalised, so
  // the 600 particles hold 0.8 mm : 1.0 mm : 1.4 mm = 0.3909 : 0.5004 : 0.1094 of them.
  dem::Species glass;
  glass.distribution = dem::SizeDistribution::table;
  glass.diameters = {0.8e-3, 1.0e-3, 1.4e-3};
  glass.fractions = {0.2, 0.5, 0.3};
  glass.fraction_basis = dem::FractionBasis::mass;
  glass.count = 600;
  const dem::FillRegion region{{{0.0, 0.0, 0.0}}, {{0.03, 0.03, 0.0096}}};
  const dem::Particles bed = dem::fill_species({glass}, 0, region, 0.1, dem::FillPattern::lattice, 7);
  REQUIRE(bed.size() == 600);
  double mass[3] = {}, number[3] = {}, total_mass = 0.0, sum_d = 0.0, sum_d2 = 0.0, sum_d3 = 0.0;
  for (std::size_t i = 0; i < bed.size(); ++i) {
    const double d = 2.0 * bed.radius[i];
    const int k = d < 0.9e-3 ? 0 : d < 1.2e-3 ? 1 : 2;
    number[k] += 1.0;
    mass[k] += bed.mass[i];
    total_mass += bed.mass[i];
    sum_d += d;
    sum_d2 += d * d;
    sum_d3 += d * d * d;
    CHECK(bed.mass[i] == dem::sphere_mass(0.5 * d, glass.density));
  }
  // Counts of a largest-remainder rounding: within one particle of 600 x the number fraction.
  const double weights[3] = {0.2 / 0.512, 0.5 / 1.0, 0.3 / 2.744};
  const double weight_sum = weights[0] + weights[1] + weights[2];
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(number[k] - 600.0 * weights[k] / weight_sum) < 1.0);
    // One particle of 1.4 mm is 0.4 % of the mass: the mass fractions to within that.
    CHECK(mass[k] / total_mass == approx(glass.fractions[k], 0.004, 0.0));
  }
  // The Sauter mean of the table, sum w_k / sum (w_k / d_k) = 1.0432 mm for mass fractions w.
  const double sauter = 1.0 / (0.2 / 0.8e-3 + 0.5 / 1.0e-3 + 0.3 / 1.4e-3);
  CHECK(sum_d3 / sum_d2 == approx(sauter, 0.0, 0.002));
  // Number mean: sum n_k d_k / N.
  double mean = 0.0;
  for (int k = 0; k < 3; ++k) mean += weights[k] / weight_sum * glass.diameters[k];
  CHECK(sum_d / 600.0 == approx(mean, 0.0, 0.002));
}

TEST_CASE("a normal and a log-normal size distribution have their mean and spread, inside the clip",
          "[unit][dem][filling]") {
  for (auto distribution : {dem::SizeDistribution::normal, dem::SizeDistribution::log_normal}) {
    dem::Species species;
    species.distribution = distribution;
    species.diameter = 1.0e-3;
    species.standard_deviation = 0.1e-3;
    species.minimum_diameter = 0.5e-3;
    species.maximum_diameter = 1.5e-3;
    SplitMix64 random(11);
    const std::vector<double> drawn = dem::draw_diameters(species, 20000, random);
    double sum = 0.0, sum_squares = 0.0;
    for (double d : drawn) {
      CHECK((d >= 0.5e-3 && d <= 1.5e-3));
      sum += d;
      sum_squares += d * d;
    }
    const double mean = sum / 20000.0, spread = std::sqrt(sum_squares / 20000.0 - mean * mean);
    // 5 sigma clip: the truncation removes < 1e-6 of either law. Sampling error of the mean
    // 0.1/sqrt(20000) = 7e-4 relative, of the spread 0.5 %: 3 standard errors each.
    CHECK(mean == approx(1.0e-3, 0.0, 0.0021));
    CHECK(spread == approx(0.1e-3, 0.0, 0.015));
    CHECK(dem::mean_particle_mass(species) == approx(dem::sphere_mass(0.5e-3, 2600.0) * (1.0 + 3.0 * 0.01), 0.0, 0.01));
  }
}

TEST_CASE("a fill of two species by mass fraction mixes them and freezes the frozen one", "[unit][dem][filling]") {
  dem::Species large, small;
  large.diameter = 1.2e-3;
  large.mass_fraction = 0.5;
  small.diameter = 0.6e-3;
  small.density = 1300.0;
  small.mass_fraction = 0.5;
  small.frozen = true;
  const dem::FillRegion region{{{0.0, 0.0, 0.0}}, {{0.03, 0.03, 0.0096}}};
  for (auto pattern : {dem::FillPattern::lattice, dem::FillPattern::random}) {
    const dem::Particles bed = dem::fill_species({large, small}, 900, region, 0.1, pattern, 3);
    REQUIRE(bed.size() == 900);
    // Equal masses: n_small / n_large = (1.2/0.6)^3 x 2600/1300 = 16, so 53 and 847.
    std::int64_t n_small = 0;
    for (std::size_t i = 0; i < bed.size(); ++i) {
      n_small += bed.species[i];
      CHECK(bed.is_frozen(i) == (bed.species[i] == 1));
      for (std::size_t j = i + 1; j < bed.size(); ++j)
        CHECK(norm(bed.position[j] - bed.position[i]) >= (bed.radius[i] + bed.radius[j]) * (1 - 1e-12));
    }
    CHECK(n_small == 847);
    // Mixed: the first 100 particles (the bottom of a lattice) hold both species.
    std::int64_t low_small = 0;
    for (std::size_t i = 0; i < 100; ++i) low_small += bed.species[i];
    CHECK((low_small > 70 && low_small < 100));
  }
}
