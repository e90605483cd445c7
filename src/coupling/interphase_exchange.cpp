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
                                       const CouplingSettings& settings, const Vec3& gravity)
    : m_grid(grid),
      m_settings(settings),
      m_gravity(gravity),
      m_cells(KernelWeights::for_cells(grid, boundaries)),
      m_cells_size(CellField(grid, 0.0).values.size()),
      m_faces{KernelWeights::for_faces(grid, boundaries, Axis::x), KernelWeights::for_faces(grid, boundaries, Axis::y),
              KernelWeights::for_faces(grid, boundaries, Axis::z)} {
  for (Axis axis : all_axes)
    for (flow::Side side : {flow::Side::low, flow::Side::high})
      m_inflow_sides[index(axis)][side == flow::Side::low ? 0 : 1] =
          boundaries.at(axis, side).kind == flow::BoundaryKind::inflow;
}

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

std::array<FaceField, 3> InterphaseExchange::interior_pressure_gradient(const flow::FlowState& gas) const {
  std::array<FaceField, 3> gradient;
  for (Axis axis : all_axes) {
    FaceField& component = gradient[index(axis)];
    component = FaceField(m_grid, axis, 0.0);
    const int a = index(axis);
    for_each_interior(component.layout, [&](const Index3& face) {
      if (is_inflow_face(axis, face[a])) return;
      component(face) = (gas.pressure(face) - gas.pressure(shifted(face, axis, -1))) / m_grid.spacing_along(axis);
    });
  }
  return gradient;
}

bool InterphaseExchange::is_near_inflow(Axis axis, const Vec3& position) const {
  // The kernel reaches 1.5 spacings: only particles that close to an inflow plane touch its nodes.
  const int a = index(axis);
  const double reach = 1.5 * m_grid.spacing_along(axis);
  const double coordinate = position[a] - m_grid.origin[a];
  return (m_inflow_sides[a][0] && coordinate < reach) ||
         (m_inflow_sides[a][1] && coordinate > m_grid.n_cells[a] * m_grid.spacing_along(axis) - reach);
}

bool InterphaseExchange::is_inflow_face(Axis axis, int coordinate) const {
  const std::array<bool, 2>& sides = m_inflow_sides[index(axis)];
  return (sides[0] && coordinate == 0) || (sides[1] && coordinate == m_grid.n_cells[index(axis)]);
}

FaceField InterphaseExchange::inflow_pressure_gradient(const flow::FlowState& gas, const dem::Particles& particles,
                                                       Axis axis) const {
  const int a = index(axis);
  const KernelWeights& kernel = m_faces[a];
  // Drag on the particles and their volume, deposited on the face nodes, interleaved.
  std::vector<double> both(2 * FaceField(m_grid, axis, 0.0).values.size(), 0.0);
  deposit_in_parallel(particles.size(), both, [&](std::size_t i, std::vector<double>& field) {
    if (!is_near_inflow(axis, particles.position[i])) return;
    const NodeWeights weights = kernel.at(particles.position[i]);
    const dem::LinearForcing& forcing = particles.forcing;
    const double drag = forcing.coefficient[i] * (forcing.velocity[i][a] - particles.velocity[i][a]);
    const double volume = sphere_volume(particles.radius[i]);
    for (int k = 0; k < weights.n_nodes; ++k) {
      field[2 * weights.offset[k]] += weights.weight[k] * drag;
      field[2 * weights.offset[k] + 1] += weights.weight[k] * volume;
    }
  });
  FaceField gradient(m_grid, axis, 0.0);
  const double half_volume = 0.5 * m_grid.cell_volume();
  for_each_interior(gradient.layout, [&](const Index3& face) {
    if (!is_inflow_face(axis, face[a])) return;
    const long node = gradient.layout.offset(face);
    // The gas of the half control volume between the inflow face and the first cell centre is at
    // rest relative to its prescribed velocity: its pressure force balances gravity and the drag it
    // exerts on the particles there, eps V_h (-dp/dx_a + rho g_a) = D.
    const double void_fraction = std::max(1.0 - both[2 * node + 1] / half_volume, m_settings.minimum_void_fraction);
    const Index3 cell = face[a] == 0 ? face : shifted(face, axis, -1);
    gradient(face) = gas.density(cell) * m_gravity[a] - both[2 * node] / (void_fraction * half_volume);
  });
  return gradient;
}

