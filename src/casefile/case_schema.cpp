// The case-file schema of Freeboard (see case_schema.hpp).
//
// Defaults describe the reference pseudo-2D bed: a 0.2001 m x 0.5328 m x 9.6 mm slab of 1.2 mm glass
// beads (2600 kg/m^3), y vertical. The contact parameters are those of a soft-sphere linear
// spring-dashpot with Coulomb friction; the default DEM step, 2.5e-6 s, is below t_c/10 for them
// (t_c = 8.1e-5 s, the tangential period, see contact_time.hpp). The fill box has no range of its own:
// the cross-field check against the domain (cross_checks.cpp) is its range.
#include "casefile/case_schema.hpp"

#include <string>

#include "casefile/case_config.hpp"

namespace freeboard::casefile {

namespace {

template <std::size_t n>
std::vector<std::string> choice_list(const std::array<std::string_view, n>& names) {
  return {names.begin(), names.end()};
}

std::vector<KeyDeclaration> declare_keys() {
  return {
      // [run]
      {.section = "run", .name = "end_time", .type = ValueType::real, .default_value = 0.1,
       .range = open_closed(0, 1e4), .unit = "s", .help = "Simulated time at which the run stops."},
      {.section = "run", .name = "time_step", .type = ValueType::real, .default_value = 2.5e-6,
       .range = open_closed(0, 1e-2), .unit = "s",
       .help = "DEM time step; must be at most t_c/10, t_c the particle contact duration."},
      {.section = "run", .name = "integrator", .type = ValueType::choice,
       .default_value = std::string(name(Integrator::adams_bashforth_3)),
       .choices = choice_list(integrator_names), .help = "Time integration scheme of the particle motion."},
      {.section = "run", .name = "force_time_step", .type = ValueType::boolean, .default_value = false,
       .help = "Accept a time step above t_c/10 (the contact is then poorly resolved)."},
      {.section = "run", .name = "seed", .type = ValueType::integer, .default_value = std::int64_t{1},
       .range = at_least(0), .help = "Seed of the random numbers (random fill, lattice jitter)."},

      // [domain]
      {.section = "domain", .name = "size", .type = ValueType::vector,
       .default_value = Vec3{{0.2001, 0.5328, 0.0096}}, .range = open_closed(0, 100), .unit = "m",
       .help = "Edge lengths of the box [0, size]: x width, y height, z slab thickness."},
      {.section = "domain", .name = "gravity", .type = ValueType::vector,
       .default_value = Vec3{{0.0, -9.81, 0.0}}, .range = closed(-1000, 1000), .unit = "m/s^2",
       .help = "Gravitational acceleration; y is vertical."},
      {.section = "domain", .name = "lid", .type = ValueType::boolean, .default_value = true,
       .help = "A wall at the top of the domain (y = size[1])."},

      // [particles]
      {.section = "particles", .name = "count", .type = ValueType::integer,
       .default_value = std::int64_t{20000}, .range = closed(1, 1e8),
       .help = "Number of particles placed in the fill box (ignored with initial_bed)."},
      {.section = "particles", .name = "diameter", .type = ValueType::real, .default_value = 1.2e-3,
       .range = open_closed(0, 1), .unit = "m", .help = "Particle diameter (monodisperse)."},
      {.section = "particles", .name = "density", .type = ValueType::real, .default_value = 2600.0,
       .range = open_closed(0, 1e5), .unit = "kg/m^3", .help = "Solid density of the particles."},
      {.section = "particles", .name = "initial_bed", .type = ValueType::string,
       .default_value = std::string(),
       .help = "Path of a saved bed HDF5 file to start from; empty means fill the fill box."},
      {.section = "particles", .name = "fill", .type = ValueType::choice,
       .default_value = std::string(name(FillPattern::lattice)), .choices = choice_list(fill_pattern_names),
       .help = "How the fill box is filled: a jittered simple cubic lattice or random positions."},
      {.section = "particles", .name = "fill_box_min", .type = ValueType::vector,
       .default_value = Vec3{{0.0, 0.0, 0.0}}, .unit = "m",
       .help = "Lower corner of the box the particles are placed in; must lie inside the domain."},
      {.section = "particles", .name = "fill_box_max", .type = ValueType::vector, .default_from = "domain.size",
       .unit = "m",
       .help = "Upper corner of the fill box; must lie inside the domain."},
      {.section = "particles", .name = "fill_jitter", .type = ValueType::real, .default_value = 0.1,
       .range = closed(0, 1), .unit = "-",
       .help = "Fraction of the diameter added as lattice gap and used as random offset."},

      // [contact]
      {.section = "contact", .name = "normal_stiffness", .type = ValueType::real, .default_value = 1000.0,
       .range = open_closed(0, 1e12), .unit = "N/m", .help = "Linear spring stiffness k_n of the normal force."},
      {.section = "contact", .name = "tangential_stiffness", .type = ValueType::real, .default_value = 500.0,
       .range = closed(0, 1e12), .unit = "N/m", .help = "Linear spring stiffness k_t of the tangential force."},
      {.section = "contact", .name = "restitution", .type = ValueType::real, .default_value = 0.94,
       .range = open_closed(0, 1), .unit = "-",
       .help = "Particle-particle coefficient of restitution e; sets the normal damping."},
      {.section = "contact", .name = "friction", .type = ValueType::real, .default_value = 0.3,
       .range = closed(0, 10), .unit = "-", .help = "Particle-particle Coulomb friction coefficient."},
      {.section = "contact", .name = "tangential_damping_ratio", .type = ValueType::real, .default_value = 0.5,
       .range = closed(0, 10), .unit = "-",
       .help = "Tangential to normal damping coefficient ratio eta_t/eta_n (MFiX DES_ETAT_FAC default)."},
      {.section = "contact", .name = "wall_restitution", .type = ValueType::real, .default_value = 0.94,
       .range = open_closed(0, 1), .unit = "-", .help = "Particle-wall coefficient of restitution."},
      {.section = "contact", .name = "wall_friction", .type = ValueType::real, .default_value = 0.3,
       .range = closed(0, 10), .unit = "-", .help = "Particle-wall Coulomb friction coefficient."},
      {.section = "contact", .name = "limit_force", .type = ValueType::boolean, .default_value = false,
       .help = "Clip the attractive normal force at the end of a contact (LIGGGHTS limitForce)."},

      // [neighbour]
      {.section = "neighbour", .name = "skin", .type = ValueType::real, .default_value = 2.4e-4,
       .range = open_closed(0, 1), .unit = "m",
       .help = "Verlet list skin distance; must be smaller than the particle diameter."},
      {.section = "neighbour", .name = "sort_interval", .type = ValueType::integer,
       .default_value = std::int64_t{2000}, .range = closed(0, 1e9), .unit = "steps",
       .help = "Steps between re-sorts of the particles by cell; 0 = never re-sort."},

      // [output]
      {.section = "output", .name = "snapshot_interval", .type = ValueType::real, .default_value = 0.01,
       .range = closed(0, 1e4), .unit = "s", .help = "Simulated time between snapshots; 0 = final state only."},
      {.section = "output", .name = "directory", .type = ValueType::string, .default_value = std::string("output"),
       .help = "Directory the output files are written to."},
  };
}

}  // namespace

const std::vector<SectionDeclaration>& case_sections() {
  static const std::vector<SectionDeclaration> sections = {
      {"run", "Time span, DEM time step and integrator."},
      {"domain", "The box the particles live in, and gravity."},
      {"particles", "Particle properties and the initial bed."},
      {"contact", "Linear spring-dashpot contact with Coulomb friction, particle-particle and particle-wall."},
      {"neighbour", "Verlet neighbour list and cell sorting."},
      {"output", "Snapshots and where they go."},
  };
  return sections;
}

const std::vector<KeyDeclaration>& case_keys() {
  static const std::vector<KeyDeclaration> keys = declare_keys();
  return keys;
}

}  // namespace freeboard::casefile
