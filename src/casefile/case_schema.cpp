// The case-file schema of Freeboard (see case_schema.hpp).
//
// Defaults describe the reference pseudo-2D bed: a 0.2001 m x 0.5328 m x 9.6 mm slab of 1.2 mm glass
// beads (2600 kg/m^3), y vertical. The contact parameters are those of a soft-sphere linear
// spring-dashpot with Coulomb friction; the default DEM step, 2.5e-6 s, is below t_c/10 for them
// (t_c = 8.1e-5 s, the tangential period, see contact_time.hpp). The fill box has no range of its own:
// the cross-field check against the domain (cross_checks.cpp) is its range; nor have the inflow segment
// corners (boundary_checks.cpp).
//
// One rule for defaults: a key's default is the member initializer of the struct member it fills.
// case_keys() reads the default of every bound key from a default-constructed CaseConfig (which holds
// the modules' own settings structs, so the schema and the solvers cannot disagree), and the keys of
// the repeated sections from default-constructed entry structs (flow::BoundaryCondition,
// flow::InflowSegment, TracerConfig, scalar::TracerInjection). A declaration states a default only for
// a required key, as the example value of the template. The default [[boundary]] set is not declared
// here but built by default_boundaries.cpp, since it follows the domain size.
#include "casefile/case_schema.hpp"

#include <string>
#include <type_traits>

#include "casefile/case_config.hpp"

