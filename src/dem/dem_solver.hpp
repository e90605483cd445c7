// DemSolver: one soft-sphere DEM time step, composed of the units of src/dem.
//
// A step (Adams-Bashforth 3, the reference paper's scheme):
//   1. rebuild the neighbour list if a particle moved more than skin/2 (re-sorting particles by cell
//      first when sort_interval steps have passed, and re-sorting and building again when the list's
//      blocks are no longer independent, see NeighbourList), carrying the contact springs over by id;
//   2. reset forces to the linear forcing c (u - v) + F0 of the gas coupling (zero without it), add
//      external forces, add contact forces;
//   3. advance x, v, ω (Heun for the first two steps, then AB3).
// Velocity Verlet instead kicks and drifts, rebuilds, evaluates forces at the new positions and kicks.
// The contact law is the linear spring-dashpot, its damping calibrated to the integrator at this step
// unless the continuous damping is asked for, or Hertz-Mindlin (ContactParameters::law, the particle
// contact's choice applying to the walls too).
// The solver checks numerical health at every rebuild and step: non-finite positions, particles far
// outside the domain and overlaps above `overlap_limit` times the smallest diameter (a quarter by
// default) end the run with a SolverError naming the particle.
#pragma once

#include <functional>
#include <vector>

#include "dem/cell_grid.hpp"
#include "dem/contact_forces.hpp"
#include "dem/contact_law.hpp"
#include "dem/integrators.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particles.hpp"
#include "dem/species_contact.hpp"
#include "dem/walls.hpp"

namespace freeboard::dem {

// The Verlet list and the re-sorting of the particles by cell.
struct NeighbourSettings {
  double skin = 2.4e-4;               // Verlet list skin distance [m]
  std::int64_t sort_interval = 2000;  // steps between re-sorts by cell; 0 = never
  friend bool operator==(const NeighbourSettings&, const NeighbourSettings&) = default;
};

// Everything a DemSolver is built from; the member initializers are the defaults of the case file
// (casefile reads them from a default-constructed struct).
struct DemSettings {
  ContactParameters particle_contact;
  ContactParameters wall_contact;
  Vec3 domain_size{{0.2001, 0.5328, 0.0096}};  // [m]
  Vec3 gravity{{0.0, -9.81, 0.0}};             // [m/s^2]
  bool lid = true;
  double time_step = 2.5e-6;  // [s]
  IntegratorKind integrator = IntegratorKind::adams_bashforth_3;
  NeighbourSettings neighbour;
  double overlap_limit = 0.25;  // largest overlap allowed, as a fraction of the smallest diameter [-]
  // The contact values of each species (index Particles::species); empty or all unset: [contact] serves all.
  std::vector<SpeciesContact> species_contact{};
  friend bool operator==(const DemSettings&, const DemSettings&) = default;
};

class DemSolver {
 public:
  DemSolver(const DemSettings& settings, Particles particles);

  void step();

  // Forces other than contacts (N, N m), added after the arrays are zeroed at every evaluation.
  void set_external_forces(std::function<void(Particles&)> add_forces) { m_external_forces = std::move(add_forces); }
  // Records the force parts of every later evaluation (ForceParts); they do not change the forces.
  void record_force_parts(bool is_recorded) { m_is_recording_force_parts = is_recorded; }
  bool records_force_parts() const { return m_is_recording_force_parts; }
  // The parts of the last evaluation, in the current slot order; empty before one was recorded.
  const ForceParts& force_parts() const { return m_force_parts; }

  Particles& particles() { return m_particles; }
  const Particles& particles() const { return m_particles; }
  const DemSettings& settings() const { return m_settings; }
  const std::vector<Wall>& walls() const { return m_walls; }
  const NeighbourList& neighbour_list() const { return m_list; }
  const ContactStatistics& contact_statistics() const { return m_statistics; }
  double time() const { return m_time; }
  std::int64_t step_count() const { return m_step; }
  std::int64_t steps_since_sort() const { return m_steps_since_sort; }

  // Contact springs keyed by id (for checkpoints).
  std::vector<ContactRecord> contact_history() const { return m_list.export_history(m_particles); }
  // Restores a checkpointed state: particles in their saved slot order, springs, the neighbour list's
  // reference positions, clock and counters; the run then continues bit for bit.
  void restore(Particles particles, const std::vector<ContactRecord>& history,
               std::span<const float> reference_position, double time, std::int64_t step, std::int64_t steps_since_sort,
               bool forces_are_current);
  bool forces_are_current() const { return m_forces_are_current; }

  // Heap bytes of particles, list and cell arrays (for the memory report).
  std::size_t bytes() const;

 private:
  void maintain_neighbour_list();
  void evaluate_forces(const AnyContactLaws& laws);
  void record_gas_parts();
  void take_heun_step();
  void sort_by_cell();
  void check_health() const;

  DemSettings m_settings;
  Particles m_particles;
  std::vector<Wall> m_walls;
  CellGrid m_grid;
  NeighbourList m_list;
  AnyContactLaws m_laws;
  ContactStatistics m_statistics;
  std::function<void(Particles&)> m_external_forces;
  bool m_is_recording_force_parts = false;
  ForceParts m_force_parts;
  double m_time = 0.0;
  std::int64_t m_step = 0;
  std::int64_t m_steps_since_sort = 0;
  bool m_forces_are_current = false;  // velocity Verlet: forces belong to the current state
  double m_smallest_diameter = 0.0;
};

}  // namespace freeboard::dem
