// Rules on the [[tracer]] entries (see tracer_checks.hpp).
#include "casefile/tracer_checks.hpp"

#include <map>
#include <string>

#include "casefile/build_config.hpp"
#include "casefile/case_notes.hpp"
#include "casefile/side_patch_checks.hpp"
#include "casefile/toml_text.hpp"

namespace freeboard::casefile {

namespace {

const std::string tracer_section = "tracer";
const std::string injection_section = "tracer.injection";

void check_injection(const CaseConfig& config, const ResolvedValues& injection, Problems& problems) {
  const std::string& side = injection.text(injection_section, "side");
  const BoundaryPlace place = boundary_place(side);
  const flow::BoundaryKind kind = config.boundaries.at(place.axis, place.side).kind;
  if (kind != flow::BoundaryKind::inflow) {
    const int line = injection.line(injection_section, "side") > 0 ? injection.line(injection_section, "side")
                                                                   : injection.header_line;
    problems.push_back(
        {line, injection.label + " side = " + quote_toml_string(side),
         "a tracer enters with the gas, through an inflow side, but " + side + " is a " + std::string(name(kind))});
  }
  if (check_patch_on_side(injection, injection_section, side, config.domain.size, "injection", problems) &&
      config.run.model == Model::cfd_dem)
    check_patch_covers_faces(injection, injection_section, side,
                             StaggeredGrid::box(config.flow.cells, config.domain.size), gas_grid_text(config),
                             "injection", problems);
  const double start = injection.real(injection_section, "start_time");
  const double stop = injection.real(injection_section, "stop_time");
  if (!(stop > start)) {
    problems.push_back({injection.line(injection_section, "stop_time") > 0
                            ? injection.line(injection_section, "stop_time")
                            : injection.header_line,
                        injection.label + " stop_time = " + format_shortest(stop),
                        "the injection must stop after it starts (start_time = " + format_shortest(start) + ")"});
  }
}

}  // namespace

bool is_identifier(const std::string& text) {
  if (text.empty() || !(text[0] >= 'a' && text[0] <= 'z')) return false;
  for (const char character : text)
    if (!((character >= 'a' && character <= 'z') || (character >= '0' && character <= '9') || character == '_'))
      return false;
  return true;
}

void check_tracer_entries(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  std::map<std::string, const ResolvedValues*> by_name;
  for (const ResolvedValues* tracer : values.entries_of(tracer_section)) {
    const std::string& tracer_name = tracer->text(tracer_section, "name");
    const int line = tracer->line(tracer_section, "name");
    const std::string subject = tracer->label + " name = " + quote_toml_string(tracer_name);
    if (config.run.model != Model::cfd_dem) {
      problems.push_back({tracer->header_line, tracer->label,
                          "tracers are carried by the gas: they need run.model = \"cfd-dem\", not \"" +
                              std::string(name(config.run.model)) + "\""});
    }
    if (!is_identifier(tracer_name)) {
      problems.push_back(
          {line, subject, "a tracer name is lower-case letters, digits and underscores, starting with a letter"});
    }
    const auto [earlier, is_new] = by_name.emplace(tracer_name, tracer);
    if (!is_new) {
      problems.push_back({line, subject,
                          "each tracer name at most once, and " + earlier->second->label + " (line " +
                              std::to_string(earlier->second->line(tracer_section, "name")) + ") already has it"});
    }
    for (const ResolvedValues* injection : tracer->entries_of(injection_section))
      check_injection(config, *injection, problems);
  }
}

}  // namespace freeboard::casefile
