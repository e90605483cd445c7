// A BoundarySet as [[boundary]] entries (see boundary_entries.hpp).
#include "casefile/boundary_entries.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "casefile/case_config.hpp"

namespace freeboard::casefile {

namespace {

// An entry of `section` with every declared key unresolved, to be set by name.
ResolvedValues empty_entry(const std::string& section, std::string label, const std::vector<KeyDeclaration>& keys) {
  ResolvedValues entry;
  entry.section = section;
  entry.label = std::move(label);
  for (const KeyDeclaration& key : keys) {
    if (key.section == section) entry.keys.push_back({&key, std::monostate{}, 0});
  }
  return entry;
}

void set(ResolvedValues& entry, const std::string& name, Value value) {
  for (ResolvedKey& key : entry.keys) {
    if (key.declaration->name == name) {
      key.value = std::move(value);
      return;
    }
  }
  throw std::logic_error("boundary_entries: no declared key [[" + entry.section + "]] " + name);
}

// Clears the keys whose applies_when excludes the entry's kind, so that only the kind's keys are written.
void drop_keys_of_other_kinds(ResolvedValues& entry) {
  for (ResolvedKey& key : entry.keys) {
    const auto& condition = key.declaration->applies_when;
    if (!condition) continue;
    const std::string& value = entry.text(entry.section, condition->key);
    if (std::find(condition->choices.begin(), condition->choices.end(), value) == condition->choices.end()) {
      key.value = std::monostate{};
    }
  }
}

}  // namespace

std::vector<ResolvedValues> boundary_entries(const flow::BoundarySet& boundaries,
                                             const std::vector<KeyDeclaration>& keys) {
  std::vector<ResolvedValues> entries;
  for (const Axis axis : all_axes) {
    for (const flow::Side side : {flow::Side::low, flow::Side::high}) {
      const flow::BoundaryCondition& boundary = boundaries.at(axis, side);
      ResolvedValues entry = empty_entry("boundary", "[[boundary]] " + std::to_string(entries.size() + 1), keys);
      set(entry, "side", std::string(side_name(axis, side)));
      set(entry, "kind", std::string(name(boundary.kind)));
      set(entry, "slip", std::string(name(boundary.slip)));
      set(entry, "wall_velocity", boundary.wall_velocity);
      set(entry, "pressure", boundary.pressure);
      drop_keys_of_other_kinds(entry);
      // Only an inflow may hold [[boundary.segment]] entries; elsewhere segments have no effect.
      if (boundary.kind != flow::BoundaryKind::inflow) {
        entries.push_back(std::move(entry));
        continue;
      }
      for (const flow::InflowSegment& segment : boundary.segments) {
        ResolvedValues segment_entry =
            empty_entry("boundary.segment",
                        entry.label + " [[boundary.segment]] " + std::to_string(entry.entries.size() + 1), keys);
        set(segment_entry, "from", segment.from);
        set(segment_entry, "to", segment.to);
        set(segment_entry, "superficial_velocity", segment.superficial_velocity);
        set(segment_entry, "start_time", segment.start_time);
        set(segment_entry, "ramp_time", segment.ramp_time);
        entry.entries.push_back(std::move(segment_entry));
      }
      entries.push_back(std::move(entry));
    }
  }
  return entries;
}

}  // namespace freeboard::casefile
