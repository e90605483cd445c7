// Cross-field rules of the case file (see cross_checks.hpp).
#include "casefile/cross_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "casefile/boundary_checks.hpp"
#include "casefile/probe_checks.hpp"
#include "casefile/particle_checks.hpp"
#include "casefile/tracer_checks.hpp"
#include "casefile/contact_time.hpp"
#include "casefile/memory_estimate.hpp"
#include "casefile/toml_text.hpp"
#include "dem/species_contact.hpp"

namespace freeboard::casefile {

namespace {

// The line of the first of `keys` ("section.name") that the file writes, so the message points at what
// the user set.
int first_line(const ResolvedValues& values, std::initializer_list<std::string_view> keys) {
  for (const std::string_view key : keys) {
    const std::size_t dot = key.rfind('.');
    if (const int line = values.line(key.substr(0, dot), key.substr(dot + 1)); line > 0) return line;
  }
  return 0;
}

std::string significant(double value) { return format_significant(value, 4); }

// A count held in a double (it may exceed 64 bits for a large box of small particles).
std::string whole_number(double value) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, "%.0f", value);
  return buffer;
}

// "particles.diameter = 0.0012 m, particles.density = 2600 kg/m^3", or the lightest particle of the
// species or entries.
std::string lightest_text(const ParticlesConfig& particles, const ParticleSizes& sizes) {
  if (particles.species.empty() && particles.list.empty())
    return "particles.diameter = " + format_shortest(particles.diameter) +
           " m, particles.density = " + format_shortest(particles.density) + " kg/m^3";
  return "the lightest particle of " + std::string(sizes.source) + ", of diameter " +
         format_shortest(sizes.lightest_diameter) + " m and density " + format_shortest(sizes.lightest_density) +
         " kg/m^3";
}

// "particles.diameter = 0.0012 m" or "the largest diameter of the [[species]] entries, 0.0015 m".
std::string fill_diameter_text(const ParticlesConfig& particles, const ParticleSizes& sizes) {
  if (particles.species.empty()) return "particles.diameter = " + format_shortest(particles.diameter) + " m";
  return "the largest diameter of " + std::string(sizes.source) + ", " + format_shortest(sizes.largest_diameter) +
         " m,";
}

// Contact values the time-step rule and the overlap guard test: [contact]'s, and those of two particles
// of every [[species]] entry that sets contact values of its own. These bound every contact of the bed:
// a pair of two species takes stiffnesses, moduli and restitution between its species' own
// (species_contact.hpp), and a wall contact, with twice the effective mass, lasts longer than the pair
// of the same values. The lightest particle of the bed stands for each.
struct ContactSource {
  dem::ContactParameters contact;
  const ResolvedValues* entry;  // the [[species]] entry; nullptr for [contact]
  ContactTimes times;

  // How the message names key `name` of the source: "contact.normal_stiffness", "[[species]] 2 normal_stiffness".
  std::string key(std::string_view name) const {
    return (entry ? entry->label + " " : std::string("contact.")) + std::string(name);
  }
  // The line of the first of `names` the source's section writes.
  int first_line(const ResolvedValues& values, std::initializer_list<std::string_view> names) const {
    for (const std::string_view name : names)
      if (const int line = entry ? entry->line("species", name) : values.line("contact", name); line > 0) return line;
    return 0;
  }
};

std::vector<ContactSource> contact_sources(const CaseConfig& config, const ResolvedValues& values,
                                           const ParticleSizes& sizes) {
  const auto times = [&](const dem::ContactParameters& contact) {
    return particle_contact_times(contact, sizes.lightest_diameter, sizes.lightest_density);
  };
  std::vector<ContactSource> sources{{config.particle_contact, nullptr, times(config.particle_contact)}};
  const std::vector<const ResolvedValues*> entries = values.entries_of("species");
  for (std::size_t k = 0; k < config.particles.species.size() && k < entries.size(); ++k) {
    const dem::SpeciesContact& own = config.particles.species[k].contact;
    if (!own.sets_any()) continue;
    const dem::ContactParameters contact = dem::species_own_contact(config.particle_contact, own);
    sources.push_back({contact, entries[k], times(contact)});
  }
  return sources;
}

