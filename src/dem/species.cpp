// Species: size distributions, their moments, and the counts of a mixture (see species.hpp).
#include "dem/species.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "dem/particles.hpp"

namespace freeboard::dem {

namespace {

struct LogNormal {
  double mu, sigma;  // of ln d
};

LogNormal log_normal_of(const Species& species) {
  const double ratio = species.standard_deviation / species.diameter;
  const double variance = std::log1p(ratio * ratio);
  return {std::log(species.diameter) - 0.5 * variance, std::sqrt(variance)};
}

// Probability density of the untruncated distribution at d (normal or log-normal), up to a constant.
double density_of(const Species& species, double d) {
  if (species.distribution == SizeDistribution::normal) {
    const double z = (d - species.diameter) / species.standard_deviation;
    return std::exp(-0.5 * z * z);
  }
  const LogNormal shape = log_normal_of(species);
  const double z = (std::log(d) - shape.mu) / shape.sigma;
  return std::exp(-0.5 * z * z) / d;
}

// A standard normal number (Box-Muller; the second value is dropped so that each draw uses two uniforms).
double standard_normal(SplitMix64& random) {
  const double u = 1.0 - random.uniform();  // in (0, 1]
  const double v = random.uniform();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
}

// Number fractions of the table entries.
std::vector<double> number_fractions(const Species& species) {
  std::vector<double> fractions = species.fractions;
  if (species.fraction_basis == FractionBasis::mass)
    for (std::size_t k = 0; k < fractions.size(); ++k) fractions[k] /= std::pow(species.diameters[k], 3);
  const double total = std::accumulate(fractions.begin(), fractions.end(), 0.0);
  for (double& fraction : fractions) fraction /= total;
  return fractions;
}

// Whole numbers summing to `total`, as close to total × weight_k (weights summing to 1) as rounding allows.
std::vector<std::int64_t> largest_remainder(const std::vector<double>& weights, std::int64_t total) {
  std::vector<std::int64_t> counts(weights.size());
  std::vector<std::pair<double, std::size_t>> remainders;
  std::int64_t assigned = 0;
  for (std::size_t k = 0; k < weights.size(); ++k) {
    const double exact = double(total) * weights[k];
    counts[k] = std::int64_t(std::floor(exact));
    assigned += counts[k];
    remainders.push_back({exact - double(counts[k]), k});
  }
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t r = 0; assigned < total; ++r, ++assigned) ++counts[remainders[r % remainders.size()].second];
  return counts;
}

}  // namespace

double largest_diameter(const Species& species) {
  switch (species.distribution) {
    case SizeDistribution::fixed: return species.diameter;
    case SizeDistribution::table: return *std::max_element(species.diameters.begin(), species.diameters.end());
    default: return species.maximum_diameter;
  }
}

double smallest_diameter(const Species& species) {
  switch (species.distribution) {
    case SizeDistribution::fixed: return species.diameter;
    case SizeDistribution::table: return *std::min_element(species.diameters.begin(), species.diameters.end());
    default: return species.minimum_diameter;
  }
}

double mean_particle_mass(const Species& species) {
  const auto mass_of = [&](double d) { return sphere_mass(0.5 * d, species.density); };
  if (species.distribution == SizeDistribution::fixed) return mass_of(species.diameter);
  if (species.distribution == SizeDistribution::table) {
    const std::vector<double> fractions = number_fractions(species);
    double mean = 0.0;
    for (std::size_t k = 0; k < fractions.size(); ++k) mean += fractions[k] * mass_of(species.diameters[k]);
    return mean;
  }
  // Simpson's rule over the truncation interval: 2000 panels resolve a density 3 sigma wide to 1e-10.
  const int n = 2000;
  const double low = species.minimum_diameter, high = species.maximum_diameter, h = (high - low) / n;
  double weight_sum = 0.0, mass_sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double d = low + h * k;
    const double w = (k == 0 || k == n ? 1.0 : k % 2 == 1 ? 4.0 : 2.0) * (d > 0.0 ? density_of(species, d) : 0.0);
    weight_sum += w;
    mass_sum += w * mass_of(d);
  }
  return mass_sum / weight_sum;
}

std::vector<std::int64_t> species_counts(const std::vector<Species>& species, std::int64_t total) {
  const bool by_count = std::all_of(species.begin(), species.end(), [](const Species& s) { return s.count > 0; });
  std::vector<std::int64_t> counts;
  if (by_count) {
    for (const Species& s : species) counts.push_back(s.count);
    return counts;
  }
  std::vector<double> weights;
  for (const Species& s : species) weights.push_back(s.mass_fraction / mean_particle_mass(s));
  const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
  for (double& weight : weights) weight /= sum;
  return largest_remainder(weights, total);
}

std::vector<double> draw_diameters(const Species& species, std::int64_t count, SplitMix64& random) {
  std::vector<double> diameters;
  diameters.reserve(std::size_t(count));
  if (species.distribution == SizeDistribution::fixed) {
    diameters.assign(std::size_t(count), species.diameter);
  } else if (species.distribution == SizeDistribution::table) {
    const std::vector<std::int64_t> counts = largest_remainder(number_fractions(species), count);
    for (std::size_t k = 0; k < counts.size(); ++k)
      diameters.insert(diameters.end(), std::size_t(counts[k]), species.diameters[k]);
  } else {
    const LogNormal shape = log_normal_of(species);
    while (std::int64_t(diameters.size()) < count) {
      const double z = standard_normal(random);
      const double d = species.distribution == SizeDistribution::normal
                           ? species.diameter + species.standard_deviation * z
                           : std::exp(shape.mu + shape.sigma * z);
      if (d >= species.minimum_diameter && d <= species.maximum_diameter && d > 0.0) diameters.push_back(d);
    }
  }
  return diameters;
}

}  // namespace freeboard::dem
