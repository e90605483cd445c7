// Bed measures: bulk solid fraction, bed height and contact overlap of a packed particle bed.
//
// The solid fraction is the particle volume whose centres lie in a sampling box divided by the box
// volume; with a box many diameters wide the error from spheres cut by the box faces is of order
// d / L. The sampling box spans the bed's full thickness (z), so the wall layering of the thin slab is
// part of the measured value, as it is in the experiments. Bed height is the height below which 99 %
// of the particle centres lie, plus one radius.
#pragma once

#include "dem/particles.hpp"

namespace freeboard::dem {

struct BedMeasures {
  double bed_height = 0.0;      // [m]
  double solid_fraction = 0.0;  // in the sampling box [-]
  double sample_lower = 0.0;    // vertical extent of the sampling box [m]
  double sample_upper = 0.0;
};

// Measures a bed in the box [0, size]; the sampling box excludes `margin` [m] next to the side walls
// and the bottom, and the top 20 % of the bed (its loose surface).
BedMeasures measure_bed(const Particles& particles, const Vec3& size, double margin);

}  // namespace freeboard::dem