// The normal contact time of the time-step rule and the keys behind it.
std::string normal_time_sources(const ContactSource& source) {
  const dem::ContactParameters& contact = source.contact;
  const double duration = source.times.normal_duration;
  if (contact.law == dem::ContactLawKind::hertz_mindlin)
    return "the elastic Hertz contact duration " + significant(duration) +
           " s at contact.impact_speed = " + format_shortest(contact.impact_speed) + " m/s from " +
           source.key("young_modulus") + " = " + format_shortest(contact.young_modulus) + " Pa, " +
           source.key("poisson_ratio") + " = " + format_shortest(contact.poisson_ratio);
  return "the normal contact duration " + significant(duration) + " s from " + source.key("normal_stiffness") + " = " +
         format_shortest(contact.normal_stiffness) + " N/m, " + source.key("restitution") + " = " +
         format_shortest(contact.restitution);
}

// The tangential period of the time-step rule and the key behind it.
std::string tangential_time_sources(const ContactSource& source) {
  const double period = source.times.tangential_period;
  if (source.contact.law == dem::ContactLawKind::hertz_mindlin)
    return "Mindlin's tangential period at the largest overlap of that impact " + significant(period) + " s";
  if (std::isinf(period)) return "no tangential period as " + source.key("tangential_stiffness") + " = 0";
  return "the tangential period " + significant(period) + " s from " + source.key("tangential_stiffness") + " = " +
         format_shortest(source.contact.tangential_stiffness) + " N/m";
}

void check_time_step(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const ParticleSizes sizes = particle_sizes(config.particles);
  const std::vector<ContactSource> sources = contact_sources(config, values, sizes);
  const ContactSource& source = *std::min_element(sources.begin(), sources.end(), [](const auto& a, const auto& b) {
    return a.times.limiting < b.times.limiting;
  });
  const double limit = source.times.limiting / 10.0;
  if (config.run.time_step <= limit || config.run.force_time_step) return;

  const std::string rule = "above t_c/10 = " + significant(limit) + " s (t_c = " + significant(source.times.limiting) +
                           " s, the smaller of " + normal_time_sources(source) + ", " +
                           lightest_text(config.particles, sizes) + ", and " + tangential_time_sources(source) +
                           "); set run.force_time_step = true to allow";
  int line = values.line("run", "time_step");
  if (line == 0)
    line = source.contact.law == dem::ContactLawKind::hertz_mindlin
               ? source.first_line(values, {"young_modulus", "poisson_ratio"})
               : source.first_line(values, {"normal_stiffness", "tangential_stiffness", "restitution"});
  if (line == 0) line = first_line(values, {"contact.impact_speed", "particles.diameter", "particles.density"});
  problems.push_back({line, "[run] time_step = " + format_toml_real(config.run.time_step), rule});
}

// The overlap guard must leave room for the overlap of an impact at the stated speed.
void check_overlap_limit(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  // The lightest particle: its impact is the longest relative to its size among those the guard sees.
  const ParticleSizes sizes = particle_sizes(config.particles);
  const std::vector<ContactSource> sources = contact_sources(config, values, sizes);
  const ContactSource& source = *std::max_element(sources.begin(), sources.end(), [](const auto& a, const auto& b) {
    return a.times.largest_overlap < b.times.largest_overlap;
  });
  const double allowed = config.overlap_limit * sizes.lightest_diameter;
  if (source.times.largest_overlap < allowed) return;
  const int line = first_line(values, {"contact.overlap_limit", "contact.impact_speed"});
  const std::string of_whom = source.entry ? " of two particles of " + source.entry->label : "";
  problems.push_back({line, "[contact] overlap_limit = " + format_toml_real(config.overlap_limit),
                      "allows overlaps up to " + significant(allowed) + " m, not above the largest overlap " +
                          significant(source.times.largest_overlap) + " m of a particle-particle impact" + of_whom +
                          " at contact.impact_speed = " + format_shortest(config.particle_contact.impact_speed) +
                          " m/s; raise it or lower the impact speed"});
}

