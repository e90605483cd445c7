// Rules on the probes (see probe_checks.hpp).
#include "casefile/probe_checks.hpp"

#include <map>
#include <string>

#include "casefile/toml_text.hpp"
#include "casefile/tracer_checks.hpp"

namespace freeboard::casefile {

namespace {

const std::string particle_section = "particle_probe";
const std::string point_section = "point_probe";

int line_of(const ResolvedValues& entry, const std::string& section, const char* key) {
  const int line = entry.line(section, key);
  return line > 0 ? line : entry.header_line;
}

void check_particle_probes(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  std::map<std::int64_t, const ResolvedValues*> by_id;
  for (const ResolvedValues* probe : values.entries_of(particle_section)) {
    const std::int64_t id = probe->integer(particle_section, "id");
    const int line = line_of(*probe, particle_section, "id");
    const std::string subject = probe->label + " id = " + std::to_string(id);
    if (config.particles.initial_bed.empty() && id >= config.particles.count) {
      problems.push_back({line, subject,
                          "no particle has this id: the fill numbers its particles 0 to particles.count - 1 = " +
                              std::to_string(config.particles.count - 1)});
    }
    const auto [earlier, is_new] = by_id.emplace(id, probe);
    if (!is_new)
      problems.push_back(
          {line, subject, "each particle at most once, and " + earlier->second->label + " already has it"});
  }
}

void check_point_position(const CaseConfig& config, const ResolvedValues& probe, Problems& problems) {
  const Vec3 position = probe.vector(point_section, "position");
  const Vec3& size = config.domain.size;
  std::string outside;
  for (const Axis axis : all_axes) {
    const double x = position[index(axis)];
    if (x >= 0.0 && x <= size[index(axis)]) continue;
    outside += std::string(outside.empty() ? "" : ", ") + freeboard::name(axis) + " = " + format_shortest(x) +
               " m not in [0, " + format_shortest(size[index(axis)]) + "]";
  }
  if (outside.empty()) return;
  problems.push_back(
      {line_of(probe, point_section, "position"), probe.label + " position = " + format_toml_vector(position),
       "the point must lie inside the domain [0, domain.size = " + format_toml_vector(size) + "]: " + outside});
}

void check_point_probes(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  std::map<std::string, const ResolvedValues*> by_name;
  for (const ResolvedValues* probe : values.entries_of(point_section)) {
    const std::string& probe_name = probe->text(point_section, "name");
    const int line = line_of(*probe, point_section, "name");
    const std::string subject = probe->label + " name = " + quote_toml_string(probe_name);
    if (config.run.model != Model::cfd_dem) {
      problems.push_back({probe->header_line, probe->label,
                          "a point probe reads the gas: it needs run.model = \"cfd-dem\", not \"" +
                              std::string(name(config.run.model)) + "\""});
    }
    if (!is_identifier(probe_name)) {
      problems.push_back(
          {line, subject, "a probe name is lower-case letters, digits and underscores, starting with a letter"});
    }
    const auto [earlier, is_new] = by_name.emplace(probe_name, probe);
    if (!is_new)
      problems.push_back(
          {line, subject, "each probe name at most once, and " + earlier->second->label + " already has it"});
    check_point_position(config, *probe, problems);
  }
}

}  // namespace

void check_probe_entries(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  check_particle_probes(config, values, problems);
  check_point_probes(config, values, problems);
}

}  // namespace freeboard::casefile
