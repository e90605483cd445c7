// Rules on the [[boundary]] entries (see boundary_checks.hpp).
#include "casefile/boundary_checks.hpp"

#include <array>
#include <string>

#include "casefile/build_config.hpp"
#include "casefile/case_notes.hpp"
#include "casefile/side_patch_checks.hpp"
#include "casefile/toml_text.hpp"

namespace freeboard::casefile {

namespace {

const std::string boundary = "boundary";
const std::string segment_section = "boundary.segment";

std::string side_text(const ResolvedValues& entry) { return entry.text(boundary, "side"); }

std::string kind_subject(const ResolvedValues& entry) {
  return entry.label + " kind = " + quote_toml_string(entry.text(boundary, "kind"));
}

// "a wall (the default set)" or "an outlet ([[boundary]] 4)": what a side is and where that comes from.
std::string described_side(const CaseConfig& config, const ResolvedValues* entry, Axis axis, flow::Side side) {
  const flow::BoundaryKind kind = config.boundaries.at(axis, side).kind;
  const std::string article = kind == flow::BoundaryKind::inflow || kind == flow::BoundaryKind::outlet ? "an " : "a ";
  return article + std::string(name(kind)) + " (" + (entry != nullptr ? entry->label : "the default set") + ")";
}

// The entry of each side, 2 * axis + side; the last one where a side is given twice, as in build_config.
std::array<const ResolvedValues*, 6> entries_by_side(const ResolvedValues& values, Problems& problems) {
  std::array<const ResolvedValues*, 6> by_side{};
  for (const ResolvedValues* entry : values.entries_of(boundary)) {
    const BoundaryPlace place = boundary_place(side_text(*entry));
    const ResolvedValues*& earlier = by_side[2 * index(place.axis) + static_cast<int>(place.side)];
    if (earlier != nullptr) {
      problems.push_back({entry->line(boundary, "side"),
                          entry->label + " side = " + quote_toml_string(side_text(*entry)),
                          "each side at most once, and " + earlier->label + " (line " +
                              std::to_string(earlier->line(boundary, "side")) + ") already sets it"});
    }
    earlier = entry;
  }
  return by_side;
}

void check_periodic_pairs(const CaseConfig& config, const std::array<const ResolvedValues*, 6>& by_side,
                          Problems& problems) {
  for (const Axis axis : all_axes) {
    const bool is_low_periodic = config.boundaries.at(axis, flow::Side::low).kind == flow::BoundaryKind::periodic;
    const bool is_high_periodic = config.boundaries.at(axis, flow::Side::high).kind == flow::BoundaryKind::periodic;
    if (is_low_periodic == is_high_periodic) continue;
    const flow::Side periodic = is_low_periodic ? flow::Side::low : flow::Side::high;
    const flow::Side other = is_low_periodic ? flow::Side::high : flow::Side::low;
    // The default set has no periodic side, so the periodic one is always written.
    const ResolvedValues& entry = *by_side[2 * index(axis) + static_cast<int>(periodic)];
    const ResolvedValues* other_entry = by_side[2 * index(axis) + static_cast<int>(other)];
    problems.push_back({entry.line(boundary, "kind"), kind_subject(entry),
                        "periodic sides come in pairs, but the opposite side " + std::string(side_name(axis, other)) +
                            " is " + described_side(config, other_entry, axis, other)});
  }
}

void check_segments(const CaseConfig& config, const ResolvedValues& entry, Problems& problems) {
  const std::vector<const ResolvedValues*> segments = entry.entries_of(segment_section);
  if (segments.empty()) {
    problems.push_back({entry.line(boundary, "kind"), kind_subject(entry),
                        "an inflow needs at least one [[boundary.segment]]; without one the side is closed"});
    return;
  }
  const StaggeredGrid grid = StaggeredGrid::box(config.flow.cells, config.domain.size);
  for (const ResolvedValues* segment : segments) {
    const bool is_on_side =
        check_patch_on_side(*segment, segment_section, side_text(entry), config.domain.size, "segment", problems);
    if (is_on_side && config.run.model == Model::cfd_dem)
      check_patch_covers_faces(*segment, segment_section, side_text(entry), grid, gas_grid_text(config), "segment",
                               problems);
  }
}

void check_wall_velocity(const ResolvedValues& entry, Problems& problems) {
  const Vec3 velocity = entry.vector(boundary, "wall_velocity");
  if (velocity == Vec3{}) return;
  const Axis normal = boundary_place(side_text(entry)).axis;
  const std::string subject = entry.label + " wall_velocity = " + format_toml_vector(velocity);
  const int line = entry.line(boundary, "wall_velocity");
  if (velocity[index(normal)] != 0.0) {
    problems.push_back({line, subject,
                        "a wall moves only along itself: the " + std::string(freeboard::name(normal)) +
                            " component, normal to the " + side_text(entry) + " side, must be 0"});
  }
  if (entry.text(boundary, "slip") == name(flow::WallSlip::free_slip)) {
    problems.push_back({line, subject,
                        "a moving wall must be no-slip; with slip = \"free-slip\" the wall exerts no "
                        "tangential stress and its velocity has no effect"});
  }
}

}  // namespace

void check_boundary_entries(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const std::array<const ResolvedValues*, 6> by_side = entries_by_side(values, problems);
  check_periodic_pairs(config, by_side, problems);
  for (const ResolvedValues* entry : values.entries_of(boundary)) {
    const std::string& kind = entry->text(boundary, "kind");
    if (kind == name(flow::BoundaryKind::inflow)) check_segments(config, *entry, problems);
    if (kind == name(flow::BoundaryKind::wall)) check_wall_velocity(*entry, problems);
  }
}

}  // namespace freeboard::casefile
