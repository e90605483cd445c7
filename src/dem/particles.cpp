// Particles: appending, permuting and history allocation for the structure of arrays.
#include "dem/particles.hpp"

#include <numbers>

namespace freeboard::dem {

namespace {

template <typename T>
void permute_array(std::vector<T>& values, std::span<const std::uint32_t> order) {
  if (values.empty()) return;
  std::vector<T> reordered(values.size());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < order.size(); ++k) reordered[k] = values[order[k]];
  values.swap(reordered);
}

}  // namespace

std::size_t Particles::add(ParticleId particle_id, std::uint16_t particle_species, double particle_radius,
                           double particle_mass, const Vec3& particle_position) {
  id.push_back(particle_id);
  species.push_back(particle_species);
  radius.push_back(particle_radius);
  mass.push_back(particle_mass);
  position.push_back(particle_position);
  velocity.push_back({});
  angular_velocity.push_back({});
  force.push_back({});
  torque.push_back({});
  if (!frozen.empty()) frozen.push_back(0);
  return id.size() - 1;
}

void Particles::freeze(std::size_t slot) {
  if (frozen.empty()) frozen.assign(size(), 0);
  frozen[slot] = 1;
  velocity[slot] = {};
  angular_velocity[slot] = {};
}

void Particles::permute(std::span<const std::uint32_t> order) {
  permute_array(id, order);
  permute_array(species, order);
  permute_array(radius, order);
  permute_array(mass, order);
  permute_array(position, order);
  permute_array(velocity, order);
  permute_array(angular_velocity, order);
  permute_array(force, order);
  permute_array(torque, order);
  permute_array(frozen, order);
  permute_array(forcing.coefficient, order);
  permute_array(forcing.velocity, order);
  permute_array(forcing.force, order);
  for (int level = 0; level < 2; ++level) {
    permute_array(history.velocity[level], order);
    permute_array(history.acceleration[level], order);
    permute_array(history.angular_acceleration[level], order);
  }
}

void Particles::allocate_history() {
  for (int level = 0; level < 2; ++level) {
    history.velocity[level].assign(size(), Vec3{});
    history.acceleration[level].assign(size(), Vec3{});
    history.angular_acceleration[level].assign(size(), Vec3{});
  }
  n_history_levels = 0;
}

double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

}  // namespace freeboard::dem
