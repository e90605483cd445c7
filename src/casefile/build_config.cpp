// Typed CaseConfig from resolved values (see build_config.hpp).
#include "casefile/build_config.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "casefile/default_boundaries.hpp"

namespace freeboard::casefile {

namespace {

// The real keys `names` of an entry into the members `fields` of its struct, pairwise.
template <typename Entry, std::size_t n>
void read_reals(const ResolvedValues& entry, const std::string& section, const std::array<const char*, n>& names,
                const std::array<double Entry::*, n>& fields, Entry& target) {
  for (std::size_t i = 0; i < n; ++i) target.*fields[i] = entry.real(section, names[i]);
}

// The corners `from` and `to` of a patch on a side (an inflow segment, a tracer injection).
template <typename Entry>
void read_corners(const ResolvedValues& entry, const std::string& section, Entry& target) {
  target.from = entry.vector(section, "from");
  target.to = entry.vector(section, "to");
}

flow::InflowSegment build_segment(const ResolvedValues& entry) {
  using flow::InflowSegment;
  const std::string section = "boundary.segment";
  InflowSegment segment;
  read_corners(entry, section, segment);
  read_reals<InflowSegment, 3>(entry, section, {"superficial_velocity", "start_time", "ramp_time"},
                               {&InflowSegment::superficial_velocity, &InflowSegment::start_time, &InflowSegment::ramp_time},
                               segment);
  return segment;
}

scalar::TracerInjection build_injection(const ResolvedValues& entry) {
  using scalar::TracerInjection;
  const std::string section = "tracer.injection";
  const BoundaryPlace place = boundary_place(entry.text(section, "side"));
  TracerInjection injection;
  injection.axis = place.axis;
  injection.is_high_side = place.side == flow::Side::high;
  read_corners(entry, section, injection);
  read_reals<TracerInjection, 3>(entry, section, {"mass_fraction", "start_time", "stop_time"},
                                 {&TracerInjection::mass_fraction, &TracerInjection::start_time, &TracerInjection::stop_time},
                                 injection);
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
  boundary.kind = enum_from_name<flow::BoundaryKind>(entry.text(section, "kind"));
  if (boundary.kind == flow::BoundaryKind::wall) {
    boundary.slip = enum_from_name<flow::WallSlip>(entry.text(section, "slip"));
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
  return config;
}

}  // namespace freeboard::casefile
