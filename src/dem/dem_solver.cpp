// DemSolver: the step sequence, neighbour maintenance with locality sort, and the health checks.
#include "dem/dem_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/error.hpp"

namespace freeboard::dem {

namespace {

// With contact values per species, every particle's species must have its row of evaluators.
void check_species_in_table(const Particles& particles, std::uint32_t n_species) {
  for (std::uint16_t species : particles.species)
    FREEBOARD_CHECK(species < n_species, SolverError,
                    "DEM: a particle of species " + std::to_string(species) + ", but only " +
                        std::to_string(n_species) + " [[species]] entries give contact values");
}

// The evaluators of one law: `make(parameters, on_wall)` builds one. With contact values set per
// species, the evaluators of every pair of species and of every species on a wall as well.
template <typename Law, typename Make>
ContactLawPair<Law> law_pair(const DemSettings& settings, const Particles& particles, Make make) {
  ContactLawPair<Law> laws{make(settings.particle_contact, false), make(settings.wall_contact, true)};
  const std::vector<SpeciesContact>& own = settings.species_contact;
  if (!sets_any_contact(own)) return laws;
  const auto n = std::uint32_t(own.size());
  check_species_in_table(particles, n);
  laws.n_species = n;
  for (std::uint32_t a = 0; a < n; ++a) {
    for (std::uint32_t b = 0; b < n; ++b)
      laws.species_pairs.push_back(make(species_pair_contact(settings.particle_contact, own[a], own[b]), false));
    laws.species_walls.push_back(make(species_wall_contact(settings.wall_contact, own[a]), true));
  }
  return laws;
}

// The evaluators of the settings' law; the linear law calibrated to the step and to the smallest
// effective mass of the particles (half the smallest mass, or the smallest mass on a wall).
AnyContactLaws make_laws(const DemSettings& settings, const Particles& particles) {
  if (settings.particle_contact.law == ContactLawKind::hertz_mindlin)
    return law_pair<HertzMindlin>(settings, particles,
                                  [](const ContactParameters& p, bool) { return HertzMindlin(p); });
  if (particles.size() == 0)
    return law_pair<LinearSpringDashpot>(settings, particles,
                                         [](const ContactParameters& p, bool) { return LinearSpringDashpot(p); });
  const double smallest_mass = *std::min_element(particles.mass.begin(), particles.mass.end());
  const StepScheme pair_scheme{settings.integrator, settings.time_step, 0.5 * smallest_mass};
  const StepScheme wall_scheme{settings.integrator, settings.time_step, smallest_mass};
  return law_pair<LinearSpringDashpot>(settings, particles, [&](const ContactParameters& p, bool on_wall) {
    return LinearSpringDashpot(p, on_wall ? wall_scheme : pair_scheme);
  });
}

}  // namespace

DemSolver::DemSolver(const DemSettings& settings, Particles particles)
    : m_settings(settings),
      m_particles(std::move(particles)),
      m_walls(slab_walls(settings.domain_size, settings.lid)),
      m_list(settings.neighbour.skin),
      m_laws(make_laws(settings, m_particles)) {
  FREEBOARD_CHECK(m_particles.size() > 0, SolverError, "DEM: no particles");
  double largest_radius = 0.0, smallest_radius = INFINITY;
  for (double radius : m_particles.radius) {
    largest_radius = std::max(largest_radius, radius);
    smallest_radius = std::min(smallest_radius, radius);
  }
  m_smallest_diameter = 2.0 * smallest_radius;
  m_grid = CellGrid(settings.domain_size, 2.0 * largest_radius + settings.neighbour.skin);
  // Adams-Bashforth evaluates forces at the start of the step, so springs are read half an increment back.
  const double spring_lag = settings.integrator == IntegratorKind::adams_bashforth_3 ? 0.5 : 0.0;
  std::visit([&](auto& laws) { laws.for_each_law([&](auto& law) { law.stepping.spring_lag = spring_lag; }); }, m_laws);
  if (m_particles.history.velocity[0].size() != m_particles.size()) m_particles.allocate_history();
}

void DemSolver::restore(Particles particles, const std::vector<ContactRecord>& history,
                        std::span<const float> reference_position, double time, std::int64_t step,
                        std::int64_t steps_since_sort, bool forces_are_current) {
  m_particles = std::move(particles);
  m_time = time;
  m_step = step;
  m_steps_since_sort = steps_since_sort;
  m_forces_are_current = forces_are_current;
  std::visit(
      [&](const auto& laws) {
        if (laws.is_per_species()) check_species_in_table(m_particles, laws.n_species);
      },
      m_laws);
  // A checkpoint written before the first step (a run stopped during its set-up) has no list yet: the
  // first step builds it, as it does in a fresh run.
  if (reference_position.empty() && history.empty()) return;
  m_list.restore(m_particles, m_walls, m_grid, history, reference_position);
}

void DemSolver::sort_by_cell() {
  const CellBins bins = m_grid.bin(m_particles.position);
  m_particles.permute(bins.members());
  m_steps_since_sort = 0;
}

void DemSolver::check_health() const {
  const std::size_t n = m_particles.size();
  const double margin = m_smallest_diameter;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = m_particles.position[i];
    for (int a = 0; a < 3; ++a) {
      FREEBOARD_CHECK(std::isfinite(x[a]) && std::isfinite(m_particles.velocity[i][a]), SolverError,
                      "DEM step " << m_step << " (t = " << m_time << " s): particle " << m_particles.id[i]
                                  << " has a non-finite position or velocity");
      FREEBOARD_CHECK(x[a] > -margin && x[a] < m_settings.domain_size[a] + margin, SolverError,
                      "DEM step " << m_step << " (t = " << m_time << " s): particle " << m_particles.id[i]
                                  << " left the domain along axis " << a << " at " << x[a] << " m");
    }
  }
}