// Returns true if the fill box passed, so that the capacity rule only runs on a sensible box.
bool check_fill_box(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const ParticlesConfig& particles = config.particles;
  const ParticleSizes sizes = particle_sizes(particles);
  const Vec3& size = config.domain.size;
  const std::string domain_text = " (domain.size = " + format_toml_vector(size) + ")";
  const std::string box_text = "[particles] fill_box_min = " + format_toml_vector(particles.fill_box_min) +
                               ", fill_box_max = " + format_toml_vector(particles.fill_box_max);
  const int line =
      first_line(values, {"particles.fill_box_max", "particles.fill_box_min", "domain.size", "particles.diameter"});
  std::string outside;
  std::string too_thin;
  for (int axis = 0; axis < 3; ++axis) {
    const char* axis_name = axis == 0 ? "x" : axis == 1 ? "y" : "z";
    const double lower = particles.fill_box_min[axis];
    const double upper = particles.fill_box_max[axis];
    // Written as "inside" tests so that NaN fails them.
    if (!(lower >= 0.0 && lower <= size[axis] && upper >= 0.0 && upper <= size[axis])) {
      outside += std::string(outside.empty() ? "" : "; ") + axis_name + " from " + format_shortest(lower) + " to " +
                 format_shortest(upper) + " m is not inside [0, " + format_shortest(size[axis]) + "] m";
    }
    if (!(upper - lower >= sizes.largest_diameter)) {
      too_thin += std::string(too_thin.empty() ? "" : "; ") + axis_name + " width " + significant(upper - lower) + " m";
    }
  }
  if (!outside.empty()) {
    problems.push_back({line, box_text, "the fill box must lie inside the domain: " + outside + domain_text});
  }
  if (!too_thin.empty()) {
    problems.push_back({line, box_text,
                        "the fill box must be at least " + fill_diameter_text(particles, sizes) +
                            " wide along every axis: " + too_thin});
  }
  return outside.empty() && too_thin.empty();
}

void check_fill_capacity(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const ParticlesConfig& particles = config.particles;
  const ParticleSizes sizes = particle_sizes(particles);
  const double spacing = sizes.largest_diameter * (1.0 + particles.fill_jitter);
  double capacity = 1.0;
  std::string per_axis;
  for (int axis = 0; axis < 3; ++axis) {
    const double width = particles.fill_box_max[axis] - particles.fill_box_min[axis];
    // The small allowance keeps a width of exactly n spacings (in decimal) from rounding down to n - 1.
    const double n_along_axis = std::floor(width / spacing * (1.0 + 1e-12));
    capacity *= n_along_axis;
    per_axis += (axis > 0 ? " x " : "") + whole_number(n_along_axis);
  }
  if (static_cast<double>(sizes.fill_count) <= capacity) return;
  const int line = first_line(values, {"particles.count", "particles.fill_box_max", "particles.fill_box_min",
                                       "particles.diameter", "particles.fill_jitter", "domain.size"});
  const std::string subject = particles.species.empty() || particles.species.front().count == 0
                                  ? "[particles] count = " + std::to_string(particles.count)
                                  : "[[species]] count, " + std::to_string(sizes.fill_count) + " in all";
  const std::string diameter = particles.species.empty() ? "particles.diameter" : "the largest species diameter";
  problems.push_back({line, subject,
                      "more than the fill box holds: " + whole_number(capacity) + " (" + per_axis +
                          ") on a simple cubic lattice of spacing " + diameter +
                          " * (1 + particles.fill_jitter) = " + significant(spacing) +
                          " m between particles.fill_box_min = " + format_toml_vector(particles.fill_box_min) +
                          " and particles.fill_box_max = " + format_toml_vector(particles.fill_box_max)});
}

