// Typed CaseConfig from resolved values (see build_config.hpp).
#include "casefile/build_config.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "casefile/default_boundaries.hpp"

namespace freeboard::casefile {

namespace {

// The real keys of a patch entry and the members of its struct that they fill.
template <typename Entry>
using RealKey = std::pair<const char*, double Entry::*>;

constexpr std::array<RealKey<flow::InflowSegment>, 3> segment_reals = {
    {{"superficial_velocity", &flow::InflowSegment::superficial_velocity},
     {"start_time", &flow::InflowSegment::start_time},
     {"ramp_time", &flow::InflowSegment::ramp_time}}};
constexpr std::array<RealKey<scalar::TracerInjection>, 3> injection_reals = {
    {{"mass_fraction", &scalar::TracerInjection::mass_fraction},
     {"start_time", &scalar::TracerInjection::start_time},
     {"stop_time", &scalar::TracerInjection::stop_time}}};

// A patch on a side (an inflow segment, a tracer injection): its corners `from` and `to`, and its real keys.
template <typename Entry, std::size_t n>
void read_patch(const ResolvedValues& entry, const std::string& section, const std::array<RealKey<Entry>, n>& reals,
                Entry& target) {
  target.from = entry.vector(section, "from");
  target.to = entry.vector(section, "to");
  for (const auto& [name, member] : reals) target.*member = entry.real(section, name);
}

flow::InflowSegment build_segment(const ResolvedValues& entry) {
  flow::InflowSegment segment;
  read_patch(entry, "boundary.segment", segment_reals, segment);
  return segment;
}

scalar::TracerInjection build_injection(const ResolvedValues& entry) {
  const BoundaryPlace place = boundary_place(entry.text("tracer.injection", "side"));
  scalar::TracerInjection injection;
  injection.axis = place.axis;
  injection.is_high_side = place.side == flow::Side::high;
  read_patch(entry, "tracer.injection", injection_reals, injection);
  return injection;
}

TracerConfig build_tracer(const ResolvedValues& entry) {
  TracerConfig tracer;
  tracer.name = entry.text("tracer", "name");
  tracer.diffusivity = entry.real("tracer", "diffusivity");
  tracer.initial_mass_fraction = entry.real("tracer", "initial_mass_fraction");
  for (const ResolvedValues* injection : entry.entries_of("tracer.injection"))
    tracer.injections.push_back(build_injection(*injection));
  return tracer;
}

// The keys an entry holds depend on its kind; the others are unresolved there and keep the member
// defaults of flow::BoundaryCondition.
flow::BoundaryCondition build_boundary(const ResolvedValues& entry) {
  const std::string section = "boundary";
  flow::BoundaryCondition boundary;
  boundary.kind = enum_from_name<flow::BoundaryKind>(entry.text(section, "kind"));
  if (boundary.kind == flow::BoundaryKind::wall) {
    boundary.slip = enum_from_name<flow::WallSlip>(entry.text(section, "slip"));
    boundary.wall_velocity = entry.vector(section, "wall_velocity");
  }
  if (boundary.kind == flow::BoundaryKind::outlet) boundary.pressure = entry.real(section, "pressure");
  for (const ResolvedValues* segment : entry.entries_of("boundary.segment"))
    boundary.segments.push_back(build_segment(*segment));
  return boundary;
}

// A species' own contact value: set where the entry gives one that differs from the [contact] one
// (an equal value is the [contact] value, and leaves the single-law force loop in use).
std::optional<double> own_contact_value(const ResolvedValues& entry, const ResolvedValues& document,
                                        std::string_view name) {
  const double value = entry.real("species", name), shared = document.real("contact", name);
  if (entry.line("species", name) == 0 || value == shared) return std::nullopt;
  return value;
}

// The keys of a species that its distribution does not use are unresolved and keep the member defaults.
dem::Species build_species(const ResolvedValues& entry, const ResolvedValues& document) {
  const std::string section = "species";
  dem::Species species;
  species.distribution = enum_from_name<dem::SizeDistribution>(entry.text(section, "distribution"));
  if (species.distribution == dem::SizeDistribution::table) {
    species.diameters = entry.real_list(section, "diameters");
    species.fractions = entry.real_list(section, "fractions");
    species.fraction_basis = enum_from_name<dem::FractionBasis>(entry.text(section, "fraction_basis"));
  } else {
    species.diameter = entry.real(section, "diameter");
  }
  if (species.distribution == dem::SizeDistribution::normal ||
      species.distribution == dem::SizeDistribution::log_normal) {
    species.standard_deviation = entry.real(section, "standard_deviation");
    species.minimum_diameter = entry.real(section, "minimum_diameter");
    species.maximum_diameter = entry.real(section, "maximum_diameter");
  }
  species.density = entry.real(section, "density");
  species.count = entry.integer(section, "count");
  species.mass_fraction = entry.real(section, "mass_fraction");
  species.frozen = entry.boolean(section, "frozen");
  species.contact.restitution = own_contact_value(entry, document, "restitution");
  species.contact.friction = own_contact_value(entry, document, "friction");
  species.contact.wall_restitution = own_contact_value(entry, document, "wall_restitution");
  species.contact.wall_friction = own_contact_value(entry, document, "wall_friction");
  species.contact.normal_stiffness = own_contact_value(entry, document, "normal_stiffness");
  species.contact.tangential_stiffness = own_contact_value(entry, document, "tangential_stiffness");
  species.contact.young_modulus = own_contact_value(entry, document, "young_modulus");
  species.contact.poisson_ratio = own_contact_value(entry, document, "poisson_ratio");
  return species;
}

dem::ListedParticle build_listed_particle(const ResolvedValues& entry) {
  const std::string section = "particle";
  dem::ListedParticle particle;
  particle.position = entry.vector(section, "position");
  particle.velocity = entry.vector(section, "velocity");
  particle.angular_velocity = entry.vector(section, "angular_velocity");
  particle.diameter = entry.real(section, "diameter");
  particle.density = entry.real(section, "density");
  particle.species = static_cast<std::uint16_t>(entry.integer(section, "species"));
  particle.frozen = entry.boolean(section, "frozen");
  return particle;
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
  // 1. Every key of the plain sections into its member (case_schema.cpp binds them).
  for (const ResolvedKey& key : values.keys) {
    if (key.declaration->member.store) key.declaration->member.store(config, key.value);
  }

  // 2. Entries replace the default condition of their side; a side given twice is reported by
  // boundary_checks.cpp, and here the later entry wins.
  config.boundaries = default_boundaries(config.domain.size);
  for (const ResolvedValues* entry : values.entries_of("boundary")) {
    const BoundaryPlace place = boundary_place(entry->text("boundary", "side"));
    config.boundaries.at(place.axis, place.side) = build_boundary(*entry);
  }

  // 3. The tracers, in file order.
  for (const ResolvedValues* entry : values.entries_of("tracer")) config.tracers.push_back(build_tracer(*entry));

  // 4. The probes, in file order.
  for (const ResolvedValues* entry : values.entries_of("particle_probe"))
    config.probes.particle_ids.push_back(entry->integer("particle_probe", "id"));
  for (const ResolvedValues* entry : values.entries_of("point_probe"))
    config.probes.points.push_back({entry->text("point_probe", "name"), entry->vector("point_probe", "position")});
  // 5. The species and the particles stated one by one, in file order.
  for (const ResolvedValues* entry : values.entries_of("species"))
    config.particles.species.push_back(build_species(*entry, values));
  for (const ResolvedValues* entry : values.entries_of("particle"))
    config.particles.list.push_back(build_listed_particle(*entry));
  return config;
}

}  // namespace freeboard::casefile