void InterphaseExchange::gas_to_particles(const flow::FlowState& gas, const flow::GasProperties& properties,
                                          dem::Particles& particles) const {
  const std::size_t n = particles.size();
  dem::LinearForcing& forcing = particles.forcing;
  forcing.coefficient.resize(n);
  forcing.velocity.resize(n);
  forcing.force.resize(n);
  // The pressure gradient on the faces of each axis, (p_E - p_P) / dx, interpolated like the velocity;
  // zero on inflow faces, whose gradient needs the drag of this evaluation and is added below.
  const std::array<FaceField, 3> pressure_gradient = interior_pressure_gradient(gas);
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
  add_inflow_pressure_force(gas, particles);
}

void InterphaseExchange::add_inflow_pressure_force(const flow::FlowState& gas, dem::Particles& particles) const {
  for (Axis axis : all_axes) {
    const int a = index(axis);
    if (m_faces[a].is_empty() || (!m_inflow_sides[a][0] && !m_inflow_sides[a][1])) continue;
    const FaceField gradient = inflow_pressure_gradient(gas, particles, axis);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < particles.size(); ++i) {
      if (!is_near_inflow(axis, particles.position[i])) continue;
      const NodeWeights weights = m_faces[a].at(particles.position[i]);
      particles.forcing.force[i][a] -= sphere_volume(particles.radius[i]) * interpolate(weights, gradient.values);
    }
  }
}

void InterphaseExchange::particles_to_gas(const dem::Particles& particles, flow::InterphaseMomentum& interphase) const {
  const double inverse_volume = 1.0 / m_grid.cell_volume();
  if (!interphase.has_void_fraction()) interphase.void_fraction = FaceVector(m_grid, 1.0);
  const bool has_forcing = !particles.forcing.coefficient.empty();
  for (Axis axis : all_axes) {
    FaceField& coefficient = interphase.implicit_coefficient[axis];
    FaceField& source = interphase.explicit_source[axis];
    FaceField& void_fraction = interphase.void_fraction[axis];
    std::fill(coefficient.values.begin(), coefficient.values.end(), 0.0);
    std::fill(source.values.begin(), source.values.end(), 0.0);
    std::fill(void_fraction.values.begin(), void_fraction.values.end(), 1.0);
    if (m_faces[index(axis)].is_empty()) continue;
    // Coefficient, source and solid volume interleaved in one buffer, so one pass computes the weights once.
    std::vector<double> all(3 * coefficient.values.size(), 0.0);
    deposit_in_parallel(particles.size(), all, [&](std::size_t i, std::vector<double>& field) {
      const NodeWeights weights = m_faces[index(axis)].at(particles.position[i]);
      const double drag = has_forcing ? particles.forcing.coefficient[i] * inverse_volume : 0.0;
      const double drag_velocity = drag * particles.velocity[i][index(axis)];
      const double volume = sphere_volume(particles.radius[i]);
      for (int k = 0; k < weights.n_nodes; ++k) {
        field[3 * weights.offset[k]] += weights.weight[k] * drag;
        field[3 * weights.offset[k] + 1] += weights.weight[k] * drag_velocity;
        field[3 * weights.offset[k] + 2] += weights.weight[k] * volume;
      }
    });
    const int a = index(axis);
    for_each_interior(coefficient.layout, [&](const Index3& face) {
      const long k = coefficient.layout.offset(face);
      coefficient.values[k] = all[3 * k];
      source.values[k] = all[3 * k + 1];
      // An inflow face's control volume is the half cell between it and the first cell centre.
      const double volume = is_inflow_face(axis, face[a]) ? 0.5 * m_grid.cell_volume() : m_grid.cell_volume();
      void_fraction.values[k] = std::max(1.0 - all[3 * k + 2] / volume, m_settings.minimum_void_fraction);
    });
  }
}

}  // namespace freeboard::coupling
