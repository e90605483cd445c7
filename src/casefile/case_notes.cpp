// Notes on a valid case (see case_notes.hpp).
#include "casefile/case_notes.hpp"

#include <cstdio>

#include "casefile/face_coverage.hpp"
#include "casefile/toml_text.hpp"

namespace freeboard::casefile {

namespace {

std::string area_text(double square_metres) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g m^2", square_metres);
  return buffer;
}

// The note of one patch, or nothing when its faces span exactly its width.
void add_rounding_note(const StaggeredGrid& grid, Axis normal, const Vec3& from, const Vec3& to,
                       const std::string& patch, const std::string& area_name, std::vector<std::string>& notes) {
  const PatchCoverage coverage = patch_coverage(grid, normal, from, to);
  if (!coverage.covers_a_face() || !coverage.is_rounded()) return;
  const double asked = coverage.along[0].width * coverage.along[1].width;
  notes.push_back(patch + " (from = " + format_toml_vector(from) + ", to = " + format_toml_vector(to) +
                  ") acts on whole gas faces: " + coverage_text(coverage.along[0]) + ", " +
                  coverage_text(coverage.along[1]) + "; effective " + area_name + " " +
                  area_text(coverage.effective_area()) + " instead of " + area_text(asked));
}

}  // namespace

std::string gas_grid_text(const CaseConfig& config) {
  return "flow.cells = " + format_toml_integer_vector(config.flow.cells) +
         " on domain.size = " + format_toml_vector(config.domain.size) + " m";
}

std::vector<std::string> case_notes(const CaseConfig& config) {
  std::vector<std::string> notes;
  if (config.run.model != Model::cfd_dem) return notes;
  const StaggeredGrid grid = StaggeredGrid::box(config.flow.cells, config.domain.size);
  for (const Axis axis : all_axes)
    for (const flow::Side side : {flow::Side::low, flow::Side::high}) {
      const flow::BoundaryCondition& condition = config.boundaries.at(axis, side);
      if (condition.kind != flow::BoundaryKind::inflow) continue;
      for (std::size_t k = 0; k < condition.segments.size(); ++k) {
        const flow::InflowSegment& segment = condition.segments[k];
        add_rounding_note(grid, axis, segment.from, segment.to,
                          "the " + std::string(side_name(axis, side)) + " inflow's [[boundary.segment]] " +
                              std::to_string(k + 1),
                          "inflow area", notes);
      }
    }
  for (const TracerConfig& tracer : config.tracers)
    for (std::size_t k = 0; k < tracer.injections.size(); ++k) {
      const scalar::TracerInjection& injection = tracer.injections[k];
      add_rounding_note(grid, injection.axis, injection.from, injection.to,
                        "tracer \"" + tracer.name + "\"'s [[tracer.injection]] " + std::to_string(k + 1),
                        "injection area", notes);
    }
  return notes;
}

}  // namespace freeboard::casefile