void DemSolver::maintain_neighbour_list() {
  if (!m_list.needs_rebuild(m_particles)) return;
  check_health();
  std::vector<ContactRecord> history = m_list.export_history(m_particles);
  const std::int64_t sort_interval = m_settings.neighbour.sort_interval;
  if (m_list.n_builds() == 0 || (sort_interval > 0 && m_steps_since_sort >= sort_interval)) sort_by_cell();
  m_list.build(m_particles, m_walls, m_grid, history);
  // Particles that moved far since the last sort can leave partners beyond the next block, and the
  // force loop then runs on one thread until the next sort (in the fluidised paper bed, after a few
  // hundred steps: 5 of the first 11 builds of a 2000-step sort interval). Re-sorting then is
  // cheaper than the serial loop; the test depends on the state alone, so runs stay deterministic.
  if (!m_list.blocks_are_independent() && sort_interval > 0 && m_steps_since_sort > 0) {
    sort_by_cell();
    m_list.build(m_particles, m_walls, m_grid, history);
  }
}

void DemSolver::evaluate_forces(const AnyContactLaws& laws) {
  const std::size_t n = m_particles.size();
  const LinearForcing& forcing = m_particles.forcing;
  const bool is_forced = !forcing.coefficient.empty();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    m_particles.force[i] =
        is_forced ? forcing.coefficient[i] * (forcing.velocity[i] - m_particles.velocity[i]) + forcing.force[i]
                  : Vec3{};
    m_particles.torque[i] = Vec3{};
  }
  if (m_external_forces) m_external_forces(m_particles);
  // Contact forces of the case's law; with force parts recorded, the walls' share and the contact
  // total (the force after the contacts less the force before them) as well.
  const auto add_contacts = [&](Vec3* wall_force) {
    return std::visit(
        [&](const auto& of_law) {
          return add_contact_forces(m_particles, m_list, m_walls, of_law, m_settings.time_step, wall_force);
        },
        laws);
  };
  if (!m_is_recording_force_parts) {
    m_statistics = add_contacts(nullptr);
  } else {
    record_gas_parts();
    std::vector<Vec3>& contact = m_force_parts.contact;
    contact = m_particles.force;
    m_force_parts.wall.assign(n, Vec3{});
    m_statistics = add_contacts(m_force_parts.wall.data());
    for (std::size_t i = 0; i < n; ++i) contact[i] = m_particles.force[i] - contact[i];
  }
  FREEBOARD_CHECK(m_statistics.largest_overlap < m_settings.overlap_limit * m_smallest_diameter, SolverError,
                  "DEM step " << m_step << " (t = " << m_time << " s): overlap " << m_statistics.largest_overlap
                              << " m exceeds contact.overlap_limit = " << m_settings.overlap_limit
                              << " of the diameter " << m_smallest_diameter
                              << " m; the time step is too large or the stiffness too low");
}

