#include "coupling/interphase_exchange.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <omp.h>

#include "core/sphere.hpp"

namespace freeboard::coupling {

namespace {

// Adds deposit(i, values) for every particle into `target`, in parallel but deterministically for a
// given thread count: each thread fills its own copy of the field over a fixed static range of
// particles, and the copies are summed in thread order.
template <class Deposit>
void deposit_in_parallel(std::size_t n_particles, std::vector<double>& target, Deposit&& deposit) {
  const int n_threads = omp_get_max_threads();
  std::vector<std::vector<double>> partial(n_threads);
#pragma omp parallel num_threads(n_threads)
  {
    const int thread = omp_get_thread_num();
    std::vector<double>& mine = partial[thread];
    mine.assign(target.size(), 0.0);
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n_particles; ++i) deposit(i, mine);
  }
  for (const std::vector<double>& part : partial)
    for (std::size_t k = 0; k < target.size(); ++k) target[k] += part[k];
}

double interpolate(const NodeWeights& weights, const std::vector<double>& values) {
  double sum = 0.0;
  for (int k = 0; k < weights.n_nodes; ++k) sum += weights.weight[k] * values[weights.offset[k]];
  return sum;
}

bool has_several_sizes(const dem::Particles& particles) {
  const auto [smallest, largest] = std::minmax_element(particles.radius.begin(), particles.radius.end());
  return smallest != particles.radius.end() && *smallest != *largest;
}

}  // namespace

std::vector<double> InterphaseExchange::deposit_sauter_sums(const dem::Particles& particles) const {
  std::vector<double> sums(2 * m_cells_size, 0.0);
  deposit_in_parallel(particles.size(), sums, [&](std::size_t i, std::vector<double>& field) {
    const NodeWeights weights = m_cells.at(particles.position[i]);
    const double volume = sphere_volume(particles.radius[i]);
    const double volume_per_diameter = volume / (2.0 * particles.radius[i]);
    for (int k = 0; k < weights.n_nodes; ++k) {
      field[2 * weights.offset[k]] += weights.weight[k] * volume;
      field[2 * weights.offset[k] + 1] += weights.weight[k] * volume_per_diameter;
    }
  });
  return sums;
}

InterphaseExchange::InterphaseExchange(const StaggeredGrid& grid, const flow::BoundarySet& boundaries,
                                       const CouplingSettings& settings)
    : m_grid(grid),
      m_settings(settings),
      m_cells(KernelWeights::for_cells(grid, boundaries)),
      m_cells_size(CellField(grid, 0.0).values.size()),
      m_faces{KernelWeights::for_faces(grid, boundaries, Axis::x), KernelWeights::for_faces(grid, boundaries, Axis::y),
              KernelWeights::for_faces(grid, boundaries, Axis::z)} {}

void InterphaseExchange::deposit_void_fraction(const dem::Particles& particles, CellField& void_fraction) const {
  CellField solid_volume(m_grid, 0.0);
  deposit_in_parallel(particles.size(), solid_volume.values, [&](std::size_t i, std::vector<double>& field) {
    const NodeWeights weights = m_cells.at(particles.position[i]);
    const double volume = sphere_volume(particles.radius[i]);
    for (int k = 0; k < weights.n_nodes; ++k) field[weights.offset[k]] += weights.weight[k] * volume;
  });
  const double cell_volume = m_grid.cell_volume();
  for_each_interior(void_fraction.layout, [&](const Index3& cell) {
    void_fraction(cell) = std::max(1.0 - solid_volume(cell) / cell_volume, m_settings.minimum_void_fraction);
  });
}

