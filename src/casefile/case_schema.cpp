// The case-file schema of Freeboard (see case_schema.hpp).
//
// Defaults describe the reference pseudo-2D bed: a 0.2001 m x 0.5328 m x 9.6 mm slab of 1.2 mm glass
// beads (2600 kg/m^3), y vertical. The contact parameters are those of a soft-sphere linear
// spring-dashpot with Coulomb friction; the default DEM step, 2.5e-6 s, is below t_c/10 for them
// (t_c = 8.1e-5 s, the tangential period, see contact_time.hpp). The fill box has no range of its own:
// the cross-field check against the domain (cross_checks.cpp) is its range; nor have the inflow segment
// corners (boundary_checks.cpp).
//
// The gas and solver defaults are read from default-constructed flow::GasProperties and
// flow::FlowSettings, so the schema and the solver cannot disagree (air-like ideal gas at 298.15 K;
// 61 x 148 x 1 cells of about 3.3 mm x 3.6 mm, some three particle diameters, and a gas step of 40 DEM
// steps). The default [[boundary]] set is not declared
// here but built by default_boundaries.cpp, since it follows the domain size.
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
  const flow::GasProperties gas;
  const flow::FlowSettings flow;
  const coupling::CouplingSettings coupling;
  const scalar::TracerSettings tracer;
  const diagnostics::EruptionSettings eruptions;
  return {
      // [run]
      {.section = "run", .name = "end_time", .type = ValueType::real, .default_value = 0.1,
       .range = open_closed(0, 1e4), .unit = "s", .help = "Simulated time at which the run stops."},
      {.section = "run", .name = "time_step", .type = ValueType::real, .default_value = 2.5e-6,
       .range = open_closed(0, 1e-2), .unit = "s",
       .help = "DEM time step; must be at most t_c/10, t_c the particle contact duration."},
      {.section = "run", .name = "model", .type = ValueType::choice,
       .default_value = std::string(name(Model::cfd_dem)), .choices = choice_list(model_names),
       .help = "cfd-dem: particles in the volume-averaged gas ([gas], [flow], [coupling], [[boundary]]); dem: particles only."},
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

      // [gas]
      {.section = "gas", .name = "equation_of_state", .type = ValueType::choice,
       .default_value = std::string(name(gas.equation_of_state)), .choices = choice_list(equation_of_state_names),
       .help = "Ideal gas rho = p M / (R T) at a fixed temperature, or an incompressible gas of fixed density."},
      {.section = "gas", .name = "temperature", .type = ValueType::real, .default_value = gas.temperature,
       .range = open_closed(0, 5000), .unit = "K", .help = "Gas temperature T, uniform and constant (ideal gas)."},
      {.section = "gas", .name = "molar_mass", .type = ValueType::real, .default_value = gas.molar_mass,
       .range = open_closed(0, 1), .unit = "kg/mol", .help = "Molar mass M of the gas (ideal gas)."},
      {.section = "gas", .name = "viscosity", .type = ValueType::real, .default_value = gas.viscosity,
       .range = open_closed(0, 1), .unit = "Pa s", .help = "Dynamic viscosity mu of the gas, constant."},
      {.section = "gas", .name = "density", .type = ValueType::real, .default_value = gas.density,
       .range = open_closed(0, 1e5), .unit = "kg/m^3",
       .help = "Density of the incompressible gas; not used by the ideal gas, whose density follows the pressure."},

      // [flow]
      {.section = "flow", .name = "cells", .type = ValueType::integer_vector, .default_value = Index3{61, 148, 1},
       .range = closed(1, 4096),
       .help = "Gas cells along x, y and z; at least 2 along x and y, and z = 1 is the pseudo-2D slab."},
      {.section = "flow", .name = "time_step", .type = ValueType::real, .default_value = 1e-4,
       .range = open_closed(0, 1), .unit = "s", .help = "Gas time step; a whole multiple of run.time_step, the DEM step."},
      {.section = "flow", .name = "time_scheme", .type = ValueType::choice,
       .default_value = std::string(name(flow.time_scheme)), .choices = choice_list(time_scheme_names),
       .help = "Time discretisation of the gas equations: first-order backward Euler or second-order BDF2."},
      {.section = "flow", .name = "coupling", .type = ValueType::choice,
       .default_value = std::string(name(flow.coupling)), .choices = choice_list(pressure_coupling_names),
       .help = "Pressure-velocity coupling of the outer iterations: SIMPLE or SIMPLEC."},
      {.section = "flow", .name = "convection", .type = ValueType::choice,
       .default_value = std::string(name(flow.convection)), .choices = choice_list(tvd_limiter_names),
       .help = "Convection scheme of the gas momentum: first-order upwind or a TVD limiter by deferred correction."},
      {.section = "flow", .name = "velocity_relaxation", .type = ValueType::real, .default_value = flow.velocity_relaxation,
       .range = open_closed(0, 1), .unit = "-", .help = "Under-relaxation alpha_u of the momentum predictor."},
      {.section = "flow", .name = "pressure_relaxation", .type = ValueType::real, .default_value = flow.pressure_relaxation,
       .range = open_closed(0, 1), .unit = "-", .help = "Under-relaxation alpha_p of the pressure correction, p = p* + alpha_p p'."},
      {.section = "flow", .name = "mass_tolerance", .type = ValueType::real, .default_value = flow.mass_tolerance,
       .range = open(0, 1), .unit = "-", .help = "Normalised mass residual at which the outer iterations have converged."},
      {.section = "flow", .name = "momentum_tolerance", .type = ValueType::real, .default_value = flow.momentum_tolerance,
       .range = open(0, 1), .unit = "-", .help = "Normalised momentum residual at which the outer iterations have converged."},
      {.section = "flow", .name = "max_outer_iterations", .type = ValueType::integer, .default_value = std::int64_t{flow.max_outer_iterations},
       .range = closed(1, 100000), .help = "Most outer (pressure-velocity) iterations per gas time step."},
      {.section = "flow", .name = "linear_solver", .type = ValueType::choice,
       .default_value = std::string(name(flow.linear_solver)), .choices = choice_list(linear_solver_names),
       .help = "Linear solves: automatic (Krylov momentum, Cholesky pressure), direct, or iterative."},
      {.section = "flow", .name = "linear_tolerance", .type = ValueType::real, .default_value = flow.linear_tolerance,
       .range = open(0, 1), .unit = "-", .help = "Relative residual at which an iterative linear solve stops."},
      {.section = "flow", .name = "cfl_limit", .type = ValueType::real, .default_value = flow.cfl_limit,
       .range = open_closed(0, 100), .unit = "-", .help = "Largest gas Courant number allowed; a step above it is an error."},
      {.section = "flow", .name = "freeze_pressure_matrix", .type = ValueType::boolean,
       .default_value = flow.freeze_pressure_matrix,
       .help = "Factorise the pressure-correction matrix once per gas step and reuse it in later outer iterations."},

      // [coupling]
      {.section = "coupling", .name = "drag_law", .type = ValueType::choice,
       .default_value = std::string(name(coupling.drag_law)), .choices = choice_list(drag_law_names),
       .help = "Gas-particle drag: Beetstra et al. (2007), Gidaspow (Ergun / Wen-Yu) or Di Felice (1994)."},
      {.section = "coupling", .name = "minimum_void_fraction", .type = ValueType::real,
       .default_value = coupling.minimum_void_fraction, .range = open(0, 1), .unit = "-",
       .help = "Lower bound of the cells' void fraction; a settled bed of spheres is at 0.36-0.42."},
      {.section = "coupling", .name = "minimum_drag_void_fraction", .type = ValueType::real,
       .default_value = coupling.minimum_drag_void_fraction, .range = open(0, 1), .unit = "-",
       .help = "Lower clip of the void fraction in the drag law only (CFDEM's minVoidfraction)."},

      // [tracers]
      {.section = "tracers", .name = "integrator", .type = ValueType::choice,
       .default_value = std::string(name(tracer.integrator)), .choices = choice_list(tracer_integrator_names),
       .help = "Time integration of the tracers: ssp-rk3 and heun are explicit and bounded, imex treats diffusion implicitly."},
      {.section = "tracers", .name = "limiter", .type = ValueType::choice,
       .default_value = std::string(name(tracer.limiter)), .choices = choice_list(tvd_limiter_names),
       .help = "Face values of tracer advection: a bounded TVD limiter, or first-order upwind."},
      {.section = "tracers", .name = "courant_limit", .type = ValueType::real, .default_value = tracer.courant_limit,
       .range = open_closed(0, 1), .unit = "-",
       .help = "Largest advective Courant number of a tracer sub-step; the gas step is split to meet it."},
      {.section = "tracers", .name = "diffusion_limit", .type = ValueType::real, .default_value = tracer.diffusion_limit,
       .range = open_closed(0, 1), .unit = "-", .help = "Largest explicit diffusion number of a tracer sub-step."},

      // [[tracer]]
      {.section = "tracer", .name = "name", .type = ValueType::string, .default_value = std::string("orifice_gas"),
       .is_required = true,
       .help = "Name of the tracer: lower-case letters, digits and underscores; output datasets are named after it."},
      {.section = "tracer", .name = "diffusivity", .type = ValueType::real, .default_value = 1.1e-5,
       .range = closed(0, 1), .unit = "m^2/s",
       .help = "Molecular diffusivity in the gas (acetone in air at 298 K: 1.1e-5 m^2/s)."},
      {.section = "tracer", .name = "initial_mass_fraction", .type = ValueType::real, .default_value = 0.0,
       .range = closed(0, 1), .unit = "-", .help = "Mass fraction everywhere at the start."},

      // [[tracer.injection]]
      {.section = "tracer.injection", .name = "side", .type = ValueType::choice, .default_value = std::string("y-low"),
       .choices = choice_list(boundary_side_names), .help = "Inflow side the tracer enters through."},
      {.section = "tracer.injection", .name = "from", .type = ValueType::vector, .default_value = Vec3{{0.09513, 0, 0}},
       .is_required = true, .unit = "m",
       .help = "Lower corner of the patch on the side; the component normal to the side is ignored."},
      {.section = "tracer.injection", .name = "to", .type = ValueType::vector, .default_value = Vec3{{0.10497, 0, 0.0096}},
       .is_required = true, .unit = "m", .help = "Upper corner of the patch: faces with centres in [from, to) inject."},
      {.section = "tracer.injection", .name = "mass_fraction", .type = ValueType::real, .default_value = 1.0,
       .range = closed(0, 1), .unit = "-", .help = "Tracer mass fraction of the gas flowing in through the patch."},
      {.section = "tracer.injection", .name = "start_time", .type = ValueType::real, .default_value = 0.0,
       .range = closed(0, 1e4), .unit = "s", .help = "Time at which the injection starts."},
      {.section = "tracer.injection", .name = "stop_time", .type = ValueType::real, .default_value = 1e4,
       .range = closed(0, 1e4), .unit = "s", .help = "Time at which the injection stops (a pulse tags one bubble); 1e4 = never."},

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
      {.section = "output", .name = "checkpoint_interval", .type = ValueType::real, .default_value = 0.1,
       .range = closed(0, 1e4), .unit = "s",
       .help = "Simulated time between full-state checkpoints (checkpoint.h5, for --resume); 0 = at the end and on a stop only."},
      {.section = "output", .name = "gas_frame_interval", .type = ValueType::real, .default_value = 0.0,
       .range = closed(0, 1e4), .unit = "s",
       .help = "Simulated time between gas frames gas_NNNNNN.h5: the gas fields and tracers without the particles, "
               "light enough for the millisecond frames an eruption needs (cfd-dem); 0 = none. May change on --resume."},
      {.section = "output", .name = "directory", .type = ValueType::string, .default_value = std::string("output"),
       .help = "Directory the output files are written to."},

      // [averages]
      {.section = "averages", .name = "start_time", .type = ValueType::real, .default_value = 1e4,
       .range = closed(0, 1e4), .unit = "s",
       .help = "Time after which the gas and particle fields are time-averaged into averages.h5 (cfd-dem); 1e4 = never."},

      // [bubbles]
      {.section = "bubbles", .name = "interval", .type = ValueType::real, .default_value = 0.0,
       .range = closed(0, 1e4), .unit = "s",
       .help = "Simulated time between bubble frames (bubbles.csv, bed_surface.csv; cfd-dem); 0 = no bubble tracking."},
      {.section = "bubbles", .name = "threshold", .type = ValueType::real, .default_value = 0.8,
       .range = open(0, 1), .unit = "-", .help = "Void fraction above which a cell belongs to a bubble; also the bed surface."},

      // [eruptions]
      {.section = "eruptions", .name = "void_threshold", .type = ValueType::real, .default_value = eruptions.void_threshold,
       .range = open(0, 1), .unit = "-",
       .help = "eps_b: a bubble is a connected region with eps above it (scan 0.7-0.85 for robustness)."},
      {.section = "eruptions", .name = "surface_solids_fraction", .type = ValueType::real,
       .default_value = eruptions.surface_solids_fraction, .range = open(0, 1), .unit = "-",
       .help = "Bed surface y_s(x): the highest y where the solids fraction 1 - eps exceeds this; also the least "
               "solids fraction of a dome-shell cell in the apex velocity."},
      {.section = "eruptions", .name = "eruption_thickness", .type = ValueType::real,
       .default_value = eruptions.eruption_thickness, .range = closed(0, 100), .unit = "d_p",
       .help = "The bubble erupts (t_e) when it connects to the freeboard or its dome thins to this many particle diameters."},
      {.section = "eruptions", .name = "minimum_bubble_cells", .type = ValueType::integer,
       .default_value = std::int64_t{eruptions.minimum_bubble_cells}, .range = closed(1, 1000000), .unit = "cells",
       .help = "A void of fewer cells is too small to be a bubble whose eruption is measured (grid-scale noise)."},
      {.section = "eruptions", .name = "reclosing_time", .type = ValueType::real, .default_value = eruptions.reclosing_time,
       .range = closed(0, 100), .unit = "d_b/u_b",
       .help = "A bubble first seen less than this many rise times after an eruption, in cells of that eruption's bubble, "
               "is that dome re-closing, not a new eruption."},
      {.section = "eruptions", .name = "sampling_height", .type = ValueType::integer,
       .default_value = std::int64_t{eruptions.sampling_height}, .range = closed(0, 100), .unit = "cells",
       .help = "h_s: the release is measured through a line this many cells above the local surface."},
      {.section = "eruptions", .name = "pre_window", .type = ValueType::real, .default_value = eruptions.pre_window,
       .range = closed(0, 100), .unit = "d_b/u_b",
       .help = "tau_1: the release window opens this many bubble rise times d_b/u_b before t_e (pre-eruption seepage)."},
      {.section = "eruptions", .name = "post_window_cap", .type = ValueType::real, .default_value = eruptions.post_window_cap,
       .range = open_closed(0, 100), .unit = "d_b/u_b", .help = "tau_2 is at most this many bubble rise times after t_e."},
      {.section = "eruptions", .name = "release_fraction", .type = ValueType::real, .default_value = eruptions.release_fraction,
       .range = open_closed(0, 1), .unit = "-",
       .help = "tau_2 ends at the first frame after t_e by which this fraction of the window's tracer has crossed."},
      {.section = "eruptions", .name = "minimum_rise_velocity", .type = ValueType::real,
       .default_value = eruptions.minimum_rise_velocity, .range = open_closed(0, 100), .unit = "m/s",
       .help = "Floor of u_b in the rise time d_b/u_b, for bubbles seen in too few frames to fit a rise velocity."},
      {.section = "eruptions", .name = "tracer_threshold", .type = ValueType::real, .default_value = eruptions.tracer_threshold,
       .range = open_closed(0, 1), .unit = "-",
       .help = "c_th of the pocket test as a fraction of the largest tracer mass fraction in the bubble just before t_e (scan 0.1-0.3)."},
      {.section = "eruptions", .name = "central_band", .type = ValueType::real, .default_value = eruptions.central_band,
       .range = open(0, 10), .unit = "w",
       .help = "F_c: the release within |xi| <= this, xi = (x - x_0)/w; also the dome-shell columns of the apex velocity."},
      {.section = "eruptions", .name = "side_band_inner", .type = ValueType::real, .default_value = eruptions.side_band_inner,
       .range = open(0, 10), .unit = "w", .help = "F_m: the release out to |xi| = this; the margins (F_s) begin beyond it."},
      {.section = "eruptions", .name = "side_band_outer", .type = ValueType::real, .default_value = eruptions.side_band_outer,
       .range = open(0, 10), .unit = "w", .help = "F_s: the margins end at |xi| = this, which also bounds R, A, F_pre and the peaks."},
      {.section = "eruptions", .name = "entropy_bins", .type = ValueType::integer, .default_value = std::int64_t{eruptions.entropy_bins},
       .range = closed(2, 1000), .help = "N equal xi-bins on [-1, 1] of the uniformity H = -sum p ln p / ln N."},
      {.section = "eruptions", .name = "smoothing_width", .type = ValueType::real, .default_value = eruptions.smoothing_width,
       .range = open(0, 10), .unit = "w", .help = "sigma of the Gaussian that smooths q(xi) before its peaks are counted."},
      {.section = "eruptions", .name = "peak_threshold", .type = ValueType::real, .default_value = eruptions.peak_threshold,
       .range = open(0, 100), .unit = "-", .help = "A peak of the smoothed q counts when above this times the mean of q on the dome."},
      {.section = "eruptions", .name = "pocket_aspect_min", .type = ValueType::real, .default_value = eruptions.pocket_aspect_min,
       .range = open(0, 100), .unit = "-", .help = "Pocket test: height over width of the tracer blob at least this."},
      {.section = "eruptions", .name = "pocket_aspect_max", .type = ValueType::real, .default_value = eruptions.pocket_aspect_max,
       .range = open(0, 100), .unit = "-", .help = "Pocket test: height over width of the tracer blob at most this."},
      {.section = "eruptions", .name = "pocket_offset", .type = ValueType::real, .default_value = eruptions.pocket_offset,
       .range = open(0, 10), .unit = "w", .help = "Pocket test: the blob's centroid within |xi| below this."},
      {.section = "eruptions", .name = "pocket_rise", .type = ValueType::real, .default_value = eruptions.pocket_rise,
       .range = closed(0, 100), .unit = "w", .help = "Pocket test: the blob's centroid at least this many half-widths above the pre-eruption apex."},
      {.section = "eruptions", .name = "pocket_centroid", .type = ValueType::real, .default_value = eruptions.pocket_centroid,
       .range = open(0, 10), .unit = "-", .help = "P1 (nose pocket): R below this, the pocket test true and F_c at least pocket_central_fraction."},
      {.section = "eruptions", .name = "central_centroid", .type = ValueType::real, .default_value = eruptions.central_centroid,
       .range = open(0, 10), .unit = "-", .help = "P2 (apex-biased): R below this; P3 and P4 need R at least this."},
      {.section = "eruptions", .name = "lateral_centroid", .type = ValueType::real, .default_value = eruptions.lateral_centroid,
       .range = open(0, 10), .unit = "-", .help = "P3 (homogeneous): R at most this; P5 (side release on collapse): R above this."},
      {.section = "eruptions", .name = "pocket_central_fraction", .type = ValueType::real,
       .default_value = eruptions.pocket_central_fraction, .range = closed(0, 1), .unit = "-", .help = "P1: F_c at least this."},
      {.section = "eruptions", .name = "homogeneous_entropy", .type = ValueType::real, .default_value = eruptions.homogeneous_entropy,
       .range = closed(0, 1), .unit = "-", .help = "P3: the uniformity H at least this."},
      {.section = "eruptions", .name = "flank_asymmetry", .type = ValueType::real, .default_value = eruptions.flank_asymmetry,
       .range = closed(0, 1), .unit = "-", .help = "P4 (flank): |A| at least this, A = (Q_left - Q_right)/Q_tot."},
      {.section = "eruptions", .name = "apex_peak_offset", .type = ValueType::real, .default_value = eruptions.apex_peak_offset,
       .range = open(0, 10), .unit = "w", .help = "P2: the single peak at |xi| below this."},
      {.section = "eruptions", .name = "side_peak_offset", .type = ValueType::real, .default_value = eruptions.side_peak_offset,
       .range = closed(0, 10), .unit = "w", .help = "P5: both peaks at |xi| at least this."},
      {.section = "eruptions", .name = "interstitial_minimum_fluidisation_velocity", .type = ValueType::real,
       .default_value = eruptions.interstitial_minimum_fluidisation_velocity, .range = closed(0, 100), .unit = "m/s",
       .help = "The interstitial velocity at minimum fluidisation, u_i = U_mf/eps_mf, for the bubble regime alpha = u_b/u_i reported beside the classes; 0 = unknown (alpha not reported)."},
      {.section = "eruptions", .name = "tracer", .type = ValueType::string, .default_value = std::string(),
       .help = "The [[tracer]] whose release is classified; empty means the first."},
      {.section = "eruptions", .name = "on_the_fly", .type = ValueType::boolean, .default_value = false,
       .help = "Analyse the eruptions during the run, at every gas frame (needs output.gas_frame_interval > 0 and a "
               "[[tracer]]); the run writes eruptions.csv, release_classes.csv and eruptions.h5 at every checkpoint "
               "and at the end, the tables `freeboard analyse eruptions` gives on its frames."},
      {.section = "eruptions", .name = "stop_after", .type = ValueType::integer, .default_value = std::int64_t{0},
       .range = closed(0, 1000000), .unit = "eruptions",
       .help = "End the run, as finished, once the on-the-fly analysis has this many eruptions whose release windows "
               "have closed (needs on_the_fly = true); 0 means run to run.end_time, which ends the run in any case."},

      // [[boundary]]
      {.section = "boundary", .name = "side", .type = ValueType::choice, .default_value = std::string("y-low"),
       .is_required = true, .choices = choice_list(boundary_side_names),
       .help = "Side of the box the entry describes; each side at most once."},
      {.section = "boundary", .name = "kind", .type = ValueType::choice, .default_value = std::string("wall"),
       .is_required = true, .choices = choice_list(boundary_kind_names),
       .help = "What the gas sees there; a periodic side needs its opposite side periodic too."},
      {.section = "boundary", .name = "slip", .type = ValueType::choice,
       .default_value = std::string(name(flow::WallSlip::no_slip)), .choices = choice_list(wall_slip_names),
       .help = "No-slip (the gas takes the wall velocity) or free-slip (zero tangential stress).",
       .applies_when = Condition{"kind", {"wall"}}},
      {.section = "boundary", .name = "wall_velocity", .type = ValueType::vector, .default_value = Vec3{},
       .range = closed(-1000, 1000), .unit = "m/s",
       .help = "Velocity of a moving no-slip wall, tangential to it (the normal component must be 0).",
       .applies_when = Condition{"kind", {"wall"}}},
      {.section = "boundary", .name = "pressure", .type = ValueType::real, .default_value = 101325.0,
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
      {.section = "boundary.segment", .name = "start_time", .type = ValueType::real, .default_value = 0.0,
       .range = closed(0, 1e4), .unit = "s", .help = "Time at which the segment starts to blow."},
      {.section = "boundary.segment", .name = "ramp_time", .type = ValueType::real, .default_value = 0.0,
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
      {"contact", "Linear spring-dashpot contact with Coulomb friction, particle-particle and particle-wall."},
      {"neighbour", "Verlet neighbour list and cell sorting."},
      {"output", "Snapshots, checkpoints and where they go."},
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
  };
  return sections;
}

const std::vector<KeyDeclaration>& case_keys() {
  static const std::vector<KeyDeclaration> keys = declare_keys();
  return keys;
}

}  // namespace freeboard::casefile