void DemSolver::record_gas_parts() {
  const std::size_t n = m_particles.size();
  const LinearForcing& forcing = m_particles.forcing;
  m_force_parts.drag.assign(n, Vec3{});
  m_force_parts.pressure_gradient.assign(n, Vec3{});
  if (forcing.coefficient.empty()) return;
  for (std::size_t i = 0; i < n; ++i) {
    m_force_parts.drag[i] = forcing.coefficient[i] * (forcing.velocity[i] - m_particles.velocity[i]);
    m_force_parts.pressure_gradient[i] = forcing.force[i];
  }
}

void DemSolver::take_heun_step() {
  // The springs are part of the state: each of the two evaluations advances them by h/2 at its own
  // velocities, which is Heun's trapezoid for ξ; the first reads ξ^n (lag 1), the second the
  // predicted spring (lag 0).
  AnyContactLaws first = m_laws, second = m_laws;
  const auto set_stepping = [](AnyContactLaws& laws, double lag) {
    std::visit([lag](
                   auto&
                       of_law) { of_law.for_each_law([lag](auto& law) {
                                   law.stepping = SpringStepping{lag, 0.5};
                                 }); },
               laws);
  };
  set_stepping(first, 1.0);
  set_stepping(second, 0.0);
  evaluate_forces(first);
  heun_predict(m_particles, m_settings.gravity, m_settings.time_step);
  evaluate_forces(second);
  heun_correct(m_particles, m_settings.gravity, m_settings.time_step);
}

void DemSolver::step() {
  const double h = m_settings.time_step;
  const Vec3& g = m_settings.gravity;
  if (m_settings.integrator == IntegratorKind::adams_bashforth_3) {
    maintain_neighbour_list();
    if (m_particles.n_history_levels < 2) {
      take_heun_step();
    } else {
      evaluate_forces(m_laws);
      advance_adams_bashforth(m_particles, g, h);
    }
  } else {
    if (!m_forces_are_current) {
      maintain_neighbour_list();
      evaluate_forces(m_laws);
    }
    velocity_verlet_kick_drift(m_particles, g, h);
    maintain_neighbour_list();
    evaluate_forces(m_laws);
    velocity_verlet_kick(m_particles, g, h);
    m_forces_are_current = true;
  }
  m_time += h;
  ++m_step;
  ++m_steps_since_sort;
}

std::size_t DemSolver::bytes() const {
  const Particles& p = m_particles;
  std::size_t total = p.id.capacity() * sizeof(ParticleId) + p.species.capacity() * sizeof(std::uint16_t) +
                      (p.radius.capacity() + p.mass.capacity()) * sizeof(double) +
                      (p.position.capacity() + p.velocity.capacity() + p.angular_velocity.capacity() +
                       p.force.capacity() + p.torque.capacity()) *
                          sizeof(Vec3);
  for (int level = 0; level < 2; ++level)
    total += (p.history.velocity[level].capacity() + p.history.acceleration[level].capacity() +
              p.history.angular_acceleration[level].capacity()) *
             sizeof(Vec3);
  return total + m_list.bytes();
}

}  // namespace freeboard::dem