void check_skin(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const ParticleSizes sizes = particle_sizes(config.particles);
  if (config.neighbour.skin < sizes.smallest_diameter) return;
  const int line = first_line(values, {"neighbour.skin", "particles.diameter"});
  const std::string diameter = config.particles.species.empty() && config.particles.list.empty()
                                   ? "particles.diameter = "
                                   : "the smallest diameter of " + std::string(sizes.source) + ", ";
  problems.push_back({line, "[neighbour] skin = " + format_toml_real(config.neighbour.skin),
                      "must be smaller than " + diameter + format_shortest(sizes.smallest_diameter) + " m"});
}

// "33.3333": a number of steps as a reader counts them.
std::string step_count(double steps) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", steps);
  return buffer;
}

// The gas step is a whole number of DEM steps, so that the particles meet the gas at the end of each
// gas step without a fractional DEM step.
void check_flow_time_step(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const double steps = config.flow.time_step / config.run.time_step;
  const double whole_steps = std::round(steps);
  // The tolerance absorbs decimal steps that are not exact in binary (1e-4 / 2.5e-6 is 40 to 1 ulp).
  if (whole_steps >= 1.0 && std::fabs(steps - whole_steps) <= 1e-9 * steps) return;
  const int line = first_line(values, {"flow.time_step", "run.time_step"});
  problems.push_back({line, "[flow] time_step = " + format_toml_real(config.flow.time_step),
                      "must be a whole multiple of run.time_step = " + format_shortest(config.run.time_step) +
                          " s (the DEM step), within 1e-9 relative; it is " + step_count(steps) + " DEM steps"});
}

// The gas grid resolves the bed width and height: with a single cell along x or y there is no interior
// face for the velocity along that axis, and the flow cannot turn. A single cell through the thickness
// (z = 1) is the pseudo-2D slab of docs/model.md §11 and allowed.
void check_flow_cells(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const Index3& cells = config.flow.cells;
  std::string too_few;
  for (const Axis axis : {Axis::x, Axis::y}) {
    if (cells[index(axis)] >= 2) continue;
    too_few += std::string(too_few.empty() ? "" : " and ") + freeboard::name(axis);
  }
  if (too_few.empty()) return;
  problems.push_back({values.line("flow", "cells"), "[flow] cells = " + format_toml_integer_vector(cells),
                      "the gas grid needs at least 2 cells along x and along y (one along z, the pseudo-2D slab, is "
                      "allowed); " +
                          too_few + (too_few.size() > 1 ? " have 1" : " has 1")});
}

// The eruption thresholds that bound one another: each pair (lower, upper) must be in order, or a band
// or a class would be empty; a named tracer must be one of the [[tracer]] entries.
void check_eruption_thresholds(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const diagnostics::EruptionSettings& eruptions = config.eruptions.settings;
  const std::initializer_list<std::tuple<const char*, double, const char*, double>> pairs =
      {{"pocket_aspect_min", eruptions.pocket_aspect_min, "pocket_aspect_max", eruptions.pocket_aspect_max},
       {"central_band", eruptions.central_band, "side_band_inner", eruptions.side_band_inner},
       {"side_band_inner", eruptions.side_band_inner, "side_band_outer", eruptions.side_band_outer},
       {"pocket_centroid", eruptions.pocket_centroid, "central_centroid", eruptions.central_centroid},
       {"central_centroid", eruptions.central_centroid, "lateral_centroid", eruptions.lateral_centroid}};
  for (const auto& [lower, lower_value, upper, upper_value] : pairs) {
    if (lower_value <= upper_value) continue;
    problems.push_back({first_line(values, {std::string("eruptions.") + lower, std::string("eruptions.") + upper}),
                        std::string("[eruptions] ") + lower + " = " + format_toml_real(lower_value),
                        std::string("must not exceed eruptions.") + upper + " = " + format_shortest(upper_value)});
  }
  if (config.eruptions.on_the_fly) {
    std::string missing;
    if (config.run.model != Model::cfd_dem) missing = "run.model = \"cfd-dem\"";
    else if (!(config.output.gas_frame_interval > 0.0))
      missing = "output.gas_frame_interval > 0 (the frames it analyses)";
    else if (config.tracers.empty()) missing = "a [[tracer]] (the gas whose release it classifies)";
    if (!missing.empty())
      problems.push_back({values.line("eruptions", "on_the_fly"), "[eruptions] on_the_fly = true", "needs " + missing});
  }
  if (config.eruptions.stop_after > 0 && !config.eruptions.on_the_fly)
    problems.push_back({values.line("eruptions", "stop_after"),
                        "[eruptions] stop_after = " + std::to_string(config.eruptions.stop_after),
                        "needs eruptions.on_the_fly = true (the analysis that counts the eruptions)"});
  const std::string& tracer = config.eruptions.tracer;
  if (tracer.empty() || std::any_of(config.tracers.begin(), config.tracers.end(),
                                    [&](const TracerConfig& entry) { return entry.name == tracer; }))
    return;
  problems.push_back({values.line("eruptions", "tracer"), "[eruptions] tracer = \"" + tracer + "\"",
                      "names no [[tracer]] entry of the case"});
}