namespace freeboard::casefile {

namespace {

template <std::size_t n>
std::vector<std::string> choice_list(const std::array<std::string_view, n>& names) {
  return {names.begin(), names.end()};
}

template <typename Enum>
std::vector<std::string> choice_list() {
  return choice_list(spellings<Enum>);
}

// The member that `path` (pointers to members, outermost first) leads to from `config`.
template <typename Config, typename... Path>
auto& member_of(Config& config, Path... path) {
  return (config .* ... .* path);
}

// A key bound to a member along `path`: a number, boolean, string or vector as it is, an enum as its
// case-file name (spellings in case_config.hpp), an int (a count whose key range keeps it inside int)
// as a TOML integer.
template <typename... Path>
MemberBinding bind_to(Path... path) {
  using Member = std::remove_reference_t<decltype(member_of(std::declval<CaseConfig&>(), path...))>;
  return {[=](CaseConfig& config, const Value& value) {
            if constexpr (std::is_enum_v<Member>) {
              member_of(config, path...) = enum_from_name<Member>(std::get<std::string>(value));
            } else if constexpr (std::is_same_v<Member, int>) {
              member_of(config, path...) = static_cast<int>(std::get<std::int64_t>(value));
            } else {
              member_of(config, path...) = std::get<Member>(value);
            }
          },
          [=](const CaseConfig& config) -> Value {
            if constexpr (std::is_enum_v<Member>) return std::string(name(member_of(config, path...)));
            else if constexpr (std::is_same_v<Member, int>) return std::int64_t{member_of(config, path...)};
            else return member_of(config, path...);
          }};
}

using diagnostics::EruptionSettings;
using flow::FlowSettings;

// Keys of [flow] that fill flow::FlowSettings, and of [eruptions] that fill diagnostics::EruptionSettings.
template <typename Member>
MemberBinding flow_setting(Member FlowSettings::*field) {
  return bind_to(&CaseConfig::flow, &FlowConfig::settings, field);
}
template <typename Member>
MemberBinding eruption_setting(Member EruptionSettings::*field) {
  return bind_to(&CaseConfig::eruptions, &EruptionsConfig::settings, field);
}

// A [contact] key that particle-particle and particle-wall contacts share (an enum as its case-file name).
template <typename Member>
MemberBinding both_contacts(Member dem::ContactParameters::*field) {
  return {[=](CaseConfig& config, const Value& value) {
            if constexpr (std::is_enum_v<Member>) {
              config.particle_contact.*field = config.wall_contact.*field =
                  enum_from_name<Member>(std::get<std::string>(value));
            } else {
              config.particle_contact.*field = std::get<Member>(value);
              config.wall_contact.*field = std::get<Member>(value);
            }
          },
          [=](const CaseConfig& config) -> Value {
            if constexpr (std::is_enum_v<Member>) return std::string(name(config.particle_contact.*field));
            else return config.particle_contact.*field;
          }};
}

std::vector<KeyDeclaration> declare_keys() {
  const flow::BoundaryCondition boundary;
  const flow::InflowSegment segment;
  const TracerConfig tracer;
  const scalar::TracerInjection injection;
  const dem::Species species;
  const dem::ListedParticle listed;
  const Condition spread_out{"distribution", {"normal", "log-normal"}};
  return {
      // [run]
      {.section = "run", .name = "end_time", .type = ValueType::real, .range = open_closed(0, 1e4), .unit = "s", .member = bind_to(&CaseConfig::run, &RunConfig::end_time), .help = "Simulated time at which the run stops."},
      {.section = "run", .name = "time_step", .type = ValueType::real, .range = open_closed(0, 1e-2), .unit = "s", .member = bind_to(&CaseConfig::run, &RunConfig::time_step), .help = "DEM time step; must be at most t_c/10, t_c the particle contact duration."},
      {.section = "run", .name = "model", .type = ValueType::choice, .choices = choice_list<Model>(), .member = bind_to(&CaseConfig::run, &RunConfig::model), .help = "cfd-dem: particles in the volume-averaged gas ([gas], [flow], [coupling], [[boundary]]); dem: particles only."},
      {.section = "run", .name = "integrator", .type = ValueType::choice, .choices = choice_list<dem::IntegratorKind>(), .member = bind_to(&CaseConfig::run, &RunConfig::integrator), .help = "Time integration scheme of the particle motion."},
      {.section = "run", .name = "force_time_step", .type = ValueType::boolean, .member = bind_to(&CaseConfig::run, &RunConfig::force_time_step), .help = "Accept a time step above t_c/10 (the contact is then poorly resolved)."},
      {.section = "run", .name = "seed", .type = ValueType::integer, .range = at_least(0), .member = bind_to(&CaseConfig::run, &RunConfig::seed), .help = "Seed of the random numbers (random fill, lattice jitter)."},

      // [domain]
      {.section = "domain", .name = "size", .type = ValueType::vector, .range = open_closed(0, 100), .unit = "m", .member = bind_to(&CaseConfig::domain, &DomainConfig::size), .help = "Edge lengths of the box [0, size]: x width, y height, z slab thickness."},
      {.section = "domain", .name = "gravity", .type = ValueType::vector, .range = closed(-1000, 1000), .unit = "m/s^2", .member = bind_to(&CaseConfig::domain, &DomainConfig::gravity), .help = "Gravitational acceleration; y is vertical."},
      {.section = "domain", .name = "lid", .type = ValueType::boolean, .member = bind_to(&CaseConfig::domain, &DomainConfig::lid), .help = "A wall at the top of the domain (y = size[1])."},

      // [gas]
      {.section = "gas", .name = "equation_of_state", .type = ValueType::choice, .choices = choice_list<flow::EquationOfState>(), .member = bind_to(&CaseConfig::gas, &flow::GasProperties::equation_of_state), .help = "Ideal gas rho = p M / (R T) at a fixed temperature, or an incompressible gas of fixed density."},
      {.section = "gas", .name = "temperature", .type = ValueType::real, .range = open_closed(0, 5000), .unit = "K", .member = bind_to(&CaseConfig::gas, &flow::GasProperties::temperature), .help = "Gas temperature T, uniform and constant (ideal gas)."},
      {.section = "gas", .name = "molar_mass", .type = ValueType::real, .range = open_closed(0, 1), .unit = "kg/mol", .member = bind_to(&CaseConfig::gas, &flow::GasProperties::molar_mass), .help = "Molar mass M of the gas (ideal gas)."},
      {.section = "gas", .name = "viscosity", .type = ValueType::real, .range = open_closed(0, 1), .unit = "Pa s", .member = bind_to(&CaseConfig::gas, &flow::GasProperties::viscosity), .help = "Dynamic viscosity mu of the gas, constant."},
      {.section = "gas", .name = "density", .type = ValueType::real, .range = open_closed(0, 1e5), .unit = "kg/m^3", .member = bind_to(&CaseConfig::gas, &flow::GasProperties::density), .help = "Density of the incompressible gas; not used by the ideal gas, whose density follows the pressure."},

      // [flow]
      {.section = "flow", .name = "cells", .type = ValueType::integer_vector, .range = closed(1, 4096), .member = bind_to(&CaseConfig::flow, &FlowConfig::cells), .help = "Gas cells along x, y and z; at least 2 along x and y, and z = 1 is the pseudo-2D slab."},
      {.section = "flow", .name = "time_step", .type = ValueType::real, .range = open_closed(0, 1), .unit = "s", .member = bind_to(&CaseConfig::flow, &FlowConfig::time_step), .help = "Gas time step; a whole multiple of run.time_step, the DEM step."},
      {.section = "flow", .name = "initial_velocity", .type = ValueType::vector, .range = closed(-1000, 1000), .unit = "m/s", .member = bind_to(&CaseConfig::flow, &FlowConfig::initial_velocity), .help = "Gas velocity u (interstitial) on every interior face at the start; boundary faces take their boundary condition."},
      {.section = "flow", .name = "initial_pressure", .type = ValueType::real, .range = closed(0, 1e8), .unit = "Pa", .member = bind_to(&CaseConfig::flow, &FlowConfig::initial_pressure), .help = "Uniform absolute pressure of the gas at the start; 0 means hydrostatic from the outlet pressure (101325 Pa without an outlet)."},
      {.section = "flow", .name = "time_scheme", .type = ValueType::choice, .choices = choice_list<flow::TimeScheme>(), .member = flow_setting(&FlowSettings::time_scheme), .help = "Time discretisation of the gas equations: first-order backward Euler or second-order BDF2."},
      {.section = "flow", .name = "coupling", .type = ValueType::choice, .choices = choice_list<flow::PressureCoupling>(), .member = flow_setting(&FlowSettings::coupling), .help = "Pressure-velocity coupling of the outer iterations: SIMPLE or SIMPLEC."},
      {.section = "flow", .name = "convection", .type = ValueType::choice, .choices = choice_list<TvdLimiter>(), .member = flow_setting(&FlowSettings::convection), .help = "Convection scheme of the gas momentum: first-order upwind or a TVD limiter by deferred correction."},
      {.section = "flow", .name = "velocity_relaxation", .type = ValueType::real, .range = open_closed(0, 1), .unit = "-", .member = flow_setting(&FlowSettings::velocity_relaxation), .help = "Under-relaxation alpha_u of the momentum predictor."},
      {.section = "flow", .name = "pressure_relaxation", .type = ValueType::real, .range = open_closed(0, 1), .unit = "-", .member = flow_setting(&FlowSettings::pressure_relaxation), .help = "Under-relaxation alpha_p of the pressure correction, p = p* + alpha_p p'."},
      {.section = "flow", .name = "mass_tolerance", .type = ValueType::real, .range = open(0, 1), .unit = "-", .member = flow_setting(&FlowSettings::mass_tolerance), .help = "Normalised mass residual at which the outer iterations have converged."},
      {.section = "flow", .name = "momentum_tolerance", .type = ValueType::real, .range = open(0, 1), .unit = "-", .member = flow_setting(&FlowSettings::momentum_tolerance), .help = "Normalised momentum residual at which the outer iterations have converged."},
      {.section = "flow", .name = "max_outer_iterations", .type = ValueType::integer, .range = closed(1, 100000), .member = flow_setting(&FlowSettings::max_outer_iterations), .help = "Most outer (pressure-velocity) iterations per gas time step."},
      {.section = "flow", .name = "linear_solver", .type = ValueType::choice, .choices = choice_list<flow::LinearSolverKind>(), .member = flow_setting(&FlowSettings::linear_solver), .help = "Linear solves: automatic (Krylov momentum, Cholesky pressure), direct, or iterative."},
      {.section = "flow", .name = "linear_tolerance", .type = ValueType::real, .range = open(0, 1), .unit = "-", .member = flow_setting(&FlowSettings::linear_tolerance), .help = "Relative residual at which an iterative linear solve stops."},
      {.section = "flow", .name = "cfl_limit", .type = ValueType::real, .range = open_closed(0, 100), .unit = "-", .member = flow_setting(&FlowSettings::cfl_limit), .help = "Largest gas Courant number allowed; a step above it is an error."},
      {.section = "flow", .name = "freeze_pressure_matrix", .type = ValueType::boolean, .member = flow_setting(&FlowSettings::freeze_pressure_matrix), .help = "Factorise the pressure-correction matrix once per gas step and reuse it in later outer iterations."},

      // [coupling]
      {.section = "coupling", .name = "mode", .type = ValueType::choice, .choices = choice_list<coupling::CouplingMode>(), .member = bind_to(&CaseConfig::coupling, &coupling::CouplingSettings::mode), .help = "two-way: the particles' void fraction and drag reaction enter the gas equations; one-way: the gas drags the particles but sees none of them (eps = 1, no reaction), for dilute flows."},
      {.section = "coupling", .name = "drag_law", .type = ValueType::choice, .choices = choice_list<coupling::DragLaw>(), .member = bind_to(&CaseConfig::coupling, &coupling::CouplingSettings::drag_law), .help = "Gas-particle drag: Beetstra et al. (2007), Gidaspow (Ergun / Wen-Yu) or Di Felice (1994)."},
      {.section = "coupling", .name = "minimum_void_fraction", .type = ValueType::real, .range = open(0, 1), .unit = "-", .member = bind_to(&CaseConfig::coupling, &coupling::CouplingSettings::minimum_void_fraction), .help = "Lower bound of the cells' void fraction; a settled bed of spheres is at 0.36-0.42."},
      {.section = "coupling", .name = "minimum_drag_void_fraction", .type = ValueType::real, .range = open(0, 1), .unit = "-", .member = bind_to(&CaseConfig::coupling, &coupling::CouplingSettings::minimum_drag_void_fraction), .help = "Lower clip of the void fraction in the drag law only (CFDEM's minVoidfraction)."},

      // [tracers]
      {.section = "tracers", .name = "integrator", .type = ValueType::choice, .choices = choice_list<scalar::TracerIntegrator>(), .member = bind_to(&CaseConfig::tracer_settings, &scalar::TracerSettings::integrator), .help = "Time integration of the tracers: ssp-rk3 and heun are explicit and bounded, imex treats diffusion implicitly."},
      {.section = "tracers", .name = "limiter", .type = ValueType::choice, .choices = choice_list<TvdLimiter>(), .member = bind_to(&CaseConfig::tracer_settings, &scalar::TracerSettings::limiter), .help = "Face values of tracer advection: a bounded TVD limiter, or first-order upwind."},
      {.section = "tracers", .name = "courant_limit", .type = ValueType::real, .range = open_closed(0, 1), .unit = "-", .member = bind_to(&CaseConfig::tracer_settings, &scalar::TracerSettings::courant_limit), .help = "Largest advective Courant number of a tracer sub-step; the gas step is split to meet it."},
      {.section = "tracers", .name = "diffusion_limit", .type = ValueType::real, .range = open_closed(0, 1), .unit = "-", .member = bind_to(&CaseConfig::tracer_settings, &scalar::TracerSettings::diffusion_limit), .help = "Largest explicit diffusion number of a tracer sub-step."},

      // [[tracer]]
      {.section = "tracer", .name = "name", .type = ValueType::string, .default_value = std::string("orifice_gas"),
       .is_required = true,
       .help = "Name of the tracer: lower-case letters, digits and underscores; output datasets are named after it."},
      {.section = "tracer", .name = "diffusivity", .type = ValueType::real, .default_value = tracer.diffusivity,
       .range = closed(0, 1), .unit = "m^2/s",
       .help = "Molecular diffusivity in the gas (acetone in air at 298 K: 1.1e-5 m^2/s)."},
      {.section = "tracer", .name = "initial_mass_fraction", .type = ValueType::real, .default_value = tracer.initial_mass_fraction,
       .range = closed(0, 1), .unit = "-", .help = "Mass fraction everywhere at the start."},

      // [[tracer.injection]]
      {.section = "tracer.injection", .name = "side", .type = ValueType::choice,
       .default_value = std::string(side_name(injection.axis, injection.is_high_side ? flow::Side::high : flow::Side::low)),
       .choices = choice_list(boundary_side_names), .help = "Inflow side the tracer enters through."},
      {.section = "tracer.injection", .name = "from", .type = ValueType::vector, .default_value = Vec3{{0.09513, 0, 0}},
       .is_required = true, .unit = "m",
       .help = "Lower corner of the patch on the side; the component normal to the side is ignored."},
      {.section = "tracer.injection", .name = "to", .type = ValueType::vector, .default_value = Vec3{{0.10497, 0, 0.0096}},
       .is_required = true, .unit = "m", .help = "Upper corner of the patch: faces with centres in [from, to) inject."},
      {.section = "tracer.injection", .name = "mass_fraction", .type = ValueType::real, .default_value = injection.mass_fraction,
       .range = closed(0, 1), .unit = "-", .help = "Tracer mass fraction of the gas flowing in through the patch."},
      {.section = "tracer.injection", .name = "start_time", .type = ValueType::real, .default_value = injection.start_time,
       .range = closed(0, 1e4), .unit = "s", .help = "Time at which the injection starts."},
      {.section = "tracer.injection", .name = "stop_time", .type = ValueType::real, .default_value = injection.stop_time,
       .range = closed(0, 1e4), .unit = "s", .help = "Time at which the injection stops (a pulse tags one bubble); 1e4 = never."},

      // [particles]
      {.section = "particles", .name = "count", .type = ValueType::integer, .range = closed(1, 1e8), .member = bind_to(&CaseConfig::particles, &ParticlesConfig::count), .help = "Number of particles placed in the fill box; with [[species]] given by mass_fraction, their total (ignored with initial_bed, file or [[particle]] entries, and when every [[species]] gives its count)."},
      {.section = "particles", .name = "diameter", .type = ValueType::real, .range = open_closed(0, 1), .unit = "m", .member = bind_to(&CaseConfig::particles, &ParticlesConfig::diameter), .help = "Particle diameter of a fill of one kind (no [[species]] entries)."},
      {.section = "particles", .name = "density", .type = ValueType::real, .range = open_closed(0, 1e5), .unit = "kg/m^3", .member = bind_to(&CaseConfig::particles, &ParticlesConfig::density), .help = "Solid density of a fill of one kind, of the rows of a particles.file without a density column, and of a saved bed without masses."},
      {.section = "particles", .name = "initial_bed", .type = ValueType::string, .member = bind_to(&CaseConfig::particles, &ParticlesConfig::initial_bed), .help = "Path of a saved bed HDF5 file (a snapshot: ids, species, radii, masses, frozen flags, positions, velocities, spins) to start from; empty means fill the fill box."},
      {.section = "particles", .name = "file", .type = ValueType::string, .member = bind_to(&CaseConfig::particles, &ParticlesConfig::file), .help = "Path of a list of particles to start from, instead of a fill: a .csv file whose first row names the columns (x, y, z, diameter required; density, vx, vy, vz, wx, wy, wz, species, frozen optional) or an .h5 file with the datasets position, diameter and optionally density, velocity, angular_velocity, species, frozen in /particles; empty means none."},
      {.section = "particles", .name = "freeze_box_min", .type = ValueType::vector, .unit = "m", .member = bind_to(&CaseConfig::particles, &ParticlesConfig::freeze_box_min), .help = "Lower corner of the box whose particles (by centre) are frozen at the start: held fixed, but touching, shading and dragging the others; the default empty box freezes none."},
      {.section = "particles", .name = "freeze_box_max", .type = ValueType::vector, .unit = "m", .member = bind_to(&CaseConfig::particles, &ParticlesConfig::freeze_box_max), .help = "Upper corner of the freeze box."},
      {.section = "particles", .name = "fill", .type = ValueType::choice, .choices = choice_list<dem::FillPattern>(), .member = bind_to(&CaseConfig::particles, &ParticlesConfig::fill), .help = "How the fill box is filled: a jittered simple cubic lattice or random positions."},
      {.section = "particles", .name = "fill_box_min", .type = ValueType::vector, .unit = "m", .member = bind_to(&CaseConfig::particles, &ParticlesConfig::fill_box_min), .help = "Lower corner of the box the particles are placed in; must lie inside the domain."},
      {.section = "particles", .name = "fill_box_max", .type = ValueType::vector, .default_from = "domain.size", .unit = "m", .member = bind_to(&CaseConfig::particles, &ParticlesConfig::fill_box_max), .help = "Upper corner of the fill box; must lie inside the domain."},
      {.section = "particles", .name = "fill_jitter", .type = ValueType::real, .range = closed(0, 1), .unit = "-", .member = bind_to(&CaseConfig::particles, &ParticlesConfig::fill_jitter), .help = "Fraction of the diameter added as lattice gap and used as random offset."},

      // [[species]]
      {.section = "species", .name = "distribution", .type = ValueType::choice, .default_value = std::string(name(species.distribution)), .choices = choice_list<dem::SizeDistribution>(), .help = "Diameters of the species: all equal (fixed), normal or log-normal with a mean and standard deviation and truncated, or a table of diameters and fractions."},
      {.section = "species", .name = "diameter", .type = ValueType::real, .default_value = species.diameter, .is_required = true, .range = open_closed(0, 1), .unit = "m", .help = "The diameter (fixed), or the mean diameter of the untruncated distribution.", .applies_when = Condition{"distribution", {"fixed", "normal", "log-normal"}}},
      {.section = "species", .name = "standard_deviation", .type = ValueType::real, .default_value = 0.1e-3, .is_required = true, .range = open_closed(0, 1), .unit = "m", .help = "Standard deviation of the diameter of the untruncated distribution.", .applies_when = spread_out},
      {.section = "species", .name = "minimum_diameter", .type = ValueType::real, .default_value = 0.9e-3, .is_required = true, .range = open_closed(0, 1), .unit = "m", .help = "Smallest diameter drawn (truncation; below the mean).", .applies_when = spread_out},
      {.section = "species", .name = "maximum_diameter", .type = ValueType::real, .default_value = 1.5e-3, .is_required = true, .range = open_closed(0, 1), .unit = "m", .help = "Largest diameter drawn (truncation; above the mean); the fill lattice takes its spacing.", .applies_when = spread_out},
      {.section = "species", .name = "diameters", .type = ValueType::real_list, .default_value = std::vector<double>{0.8e-3, 1.0e-3}, .is_required = true, .range = open_closed(0, 1), .unit = "m", .help = "The diameters of the table.", .applies_when = Condition{"distribution", {"table"}}},
      {.section = "species", .name = "fractions", .type = ValueType::real_list, .default_value = std::vector<double>{0.4, 0.6}, .is_required = true, .range = closed(0, 1), .unit = "-", .help = "Fraction of each diameter of the table, one per diameter, summing to 1.", .applies_when = Condition{"distribution", {"table"}}},
      {.section = "species", .name = "fraction_basis", .type = ValueType::choice, .default_value = std::string(name(species.fraction_basis)), .choices = choice_list<dem::FractionBasis>(), .help = "Whether the table's fractions count particles (number) or their mass.", .applies_when = Condition{"distribution", {"table"}}},
      {.section = "species", .name = "density", .type = ValueType::real, .default_value = species.density, .is_required = true, .range = open_closed(0, 1e5), .unit = "kg/m^3", .help = "Solid density of the species."},
      {.section = "species", .name = "count", .type = ValueType::integer, .default_value = species.count, .range = closed(0, 1e8), .help = "Particles of the species; 0 when mass_fraction shares particles.count instead. Either every species gives a count or every one a mass fraction."},
      {.section = "species", .name = "mass_fraction", .type = ValueType::real, .default_value = species.mass_fraction, .range = closed(0, 1), .unit = "-", .help = "The species' share of the filled bed's mass (the particles.count particles split accordingly); the fractions sum to 1."},
      {.section = "species", .name = "restitution", .type = ValueType::real, .default_from = "contact.restitution", .range = open_closed(0, 1), .unit = "-", .help = "Restitution of two particles of the species; with another species the pair takes the geometric mean sqrt(e_a e_b) (docs/model.md §3c)."},
      {.section = "species", .name = "friction", .type = ValueType::real, .default_from = "contact.friction", .range = closed(0, 10), .unit = "-", .help = "Coulomb friction of two particles of the species; with another species the pair takes the smaller of the two."},
      {.section = "species", .name = "wall_restitution", .type = ValueType::real, .default_from = "contact.wall_restitution", .range = open_closed(0, 1), .unit = "-", .help = "Restitution of a particle of the species on a wall."},
      {.section = "species", .name = "wall_friction", .type = ValueType::real, .default_from = "contact.wall_friction", .range = closed(0, 10), .unit = "-", .help = "Coulomb friction of a particle of the species on a wall."},
      {.section = "species", .name = "normal_stiffness", .type = ValueType::real, .default_from = "contact.normal_stiffness", .range = open_closed(0, 1e12), .unit = "N/m", .help = "Linear law: k_n of two particles of the species; a pair of species takes 2 k_a k_b / (k_a + k_b), a wall meets the species as a body of contact.normal_stiffness (docs/model.md §3c)."},
      {.section = "species", .name = "tangential_stiffness", .type = ValueType::real, .default_from = "contact.tangential_stiffness", .range = closed(0, 1e12), .unit = "N/m", .help = "Linear law: k_t of two particles of the species, combined with other species and walls as normal_stiffness is."},
      {.section = "species", .name = "young_modulus", .type = ValueType::real, .default_from = "contact.young_modulus", .range = open_closed(0, 1e13), .unit = "Pa", .help = "Hertz-Mindlin: Young's modulus of the species' material; a pair of species or a species on a wall (of the [contact] material) takes Hertz's two-material moduli."},
      {.section = "species", .name = "poisson_ratio", .type = ValueType::real, .default_from = "contact.poisson_ratio", .range = closed_open(0, 0.5), .unit = "-", .help = "Hertz-Mindlin: Poisson ratio of the species' material."},
      {.section = "species", .name = "frozen", .type = ValueType::boolean, .default_value = species.frozen, .help = "Hold every particle of the species fixed (a fixed bed, a target): it still touches, shades and drags the others and the gas."},

      // [[particle]]
      {.section = "particle", .name = "position", .type = ValueType::vector, .default_value = Vec3{{0.1, 0.05, 0.0048}}, .is_required = true, .unit = "m", .help = "Centre of the particle; the sphere must lie inside the domain."},
      {.section = "particle", .name = "velocity", .type = ValueType::vector, .default_value = listed.velocity, .range = closed(-1000, 1000), .unit = "m/s", .help = "Velocity at the start."},
      {.section = "particle", .name = "angular_velocity", .type = ValueType::vector, .default_value = listed.angular_velocity, .range = closed(-1e6, 1e6), .unit = "rad/s", .help = "Angular velocity at the start."},
      {.section = "particle", .name = "diameter", .type = ValueType::real, .default_value = 1.2e-3, .is_required = true, .range = open_closed(0, 1), .unit = "m", .help = "Diameter of the particle."},
      {.section = "particle", .name = "density", .type = ValueType::real, .default_value = 2600.0, .is_required = true, .range = open_closed(0, 1e5), .unit = "kg/m^3", .help = "Solid density of the particle."},
      {.section = "particle", .name = "species", .type = ValueType::integer, .default_value = std::int64_t{listed.species}, .range = closed(0, 65535), .help = "Species index (the place of a [[species]] entry, from 0), for the output and for freezing by species."},
      {.section = "particle", .name = "frozen", .type = ValueType::boolean, .default_value = listed.frozen, .help = "Hold the particle fixed: it still touches, shades and drags the others and the gas."},

      // [contact]
      {.section = "contact", .name = "normal_stiffness", .type = ValueType::real, .range = open_closed(0, 1e12), .unit = "N/m", .member = both_contacts(&dem::ContactParameters::normal_stiffness), .help = "Linear spring stiffness k_n of the normal force."},
      {.section = "contact", .name = "tangential_stiffness", .type = ValueType::real, .range = closed(0, 1e12), .unit = "N/m", .member = both_contacts(&dem::ContactParameters::tangential_stiffness), .help = "Linear spring stiffness k_t of the tangential force."},
      {.section = "contact", .name = "restitution", .type = ValueType::real, .range = open_closed(0, 1), .unit = "-", .member = bind_to(&CaseConfig::particle_contact, &dem::ContactParameters::restitution), .help = "Particle-particle coefficient of restitution e; sets the normal damping."},
      {.section = "contact", .name = "friction", .type = ValueType::real, .range = closed(0, 10), .unit = "-", .member = bind_to(&CaseConfig::particle_contact, &dem::ContactParameters::friction), .help = "Particle-particle Coulomb friction coefficient."},
      {.section = "contact", .name = "tangential_damping_ratio", .type = ValueType::real, .range = closed(0, 10), .unit = "-", .member = both_contacts(&dem::ContactParameters::tangential_damping_ratio), .help = "Tangential to normal damping coefficient ratio eta_t/eta_n (MFiX DES_ETAT_FAC default)."},
      {.section = "contact", .name = "wall_restitution", .type = ValueType::real, .range = open_closed(0, 1), .unit = "-", .member = bind_to(&CaseConfig::wall_contact, &dem::ContactParameters::restitution), .help = "Particle-wall coefficient of restitution."},
      {.section = "contact", .name = "wall_friction", .type = ValueType::real, .range = closed(0, 10), .unit = "-", .member = bind_to(&CaseConfig::wall_contact, &dem::ContactParameters::friction), .help = "Particle-wall Coulomb friction coefficient."},
      {.section = "contact", .name = "limit_force", .type = ValueType::boolean, .member = both_contacts(&dem::ContactParameters::limit_force), .help = "Clip the attractive normal force at the end of a contact (LIGGGHTS limitForce)."},
      {.section = "contact", .name = "law", .type = ValueType::choice, .choices = choice_list<dem::ContactLawKind>(), .member = both_contacts(&dem::ContactParameters::law), .help = "Normal and tangential force law: the linear spring-dashpot (normal_stiffness, tangential_stiffness) or Hertz-Mindlin (young_modulus, poisson_ratio); docs/model.md §3."},
      {.section = "contact", .name = "damping", .type = ValueType::choice, .choices = choice_list<dem::NormalDamping>(), .member = both_contacts(&dem::ContactParameters::damping), .help = "Linear law: calibrated chooses the dashpot so that the integrator at run.time_step rebounds with the set restitution (docs/model.md §3a); continuous is exact only as the step goes to zero (the reference paper's plain scheme)."},
      {.section = "contact", .name = "young_modulus", .type = ValueType::real, .range = open_closed(0, 1e13), .unit = "Pa", .member = both_contacts(&dem::ContactParameters::young_modulus), .help = "Hertz-Mindlin: Young's modulus E of particles and walls (a softened DEM value; glass is 6.3e10)."},
      {.section = "contact", .name = "poisson_ratio", .type = ValueType::real, .range = closed_open(0, 0.5), .unit = "-", .member = both_contacts(&dem::ContactParameters::poisson_ratio), .help = "Hertz-Mindlin: Poisson ratio of particles and walls."},
      {.section = "contact", .name = "impact_speed", .type = ValueType::real, .range = open_closed(0, 1e3), .unit = "m/s", .member = both_contacts(&dem::ContactParameters::impact_speed), .help = "Normal impact speed at which the time-step rule takes the Hertz contact time and overlap_limit is compared with the largest overlap."},
      {.section = "contact", .name = "rolling_friction", .type = ValueType::real, .range = closed(0, 1), .unit = "-", .member = both_contacts(&dem::ContactParameters::rolling_friction), .help = "Rolling resistance mu_r of the constant directional torque model, particles and walls; 0 = none."},
      {.section = "contact", .name = "overlap_limit", .type = ValueType::real, .range = open_closed(0, 0.5), .unit = "-", .member = bind_to(&CaseConfig::overlap_limit), .help = "Largest overlap, as a fraction of the smallest particle diameter, before the run ends with an error."},

      // [neighbour]
      {.section = "neighbour", .name = "skin", .type = ValueType::real, .range = open_closed(0, 1), .unit = "m", .member = bind_to(&CaseConfig::neighbour, &dem::NeighbourSettings::skin), .help = "Verlet list skin distance; must be smaller than the particle diameter."},
      {.section = "neighbour", .name = "sort_interval", .type = ValueType::integer, .range = closed(0, 1e9), .unit = "steps", .member = bind_to(&CaseConfig::neighbour, &dem::NeighbourSettings::sort_interval), .help = "Steps between re-sorts of the particles by cell; 0 = never re-sort."},

      // [output]
      {.section = "output", .name = "snapshot_interval", .type = ValueType::real, .range = closed(0, 1e4), .unit = "s", .member = bind_to(&CaseConfig::output, &OutputConfig::snapshot_interval), .help = "Simulated time between snapshots; 0 = final state only."},
      {.section = "output", .name = "checkpoint_interval", .type = ValueType::real, .range = closed(0, 1e4), .unit = "s", .member = bind_to(&CaseConfig::output, &OutputConfig::checkpoint_interval), .help = "Simulated time between full-state checkpoints (checkpoint.h5, for --resume); 0 = at the end and on a stop only."},
      {.section = "output", .name = "gas_frame_interval", .type = ValueType::real, .range = closed(0, 1e4), .unit = "s", .member = bind_to(&CaseConfig::output, &OutputConfig::gas_frame_interval), .help = "Simulated time between gas frames gas_NNNNNN.h5: the gas fields and tracers without the particles, light enough for the millisecond frames an eruption needs (cfd-dem); 0 = none. May change on --resume."},
      {.section = "output", .name = "directory", .type = ValueType::string, .member = bind_to(&CaseConfig::output, &OutputConfig::directory), .help = "Directory the output files are written to."},
      {.section = "output", .name = "particle_forces", .type = ValueType::boolean, .member = bind_to(&CaseConfig::output, &OutputConfig::particle_forces), .help = "Write the contact, drag and pressure-gradient force of every particle into each snapshot (/particles/contact_force, wall_force, drag_force, pressure_gradient_force, of the last force evaluation of the step; docs/model.md §18)."},

      // [probes]
      {.section = "probes", .name = "interval", .type = ValueType::real, .range = closed(0, 1e4), .unit = "s", .member = bind_to(&CaseConfig::probes, &ProbesConfig::interval), .help = "Simulated time between probe rows (probe_particles.csv, probe_points.csv), from t = 0; 0 = every time-loop step. May change on --resume."},

      // [[particle_probe]]
      {.section = "particle_probe", .name = "id", .type = ValueType::integer, .default_value = std::int64_t{0},
       .is_required = true, .range = closed(0, 4294967295.0),
       .help = "Id of the particle traced (a filled bed numbers its particles 0 to particles.count - 1)."},

      // [[point_probe]]
      {.section = "point_probe", .name = "name", .type = ValueType::string, .default_value = std::string("plenum"),
       .is_required = true,
       .help = "Name of the point in probe_points.csv: lower-case letters, digits and underscores."},
      {.section = "point_probe", .name = "position", .type = ValueType::vector, .default_value = Vec3{{0.1, 0.05, 0.0048}},
       .is_required = true, .unit = "m",
       .help = "Point inside the domain; the probe reports the values of the gas cell holding it (cell values, not interpolated)."},

      // [averages]
      {.section = "averages", .name = "start_time", .type = ValueType::real, .range = closed(0, 1e4), .unit = "s", .member = bind_to(&CaseConfig::averages, &AveragesConfig::start_time), .help = "Time after which the gas and particle fields are time-averaged into averages.h5 (cfd-dem); 1e4 = never."},

      // [bubbles]
      {.section = "bubbles", .name = "interval", .type = ValueType::real, .range = closed(0, 1e4), .unit = "s", .member = bind_to(&CaseConfig::bubbles, &BubblesConfig::interval), .help = "Simulated time between bubble frames (bubbles.csv, bed_surface.csv; cfd-dem); 0 = no bubble tracking."},
      {.section = "bubbles", .name = "threshold", .type = ValueType::real, .range = open(0, 1), .unit = "-", .member = bind_to(&CaseConfig::bubbles, &BubblesConfig::threshold), .help = "Void fraction above which a cell belongs to a bubble; also the bed surface."},

      // [eruptions]
      {.section = "eruptions", .name = "void_threshold", .type = ValueType::real, .range = open(0, 1), .unit = "-", .member = eruption_setting(&EruptionSettings::void_threshold), .help = "eps_b: a bubble is a connected region with eps above it (scan 0.7-0.85 for robustness)."},
      {.section = "eruptions", .name = "surface_solids_fraction", .type = ValueType::real, .range = open(0, 1), .unit = "-", .member = eruption_setting(&EruptionSettings::surface_solids_fraction), .help = "Bed surface y_s(x): the highest y where the solids fraction 1 - eps exceeds this; also the least solids fraction of a dome-shell cell in the apex velocity."},
      {.section = "eruptions", .name = "eruption_thickness", .type = ValueType::real, .range = closed(0, 100), .unit = "d_p", .member = eruption_setting(&EruptionSettings::eruption_thickness), .help = "The bubble erupts (t_e) when it connects to the freeboard or its dome thins to this many particle diameters."},
      {.section = "eruptions", .name = "minimum_bubble_cells", .type = ValueType::integer, .range = closed(1, 1000000), .unit = "cells", .member = eruption_setting(&EruptionSettings::minimum_bubble_cells), .help = "A void of fewer cells is too small to be a bubble whose eruption is measured (grid-scale noise)."},
      {.section = "eruptions", .name = "reclosing_time", .type = ValueType::real, .range = closed(0, 100), .unit = "d_b/u_b", .member = eruption_setting(&EruptionSettings::reclosing_time), .help = "A bubble first seen less than this many rise times after an eruption, in cells of that eruption's bubble, is that dome re-closing, not a new eruption."},
      {.section = "eruptions", .name = "sampling_height", .type = ValueType::integer, .range = closed(0, 100), .unit = "cells", .member = eruption_setting(&EruptionSettings::sampling_height), .help = "h_s: the release is measured through a line this many cells above the local surface."},
      {.section = "eruptions", .name = "pre_window", .type = ValueType::real, .range = closed(0, 100), .unit = "d_b/u_b", .member = eruption_setting(&EruptionSettings::pre_window), .help = "tau_1: the release window opens this many bubble rise times d_b/u_b before t_e (pre-eruption seepage)."},
      {.section = "eruptions", .name = "post_window_cap", .type = ValueType::real, .range = open_closed(0, 100), .unit = "d_b/u_b", .member = eruption_setting(&EruptionSettings::post_window_cap), .help = "tau_2 is at most this many bubble rise times after t_e."},
      {.section = "eruptions", .name = "release_fraction", .type = ValueType::real, .range = open_closed(0, 1), .unit = "-", .member = eruption_setting(&EruptionSettings::release_fraction), .help = "tau_2 ends at the first frame after t_e by which this fraction of the window's tracer has crossed."},
      {.section = "eruptions", .name = "minimum_rise_velocity", .type = ValueType::real, .range = open_closed(0, 100), .unit = "m/s", .member = eruption_setting(&EruptionSettings::minimum_rise_velocity), .help = "Floor of u_b in the rise time d_b/u_b, for bubbles seen in too few frames to fit a rise velocity."},
      {.section = "eruptions", .name = "tracer_threshold", .type = ValueType::real, .range = open_closed(0, 1), .unit = "-", .member = eruption_setting(&EruptionSettings::tracer_threshold), .help = "c_th of the pocket test as a fraction of the largest tracer mass fraction in the bubble just before t_e (scan 0.1-0.3)."},
      {.section = "eruptions", .name = "central_band", .type = ValueType::real, .range = open(0, 10), .unit = "w", .member = eruption_setting(&EruptionSettings::central_band), .help = "F_c: the release within |xi| <= this, xi = (x - x_0)/w; also the dome-shell columns of the apex velocity."},
      {.section = "eruptions", .name = "side_band_inner", .type = ValueType::real, .range = open(0, 10), .unit = "w", .member = eruption_setting(&EruptionSettings::side_band_inner), .help = "F_m: the release out to |xi| = this; the margins (F_s) begin beyond it."},
      {.section = "eruptions", .name = "side_band_outer", .type = ValueType::real, .range = open(0, 10), .unit = "w", .member = eruption_setting(&EruptionSettings::side_band_outer), .help = "F_s: the margins end at |xi| = this, which also bounds R, A, F_pre and the peaks."},
      {.section = "eruptions", .name = "entropy_bins", .type = ValueType::integer, .range = closed(2, 1000), .member = eruption_setting(&EruptionSettings::entropy_bins), .help = "N equal xi-bins on [-1, 1] of the uniformity H = -sum p ln p / ln N."},
      {.section = "eruptions", .name = "smoothing_width", .type = ValueType::real, .range = open(0, 10), .unit = "w", .member = eruption_setting(&EruptionSettings::smoothing_width), .help = "sigma of the Gaussian that smooths q(xi) before its peaks are counted."},
      {.section = "eruptions", .name = "peak_threshold", .type = ValueType::real, .range = open(0, 100), .unit = "-", .member = eruption_setting(&EruptionSettings::peak_threshold), .help = "A peak of the smoothed q counts when above this times the mean of q on the dome."},
      {.section = "eruptions", .name = "pocket_aspect_min", .type = ValueType::real, .range = open(0, 100), .unit = "-", .member = eruption_setting(&EruptionSettings::pocket_aspect_min), .help = "Pocket test: height over width of the tracer blob at least this."},
      {.section = "eruptions", .name = "pocket_aspect_max", .type = ValueType::real, .range = open(0, 100), .unit = "-", .member = eruption_setting(&EruptionSettings::pocket_aspect_max), .help = "Pocket test: height over width of the tracer blob at most this."},
      {.section = "eruptions", .name = "pocket_offset", .type = ValueType::real, .range = open(0, 10), .unit = "w", .member = eruption_setting(&EruptionSettings::pocket_offset), .help = "Pocket test: the blob's centroid within |xi| below this."},
      {.section = "eruptions", .name = "pocket_rise", .type = ValueType::real, .range = closed(0, 100), .unit = "w", .member = eruption_setting(&EruptionSettings::pocket_rise), .help = "Pocket test: the blob's centroid at least this many half-widths above the pre-eruption apex."},
      {.section = "eruptions", .name = "pocket_centroid", .type = ValueType::real, .range = open(0, 10), .unit = "-", .member = eruption_setting(&EruptionSettings::pocket_centroid), .help = "P1 (nose pocket): R below this, the pocket test true and F_c at least pocket_central_fraction."},
      {.section = "eruptions", .name = "central_centroid", .type = ValueType::real, .range = open(0, 10), .unit = "-", .member = eruption_setting(&EruptionSettings::central_centroid), .help = "P2 (apex-biased): R below this; P3 and P4 need R at least this."},
      {.section = "eruptions", .name = "lateral_centroid", .type = ValueType::real, .range = open(0, 10), .unit = "-", .member = eruption_setting(&EruptionSettings::lateral_centroid), .help = "P3 (homogeneous): R at most this; P5 (side release on collapse): R above this."},
      {.section = "eruptions", .name = "pocket_central_fraction", .type = ValueType::real, .range = closed(0, 1), .unit = "-", .member = eruption_setting(&EruptionSettings::pocket_central_fraction), .help = "P1: F_c at least this."},
      {.section = "eruptions", .name = "homogeneous_entropy", .type = ValueType::real, .range = closed(0, 1), .unit = "-", .member = eruption_setting(&EruptionSettings::homogeneous_entropy), .help = "P3: the uniformity H at least this."},
      {.section = "eruptions", .name = "flank_asymmetry", .type = ValueType::real, .range = closed(0, 1), .unit = "-", .member = eruption_setting(&EruptionSettings::flank_asymmetry), .help = "P4 (flank): |A| at least this, A = (Q_left - Q_right)/Q_tot."},
      {.section = "eruptions", .name = "apex_peak_offset", .type = ValueType::real, .range = open(0, 10), .unit = "w", .member = eruption_setting(&EruptionSettings::apex_peak_offset), .help = "P2: the single peak at |xi| below this."},
      {.section = "eruptions", .name = "side_peak_offset", .type = ValueType::real, .range = closed(0, 10), .unit = "w", .member = eruption_setting(&EruptionSettings::side_peak_offset), .help = "P5: both peaks at |xi| at least this."},
      {.section = "eruptions", .name = "interstitial_minimum_fluidisation_velocity", .type = ValueType::real, .range = closed(0, 100), .unit = "m/s", .member = eruption_setting(&EruptionSettings::interstitial_minimum_fluidisation_velocity), .help = "The interstitial velocity at minimum fluidisation, u_i = U_mf/eps_mf, for the bubble regime alpha = u_b/u_i reported beside the classes; 0 = unknown (alpha not reported)."},
      {.section = "eruptions", .name = "tracer", .type = ValueType::string, .member = bind_to(&CaseConfig::eruptions, &EruptionsConfig::tracer), .help = "The [[tracer]] whose release is classified; empty means the first."},
      {.section = "eruptions", .name = "on_the_fly", .type = ValueType::boolean, .member = bind_to(&CaseConfig::eruptions, &EruptionsConfig::on_the_fly), .help = "Analyse the eruptions during the run, at every gas frame (needs output.gas_frame_interval > 0 and a [[tracer]]); the run writes eruptions.csv, release_classes.csv and eruptions.h5 at every checkpoint and at the end, the tables `freeboard analyse eruptions` gives on its frames."},
      {.section = "eruptions", .name = "stop_after", .type = ValueType::integer, .range = closed(0, 1000000), .unit = "eruptions", .member = bind_to(&CaseConfig::eruptions, &EruptionsConfig::stop_after), .help = "End the run, as finished, once the on-the-fly analysis has this many eruptions whose release windows have closed (needs on_the_fly = true); 0 means run to run.end_time, which ends the run in any case."},

      // [[boundary]]
      {.section = "boundary", .name = "side", .type = ValueType::choice, .default_value = std::string("y-low"),
       .is_required = true, .choices = choice_list(boundary_side_names),
       .help = "Side of the box the entry describes; each side at most once."},
      {.section = "boundary", .name = "kind", .type = ValueType::choice, .default_value = std::string("wall"),
       .is_required = true, .choices = choice_list<flow::BoundaryKind>(),
       .help = "What the gas sees there; a periodic side needs its opposite side periodic too."},
      {.section = "boundary", .name = "slip", .type = ValueType::choice,
       .default_value = std::string(name(boundary.slip)), .choices = choice_list<flow::WallSlip>(),
       .help = "No-slip (the gas takes the wall velocity) or free-slip (zero tangential stress).",
       .applies_when = Condition{"kind", {"wall"}}},
      {.section = "boundary", .name = "wall_velocity", .type = ValueType::vector, .default_value = boundary.wall_velocity,
       .range = closed(-1000, 1000), .unit = "m/s",
       .help = "Velocity of a moving no-slip wall, tangential to it (the normal component must be 0).",
       .applies_when = Condition{"kind", {"wall"}}},
      {.section = "boundary", .name = "pressure", .type = ValueType::real, .default_value = boundary.pressure,
       .range = open_closed(0, 1e8), .unit = "Pa", .help = "Absolute pressure at the outlet.",
       .applies_when = Condition{"kind", {"outlet"}}},

      // [[boundary.segment]]
      {.section = "boundary.segment", .name = "from", .type = ValueType::vector, .default_value = Vec3{},
       .is_required = true, .unit = "m",
       .help = "Lower corner of the segment on the side; the component normal to the side is ignored."},
      {.section = "boundary.segment", .name = "to", .type = ValueType::vector, .default_value = Vec3{{0.2001, 0, 0.0096}},
       .is_required = true, .unit = "m", .help = "Upper corner of the segment: faces with centres in [from, to) blow."},
      {.section = "boundary.segment", .name = "superficial_velocity", .type = ValueType::real, .default_value = 0.665,
       .is_required = true, .range = closed(-1000, 1000), .unit = "m/s",
       .help = "Superficial gas velocity U_s = eps u into the domain; later segments override earlier ones."},
      {.section = "boundary.segment", .name = "start_time", .type = ValueType::real, .default_value = segment.start_time,
       .range = closed(0, 1e4), .unit = "s", .help = "Time at which the segment starts to blow."},
      {.section = "boundary.segment", .name = "ramp_time", .type = ValueType::real, .default_value = segment.ramp_time,
       .range = closed(0, 1e4), .unit = "s", .help = "Duration of the linear ramp from 0 to the full velocity; 0 = a step."},
  };
}

}  // namespace

const std::vector<SectionDeclaration>& case_sections() {
  static const std::vector<SectionDeclaration> sections = {
      {"run", "Time span, DEM time step and integrator."},
      {"domain", "The box the particles live in, and gravity."},
      {"gas", "The interstitial gas: equation of state and viscosity."},
      {"flow", "The gas grid, time step and solver numerics."},
      {"coupling", "Gas-particle coupling: drag law and void-fraction bounds."},
      {"particles", "Particle properties and the initial bed."},
      {"species", "A kind of particle of a filled bed: its size distribution, density and share, one entry per species.",
       true, std::nullopt,
       "A case without entries fills one kind of particle ([particles] count, diameter, density). The entries\n"
       "# below are examples, commented out: a normal and a tabled size distribution sharing the mass equally."},
      {"particle", "One particle of a bed stated particle by particle (for many, particles.file), one entry each.",
       true, std::nullopt,
       "Entries replace the fill. The entry below is an example, commented out: a frozen target sphere."},
      {"contact", "Linear spring-dashpot or Hertz-Mindlin contact with Coulomb friction and rolling resistance, particle-particle and particle-wall."},
      {"neighbour", "Verlet neighbour list and cell sorting."},
      {"output", "Snapshots, checkpoints and where they go."},
      {"probes", "Traces of chosen particles and of the gas at chosen points, at their own interval (cfd-dem for points)."},
      {"averages", "Time averages of the gas and particle fields (the reference paper's Fig. 5)."},
      {"bubbles", "Bubbles found and tracked in the void fraction as the run goes, and the bed surface."},
      {"eruptions", "Bubble eruptions at the surface and how each releases its tracer along the dome (freeboard analyse eruptions)."},
      {"boundary", "What the gas sees on a side of the box, one entry per side; sides not given keep the default set.",
       true, std::nullopt,
       "The entries below are the defaults, commented out: a case that leaves them out gets them anyway,\n"
       "# and they follow domain.size. Uncomment and edit an entry to change its side."},
      {"boundary.segment", "A piece of an inflow profile (inflow sides only); the faces no segment covers are closed.",
       true, Condition{"kind", {"inflow"}}},
      {"tracers", "Numerics shared by all passive tracers."},
      {"tracer", "A passive tracer carried by the gas (cfd-dem cases), one entry per tracer.", true, std::nullopt,
       "A case without entries has no tracer. The entry below is an example, commented out: gas through the\n"
       "# reference bed's 9.84 mm orifice, tagged with mass fraction 1."},
      {"tracer.injection", "A patch of an inflow side through which the tracer enters; the gas entering elsewhere carries none.",
       true},
      {"particle_probe", "A particle whose position, velocity, angular velocity and force probe_particles.csv traces, one entry per particle.",
       true, std::nullopt,
       "A case without entries traces no particle. The entry below is an example, commented out."},
      {"point_probe", "A point whose gas cell probe_points.csv traces (pressure, gas velocity, void fraction, tracers), one entry per point.",
       true, std::nullopt,
       "A case without entries traces no point. The entry below is an example, commented out: a pressure probe\n"
       "# low in the reference bed, where the bubbling frequency is read from (freeboard-analysis pressure-spectrum)."},
  };
  return sections;
}

const std::vector<KeyDeclaration>& case_keys() {
  static const std::vector<KeyDeclaration> keys = [] {
    std::vector<KeyDeclaration> declared = declare_keys();
    const CaseConfig defaults;
    for (KeyDeclaration& key : declared) {
      if (key.member.load && key.default_from.empty()) key.default_value = key.member.load(defaults);
    }
    return declared;
  }();
  return keys;
}

}  // namespace freeboard::casefile
