// Contact forces: the coloured block loop and the per-row kernel shared by particles and walls.
#include "dem/contact_forces.hpp"

#include <algorithm>

namespace freeboard::dem {

namespace {

// θ of a contact that began (overlap > 0) or ended (overlap <= 0, the gap is -overlap) since the last
// evaluation: the fraction of the step spent in contact, from the overlap or gap and the normal speed
// (> 0 approaching). 1/2, which means no correction, when the speed gives no estimate, as for
// particles placed overlapping.
double event_step_fraction(double overlap, double normal_speed, double time_step) {
  if (overlap > 0.0) return normal_speed > 0.0 ? std::min(1.0, overlap / (normal_speed * time_step)) : 0.5;
  return normal_speed < 0.0 ? std::max(0.0, 1.0 - overlap / (normal_speed * time_step)) : 0.5;
}

// Forces of the contacts in row i; partner forces are written directly (the colouring makes it safe).
void add_row_forces(std::uint32_t i, Particles& particles, NeighbourList& list, std::span<const Wall> walls,
                    const ContactLaws& laws, double time_step, ContactStatistics& statistics) {
  const Vec3 xi = particles.position[i];
  const Vec3 vi = particles.velocity[i];
  const Vec3 wi = particles.angular_velocity[i];
  const double ri = particles.radius[i];
  const double mi = particles.mass[i];
  // Damping of a pair of equal masses and of the walls, computed once per row: in a monodisperse bed
  // this saves a division and a square root per contact.
  const double equal_mass_damping = laws.particle_particle.normal_damping(0.5 * mi);
  const double wall_damping = laws.particle_wall.normal_damping(mi);
  Vec3 force_i, torque_i;
  // Row-local tallies: updating `statistics` through the reference would force a store and reload
  // per contact, since the compiler cannot rule out that it aliases the force arrays.
  std::int64_t n_contacts = 0, n_wall_contacts = 0;
  double largest_overlap = statistics.largest_overlap;

  for (std::uint32_t entry = list.row_begin(i); entry < list.row_end(i); ++entry) {
    const std::uint32_t j = list.partner(entry);
    const bool was_in_contact = list.in_contact(entry);
    const bool is_wall = is_wall_partner(j);
    Vec3 normal, relative_velocity;
    double overlap, normal_damping, partner_radius = 0.0;
    const LinearSpringDashpot* law;
    if (is_wall) {
      const Wall& wall = walls[j - wall_partner(0)];
      overlap = ri - dot(xi - wall.point, wall.normal);
      if (overlap <= 0.0 && !was_in_contact) continue;
      normal = -wall.normal;
      relative_velocity = vi + cross(ri * wi, normal);
      normal_damping = wall_damping;
      law = &laws.particle_wall;
    } else {
      const Vec3 d = particles.position[j] - xi;
      const double rj = particles.radius[j];
      const double distance_squared = dot(d, d);
      const double touching = ri + rj;
      if (distance_squared >= touching * touching && !was_in_contact) continue;
      const double distance = std::sqrt(distance_squared);
      normal = (1.0 / distance) * d;
      overlap = touching - distance;
      partner_radius = rj;
      relative_velocity = vi - particles.velocity[j] + cross(ri * wi + rj * particles.angular_velocity[j], normal);
      const double mj = particles.mass[j];
      normal_damping = mj == mi ? equal_mass_damping : laws.particle_particle.normal_damping(mi * mj / (mi + mj));
      law = &laws.particle_particle;
    }

    Vec3 force, tangential_force;
    const double normal_speed = dot(relative_velocity, normal);  // > 0 approaching
    if (overlap > 0.0) {
      if (is_wall) ++n_wall_contacts;
      else ++n_contacts;
      largest_overlap = std::max(largest_overlap, overlap);
      Vec3 spring = list.displacement(entry);
      force = law->force(overlap, normal, relative_velocity, normal_damping, time_step, !was_in_contact, spring,
                         tangential_force);
      list.set_displacement(entry, spring);
    } else if (was_in_contact) {
      list.set_displacement(entry, Vec3{});
    }
    if ((overlap > 0.0) != was_in_contact) {
      const double step_fraction = event_step_fraction(overlap, normal_speed, time_step);
      Vec3 tangential_jump;
      const Vec3 jump = law->event_jump(normal, relative_velocity, normal_damping, tangential_jump);
      force += (step_fraction - 0.5) * jump;
      tangential_force += (step_fraction - 0.5) * tangential_jump;
      list.set_in_contact(entry, overlap > 0.0);
    }

    const Vec3 normal_cross_tangential = cross(normal, tangential_force);
    force_i += force;
    torque_i += ri * normal_cross_tangential;
    if (!is_wall) {
      // Torque on j: R_j (-n) × (-F_t) = R_j n × F_t.
      particles.force[j] -= force;
      particles.torque[j] += partner_radius * normal_cross_tangential;
    }
  }
  particles.force[i] += force_i;
  particles.torque[i] += torque_i;
  statistics.n_contacts += n_contacts;
  statistics.n_wall_contacts += n_wall_contacts;
  statistics.largest_overlap = largest_overlap;
}

void merge(ContactStatistics& into, const ContactStatistics& part) {
  into.n_contacts += part.n_contacts;
  into.n_wall_contacts += part.n_wall_contacts;
  into.largest_overlap = std::max(into.largest_overlap, part.largest_overlap);
}

}  // namespace

ContactStatistics add_contact_forces(Particles& particles, NeighbourList& list, std::span<const Wall> walls,
                                     const ContactLaws& laws, double time_step) {
  ContactStatistics total;
  const bool concurrent = list.blocks_are_independent();
  for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel if (concurrent)
    {
      ContactStatistics mine;
#pragma omp for schedule(dynamic, 1) nowait
      for (int block = colour; block < NeighbourList::n_blocks; block += 2)
        for (std::uint32_t i = list.block_start(block); i < list.block_start(block + 1); ++i)
          add_row_forces(i, particles, list, walls, laws, time_step, mine);
#pragma omp critical(freeboard_contact_statistics)
      merge(total, mine);
    }
  }
  return total;
}

}  // namespace freeboard::dem