// "3.2 GiB": a byte count as a reader weighs it.
std::string gibibytes(double bytes) { return significant(bytes / (1024.0 * 1024.0 * 1024.0)) + " GiB"; }

// The case must fit the machine's memory (memory_estimate.hpp); the message names the larger part.
void check_memory(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const double available = physical_memory_bytes();
  const MemoryEstimate estimate = memory_estimate(config);
  if (available <= 0.0 || estimate.total() <= available) return;
  const Index3& cells = config.flow.cells;
  const std::string gas_part = "the gas grid " + whole_number(double(cells[0]) * double(cells[1]) * double(cells[2])) +
                               " cells (flow.cells = " + format_toml_integer_vector(cells) + ", " +
                               std::to_string(config.tracers.size()) + " tracers) about " +
                               gibibytes(estimate.gas_bytes);
  const std::string particle_part = "the particles (particles.count = " + std::to_string(config.particles.count) +
                                    ") about " + gibibytes(estimate.particle_bytes);
  const bool is_gas = estimate.gas_bytes >= estimate.particle_bytes;
  const int line = is_gas ? first_line(values, {"flow.cells", "particles.count"})
                          : first_line(values, {"particles.count", "flow.cells"});
  const std::string subject = is_gas ? "[flow] cells = " + format_toml_integer_vector(cells)
                                     : "[particles] count = " + std::to_string(config.particles.count);
  problems.push_back({line, subject,
                      "the run would need about " + gibibytes(estimate.total()) + " of memory (" +
                          (config.run.model == Model::cfd_dem ? gas_part + ", " : std::string()) + particle_part +
                          "), more than this machine's " + gibibytes(available)});
}

// The run writes its files into output.directory: a name is needed (--out overrides it, `run` only).
void check_output_directory(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const std::string& directory = config.output.directory;
  if (directory.find_first_not_of(" \t") != std::string::npos) return;
  problems.push_back({values.line("output", "directory"), "[output] directory = " + quote_toml_string(directory),
                      "must name the folder the run writes its files into"});
}

}  // namespace

void check_cross_fields(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  // The sizes the later rules use need valid species.
  const std::size_t n_before = problems.size();
  check_particle_entries(config, values, problems);
  if (problems.size() == n_before) {
    check_time_step(config, values, problems);
    check_overlap_limit(config, values, problems);
    // A saved bed, a particle file or entries bring their own positions and count; the fill rules do
    // not apply to them.
    if (fills_box(config.particles) && check_fill_box(config, values, problems)) {
      check_fill_capacity(config, values, problems);
    }
    check_skin(config, values, problems);
  }
  // The gas grid and step mean nothing to a DEM case, which leaves [flow] at its defaults or ignores it.
  if (config.run.model == Model::cfd_dem) {
    check_flow_time_step(config, values, problems);
    check_flow_cells(config, values, problems);
  }
  check_memory(config, values, problems);
  check_output_directory(config, values, problems);
  check_boundary_entries(config, values, problems);
  check_tracer_entries(config, values, problems);
  check_probe_entries(config, values, problems);
  check_eruption_thresholds(config, values, problems);
}

}  // namespace freeboard::casefile