void InterphaseExchange::gas_to_particles(const flow::FlowState& gas, const flow::GasProperties& properties,
                                          dem::Particles& particles) const {
  const std::size_t n = particles.size();
  dem::LinearForcing& forcing = particles.forcing;
  forcing.coefficient.resize(n);
  forcing.velocity.resize(n);
  forcing.force.resize(n);
  // The pressure gradient on the faces of each axis, (p_E - p_P) / dx, interpolated like the velocity.
  std::array<FaceField, 3> pressure_gradient;
  for (Axis axis : all_axes) {
    pressure_gradient[index(axis)] = FaceField(m_grid, axis, 0.0);
    FaceField& gradient = pressure_gradient[index(axis)];
    for_each_interior(gradient.layout, [&](const Index3& face) {
      gradient(face) = (gas.pressure(face) - gas.pressure(shifted(face, axis, -1))) / m_grid.spacing_along(axis);
    });
  }
  // A mixture's drag needs the local Sauter mean diameter, sum V_i / sum (V_i / d_i) with the kernel
  // weights; a bed of one size has it everywhere and skips the deposit.
  const std::vector<double> sauter_sums =
      has_several_sizes(particles) ? deposit_sauter_sums(particles) : std::vector<double>{};
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& position = particles.position[i];
    const NodeWeights cell_weights = m_cells.at(position);
    const double diameter = 2.0 * particles.radius[i];
    double mean_diameter = diameter;
    if (!sauter_sums.empty()) {
      double volume = 0.0, volume_per_diameter = 0.0;
      for (int k = 0; k < cell_weights.n_nodes; ++k) {
        volume += cell_weights.weight[k] * sauter_sums[2 * cell_weights.offset[k]];
        volume_per_diameter += cell_weights.weight[k] * sauter_sums[2 * cell_weights.offset[k] + 1];
      }
      mean_diameter = volume / volume_per_diameter;
    }
    const double void_fraction =
        std::clamp(interpolate(cell_weights, gas.void_fraction.values), m_settings.minimum_drag_void_fraction, 1.0);
    const double density = interpolate(cell_weights, gas.density.values);
    Vec3 gas_velocity, gradient;
    for (Axis axis : all_axes) {
      // No unknown faces along this axis (the slab's z): no gas velocity or gradient along it.
      if (m_faces[index(axis)].is_empty()) continue;
      const NodeWeights face_weights = m_faces[index(axis)].at(position);
      gas_velocity[index(axis)] = interpolate(face_weights, gas.velocity[axis].values);
      gradient[index(axis)] = interpolate(face_weights, pressure_gradient[index(axis)].values);
    }
    const double volume = sphere_volume(particles.radius[i]);
    const double slip = norm(gas_velocity - particles.velocity[i]);
    forcing.coefficient[i] = mixture_particle_drag_coefficient(m_settings.drag_law, void_fraction, slip, diameter,
                                                               mean_diameter, density, properties.viscosity);
    forcing.velocity[i] = gas_velocity;
    forcing.force[i] = -volume * gradient;
  }
}

void InterphaseExchange::particles_to_gas(const dem::Particles& particles, flow::InterphaseMomentum& interphase) const {
  const double inverse_volume = 1.0 / m_grid.cell_volume();
  for (Axis axis : all_axes) {
    FaceField& coefficient = interphase.implicit_coefficient[axis];
    FaceField& source = interphase.explicit_source[axis];
    std::fill(coefficient.values.begin(), coefficient.values.end(), 0.0);
    std::fill(source.values.begin(), source.values.end(), 0.0);
    if (particles.forcing.coefficient.empty() || m_faces[index(axis)].is_empty()) continue;
    // Coefficient and source interleaved in one buffer, so one pass computes the weights once.
    std::vector<double> both(2 * coefficient.values.size(), 0.0);
    deposit_in_parallel(particles.size(), both, [&](std::size_t i, std::vector<double>& field) {
      const NodeWeights weights = m_faces[index(axis)].at(particles.position[i]);
      if (weights.n_nodes == 0) return;
      const double drag = particles.forcing.coefficient[i] * inverse_volume;
      const double drag_velocity = drag * particles.velocity[i][index(axis)];
      for (int k = 0; k < weights.n_nodes; ++k) {
        field[2 * weights.offset[k]] += weights.weight[k] * drag;
        field[2 * weights.offset[k] + 1] += weights.weight[k] * drag_velocity;
      }
    });
    for (std::size_t k = 0; k < coefficient.values.size(); ++k) {
      coefficient.values[k] = both[2 * k];
      source.values[k] = both[2 * k + 1];
    }
  }
}

}  // namespace freeboard::coupling
