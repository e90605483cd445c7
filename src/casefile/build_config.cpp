// Typed CaseConfig from resolved values (see build_config.hpp).
#include "casefile/build_config.hpp"

#include <algorithm>
#include <stdexcept>

namespace freeboard::casefile {

namespace {

template <typename Enum, std::size_t n>
Enum enum_from_name(const std::array<std::string_view, n>& names, const std::string& text) {
  const auto found = std::find(names.begin(), names.end(), text);
  if (found == names.end()) throw std::logic_error("build_config: '" + text + "' is not a declared choice");
  return static_cast<Enum>(found - names.begin());
}

}  // namespace

CaseConfig build_config(const ResolvedValues& values) {
  CaseConfig config;

  config.run.end_time = values.real("run", "end_time");
  config.run.time_step = values.real("run", "time_step");
  config.run.integrator = enum_from_name<Integrator>(integrator_names, values.text("run", "integrator"));
  config.run.force_time_step = values.boolean("run", "force_time_step");
  config.run.seed = values.integer("run", "seed");

  config.domain.size = values.vector("domain", "size");
  config.domain.gravity = values.vector("domain", "gravity");
  config.domain.lid = values.boolean("domain", "lid");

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
  config.output.directory = values.text("output", "directory");
  return config;
}

}  // namespace freeboard::casefile
