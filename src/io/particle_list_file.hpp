// Particle list files: a bed stated particle by particle, for more particles than a case file should
// hold (the case's particles.file).
//
// CSV (a name ending in .csv): the first line that is neither blank nor a comment (#) names the
// columns, separated by commas; each later such line is one particle. Columns: x, y, z [m] and
// diameter [m] are required; density [kg/m^3] (default: the case's particles.density), vx, vy, vz [m/s],
// wx, wy, wz [rad/s] (default 0), species (a whole number below the number of species, default 0) and
// frozen (0 or 1, default 0) are optional; any other column name is an error.
// HDF5 (any other name): the group /particles with the datasets position (n x 3) and diameter (n), and
// optionally density (n), velocity and angular_velocity (n x 3), species and frozen (n, integers).
// Every value is checked: finite, diameter in (0, 1] m, density in (0, 1e5] kg/m^3, the sphere inside
// the domain (r <= x_a <= L_a - r). All problems are reported together (up to 20), each naming the
// file, the line (CSV) or row (HDF5, from 1), the column or dataset, the value and the rule; they are
// CaseErrors, since the file is input of the case.
#pragma once

#include <filesystem>
#include <vector>

#include "core/vec3.hpp"
#include "dem/particle_list.hpp"

namespace freeboard::io {

struct ParticleListRules {
  Vec3 domain_size;              // [m]
  std::size_t n_species = 1;     // species indices must be below it
  double default_density = 0.0;  // for a file without densities [kg/m^3]
};

// The particles of the file in its order; throws CaseError listing every problem.
std::vector<dem::ListedParticle> read_particle_list(const std::filesystem::path& path, const ParticleListRules& rules);

}  // namespace freeboard::io
