// Typed CaseConfig from resolved values (see build_config.hpp).
#include "casefile/build_config.hpp"

#include <algorithm>
#include <stdexcept>

#include "casefile/default_boundaries.hpp"

namespace freeboard::casefile {

namespace {

template <typename Enum, std::size_t n>
Enum enum_from_name(const std::array<std::string_view, n>& names, const std::string& text) {
  const auto found = std::find(names.begin(), names.end(), text);
  if (found == names.end()) throw std::logic_error("build_config: '" + text + "' is not a declared choice");
  return static_cast<Enum>(found - names.begin());
}

flow::InflowSegment build_segment(const ResolvedValues& entry) {
  const std::string section = "boundary.segment";
  flow::InflowSegment segment;
  segment.from = entry.vector(section, "from");
  segment.to = entry.vector(section, "to");
  segment.superficial_velocity = entry.real(section, "superficial_velocity");
  segment.start_time = entry.real(section, "start_time");
  segment.ramp_time = entry.real(section, "ramp_time");
  return segment;
}

scalar::TracerInjection build_injection(const ResolvedValues& entry) {
  const std::string section = "tracer.injection";
  const BoundaryPlace place = boundary_place(entry.text(section, "side"));
  scalar::TracerInjection injection;
  injection.axis = place.axis;
  injection.is_high_side = place.side == flow::Side::high;
  injection.from = entry.vector(section, "from");
  injection.to = entry.vector(section, "to");
  injection.mass_fraction = entry.real(section, "mass_fraction");
  injection.start_time = entry.real(section, "start_time");
  injection.stop_time = entry.real(section, "stop_time");
  return injection;
}

TracerConfig build_tracer(const ResolvedValues& entry) {
  TracerConfig tracer;
  tracer.name = entry.text("tracer", "name");
  tracer.diffusivity = entry.real("tracer", "diffusivity");
  tracer.initial_mass_fraction = entry.real("tracer", "initial_mass_fraction");
  for (const ResolvedValues* injection : entry.entries_of("tracer.injection")) tracer.injections.push_back(build_injection(*injection));
  return tracer;
}

// The keys an entry holds depend on its kind; the others are unresolved there and keep the member
// defaults of flow::BoundaryCondition.
flow::BoundaryCondition build_boundary(const ResolvedValues& entry) {
  const std::string section = "boundary";
  flow::BoundaryCondition boundary;
  boundary.kind = enum_from_name<flow::BoundaryKind>(boundary_kind_names, entry.text(section, "kind"));
  if (boundary.kind == flow::BoundaryKind::wall) {
    boundary.slip = enum_from_name<flow::WallSlip>(wall_slip_names, entry.text(section, "slip"));
    boundary.wall_velocity = entry.vector(section, "wall_velocity");
  }
  if (boundary.kind == flow::BoundaryKind::outlet) boundary.pressure = entry.real(section, "pressure");
  for (const ResolvedValues* segment : entry.entries_of("boundary.segment")) boundary.segments.push_back(build_segment(*segment));
  return boundary;
}

}  // namespace

BoundaryPlace boundary_place(const std::string& side) {
  const auto found = std::find(boundary_side_names.begin(), boundary_side_names.end(), side);
  if (found == boundary_side_names.end()) throw std::logic_error("boundary_place: '" + side + "' is not a side");
  const int position = static_cast<int>(found - boundary_side_names.begin());
  return {static_cast<Axis>(position / 2), static_cast<flow::Side>(position % 2)};
}

CaseConfig build_config(const ResolvedValues& values) {
  CaseConfig config;

  config.run.end_time = values.real("run", "end_time");
  config.run.time_step = values.real("run", "time_step");
  config.run.model = enum_from_name<Model>(model_names, values.text("run", "model"));
  config.run.integrator = enum_from_name<Integrator>(integrator_names, values.text("run", "integrator"));
  config.run.force_time_step = values.boolean("run", "force_time_step");
  config.run.seed = values.integer("run", "seed");

  config.domain.size = values.vector("domain", "size");
  config.domain.gravity = values.vector("domain", "gravity");
  config.domain.lid = values.boolean("domain", "lid");

  config.gas.equation_of_state =
      enum_from_name<flow::EquationOfState>(equation_of_state_names, values.text("gas", "equation_of_state"));
  config.gas.temperature = values.real("gas", "temperature");
  config.gas.molar_mass = values.real("gas", "molar_mass");
  config.gas.viscosity = values.real("gas", "viscosity");
  config.gas.density = values.real("gas", "density");

  config.coupling.drag_law = enum_from_name<coupling::DragLaw>(drag_law_names, values.text("coupling", "drag_law"));
  config.coupling.minimum_void_fraction = values.real("coupling", "minimum_void_fraction");
  config.coupling.minimum_drag_void_fraction = values.real("coupling", "minimum_drag_void_fraction");

  config.flow.cells = values.integer_vector("flow", "cells");
  config.flow.time_step = values.real("flow", "time_step");
  flow::FlowSettings& settings = config.flow.settings;
  settings.time_scheme = enum_from_name<flow::TimeScheme>(time_scheme_names, values.text("flow", "time_scheme"));
  settings.coupling = enum_from_name<flow::PressureCoupling>(pressure_coupling_names, values.text("flow", "coupling"));
  settings.convection = enum_from_name<TvdLimiter>(tvd_limiter_names, values.text("flow", "convection"));
  settings.velocity_relaxation = values.real("flow", "velocity_relaxation");
  settings.pressure_relaxation = values.real("flow", "pressure_relaxation");
  settings.mass_tolerance = values.real("flow", "mass_tolerance");
  settings.momentum_tolerance = values.real("flow", "momentum_tolerance");
  // The range [1, 100000] of the key keeps the count inside int.
  settings.max_outer_iterations = static_cast<int>(values.integer("flow", "max_outer_iterations"));
  settings.linear_solver = enum_from_name<flow::LinearSolverKind>(linear_solver_names, values.text("flow", "linear_solver"));
  settings.linear_tolerance = values.real("flow", "linear_tolerance");
  settings.cfl_limit = values.real("flow", "cfl_limit");
  settings.freeze_pressure_matrix = values.boolean("flow", "freeze_pressure_matrix");

  // Entries replace the default condition of their side; a side given twice is reported by
  // boundary_checks.cpp, and here the later entry wins.
  config.boundaries = default_boundaries(config.domain.size);
  for (const ResolvedValues* entry : values.entries_of("boundary")) {
    const BoundaryPlace place = boundary_place(entry->text("boundary", "side"));
    config.boundaries.at(place.axis, place.side) = build_boundary(*entry);
  }

  scalar::TracerSettings& tracer = config.tracer_settings;
  tracer.integrator = enum_from_name<scalar::TracerIntegrator>(tracer_integrator_names, values.text("tracers", "integrator"));
  tracer.limiter = enum_from_name<TvdLimiter>(tvd_limiter_names, values.text("tracers", "limiter"));
  tracer.courant_limit = values.real("tracers", "courant_limit");
  tracer.diffusion_limit = values.real("tracers", "diffusion_limit");
  for (const ResolvedValues* entry : values.entries_of("tracer")) config.tracers.push_back(build_tracer(*entry));

  config.particles.count = values.integer("particles", "count");
  config.particles.diameter = values.real("particles", "diameter");
  config.particles.density = values.real("particles", "density");
  config.particles.initial_bed = values.text("particles", "initial_bed");
  config.particles.fill = enum_from_name<FillPattern>(fill_pattern_names, values.text("particles", "fill"));
  config.particles.fill_box_min = values.vector("particles", "fill_box_min");
  config.particles.fill_box_max = values.vector("particles", "fill_box_max");
  config.particles.fill_jitter = values.real("particles", "fill_jitter");

  config.contact.normal_stiffness = values.real("contact", "normal_stiffness");
  config.contact.tangential_stiffness = values.real("contact", "tangential_stiffness");
  config.contact.restitution = values.real("contact", "restitution");
  config.contact.friction = values.real("contact", "friction");
  config.contact.tangential_damping_ratio = values.real("contact", "tangential_damping_ratio");
  config.contact.wall_restitution = values.real("contact", "wall_restitution");
  config.contact.wall_friction = values.real("contact", "wall_friction");
  config.contact.limit_force = values.boolean("contact", "limit_force");

  config.neighbour.skin = values.real("neighbour", "skin");
  config.neighbour.sort_interval = values.integer("neighbour", "sort_interval");

  config.output.snapshot_interval = values.real("output", "snapshot_interval");
  config.output.checkpoint_interval = values.real("output", "checkpoint_interval");
  config.output.gas_frame_interval = values.real("output", "gas_frame_interval");
  config.averages.start_time = values.real("averages", "start_time");
  config.bubbles.interval = values.real("bubbles", "interval");
  config.bubbles.threshold = values.real("bubbles", "threshold");
  config.output.directory = values.text("output", "directory");

  diagnostics::EruptionSettings& eruptions = config.eruptions.settings;
  auto eruption_key = [&](const char* name) { return values.real("eruptions", name); };
  eruptions.void_threshold = eruption_key("void_threshold");
  eruptions.surface_solids_fraction = eruption_key("surface_solids_fraction");
  eruptions.eruption_thickness = eruption_key("eruption_thickness");
  // The ranges of the integer keys keep them inside int.
  eruptions.minimum_bubble_cells = static_cast<int>(values.integer("eruptions", "minimum_bubble_cells"));
  eruptions.reclosing_time = eruption_key("reclosing_time");
  eruptions.sampling_height = static_cast<int>(values.integer("eruptions", "sampling_height"));
  eruptions.pre_window = eruption_key("pre_window");
  eruptions.post_window_cap = eruption_key("post_window_cap");
  eruptions.release_fraction = eruption_key("release_fraction");
  eruptions.minimum_rise_velocity = eruption_key("minimum_rise_velocity");
  eruptions.tracer_threshold = eruption_key("tracer_threshold");
  eruptions.central_band = eruption_key("central_band");
  eruptions.side_band_inner = eruption_key("side_band_inner");
  eruptions.side_band_outer = eruption_key("side_band_outer");
  eruptions.entropy_bins = static_cast<int>(values.integer("eruptions", "entropy_bins"));
  eruptions.smoothing_width = eruption_key("smoothing_width");
  eruptions.peak_threshold = eruption_key("peak_threshold");
  eruptions.pocket_aspect_min = eruption_key("pocket_aspect_min");
  eruptions.pocket_aspect_max = eruption_key("pocket_aspect_max");
  eruptions.pocket_offset = eruption_key("pocket_offset");
  eruptions.pocket_rise = eruption_key("pocket_rise");
  eruptions.pocket_centroid = eruption_key("pocket_centroid");
  eruptions.central_centroid = eruption_key("central_centroid");
  eruptions.lateral_centroid = eruption_key("lateral_centroid");
  eruptions.pocket_central_fraction = eruption_key("pocket_central_fraction");
  eruptions.homogeneous_entropy = eruption_key("homogeneous_entropy");
  eruptions.flank_asymmetry = eruption_key("flank_asymmetry");
  eruptions.apex_peak_offset = eruption_key("apex_peak_offset");
  eruptions.side_peak_offset = eruption_key("side_peak_offset");
  eruptions.interstitial_minimum_fluidisation_velocity = eruption_key("interstitial_minimum_fluidisation_velocity");
  config.eruptions.tracer = values.text("eruptions", "tracer");
  config.eruptions.on_the_fly = values.boolean("eruptions", "on_the_fly");
  config.eruptions.stop_after = values.integer("eruptions", "stop_after");
  return config;
}

}  // namespace freeboard::casefile
