// The patch-on-side rule: see side_patch_checks.hpp.
#include "casefile/side_patch_checks.hpp"

#include "casefile/build_config.hpp"
#include "casefile/face_coverage.hpp"
#include "casefile/toml_text.hpp"

namespace freeboard::casefile {

bool check_patch_on_side(const ResolvedValues& patch, const std::string& section, const std::string& side,
                         const Vec3& domain_size, const std::string& what, Problems& problems) {
  const Axis normal = boundary_place(side).axis;
  const Vec3 from = patch.vector(section, "from");
  const Vec3 to = patch.vector(section, "to");
  std::string outside;
  std::string reversed;
  for (const Axis axis : all_axes) {
    if (axis == normal) continue;
    const int a = index(axis);
    const std::string span = std::string(freeboard::name(axis)) + " from " + format_shortest(from[a]) + " to " +
                             format_shortest(to[a]) + " m";
    if (!(from[a] >= 0.0 && to[a] <= domain_size[a])) {
      outside += (outside.empty() ? "" : "; ") + span + " is not inside [0, " + format_shortest(domain_size[a]) + "] m";
    }
    if (!(from[a] < to[a])) reversed += (reversed.empty() ? "" : "; ") + span;
  }
  const std::string subject = patch.label + " from = " + format_toml_vector(from) + ", to = " + format_toml_vector(to);
  const int line = patch.line(section, "from") > 0 ? patch.line(section, "from") : patch.header_line;
  if (!outside.empty()) {
    problems.push_back({line, subject,
                        "the " + what + " must lie on the " + side + " side of the domain: " + outside +
                            " (domain.size = " + format_toml_vector(domain_size) + ")"});
  }
  if (!reversed.empty()) {
    problems.push_back(
        {line, subject, "from must be below to along the axes tangential to the " + side + " side: " + reversed});
  }
  return outside.empty() && reversed.empty();
}

void check_patch_covers_faces(const ResolvedValues& patch, const std::string& section, const std::string& side,
                              const StaggeredGrid& grid, const std::string& cells_text, const std::string& what,
                              Problems& problems) {
  const Vec3 from = patch.vector(section, "from");
  const Vec3 to = patch.vector(section, "to");
  const PatchCoverage coverage = patch_coverage(grid, boundary_place(side).axis, from, to);
  if (coverage.covers_a_face()) return;
  std::string empty;
  for (const AxisCoverage& along : coverage.along)
    if (along.n_faces == 0) empty += (empty.empty() ? "" : "; ") + coverage_text(along);
  const int line = patch.line(section, "from") > 0 ? patch.line(section, "from") : patch.header_line;
  problems.push_back({line, patch.label + " from = " + format_toml_vector(from) + ", to = " + format_toml_vector(to),
                      "the " + what + " covers no gas face of the " + side +
                          " side and would act on nothing: a face takes part when its centre lies in [from, to), "
                          "and " +
                          empty + " (" + cells_text + "); widen it or move it to hold a face centre"});
}

}  // namespace freeboard::casefile
