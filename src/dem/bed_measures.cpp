// Bed measures: percentile bed height and box-sampled solid fraction.
#include "dem/bed_measures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace freeboard::dem {

BedMeasures measure_bed(const Particles& particles, const Vec3& size, double margin) {
  BedMeasures measures;
  const std::size_t n = particles.size();
  if (n == 0) return measures;
  std::vector<double> heights(n);
  for (std::size_t i = 0; i < n; ++i) heights[i] = particles.position[i][1];
  const std::size_t rank = std::min(n - 1, std::size_t(0.99 * double(n)));
  std::nth_element(heights.begin(), heights.begin() + std::ptrdiff_t(rank), heights.end());
  measures.bed_height = heights[rank] + particles.radius[0];

  measures.sample_lower = margin;
  measures.sample_upper = 0.8 * measures.bed_height;
  const double x_low = margin, x_high = size[0] - margin;
  double solid_volume = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = particles.position[i];
    if (x[0] < x_low || x[0] > x_high || x[1] < measures.sample_lower || x[1] > measures.sample_upper) continue;
    const double r = particles.radius[i];
    solid_volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  const double box_volume = (x_high - x_low) * (measures.sample_upper - measures.sample_lower) * size[2];
  measures.solid_fraction = box_volume > 0.0 ? solid_volume / box_volume : 0.0;
  return measures;
}

}  // namespace freeboard::dem
