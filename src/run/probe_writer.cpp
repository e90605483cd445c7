// The probe writer: see probe_writer.hpp.
#include "run/probe_writer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.hpp"
#include "flow/cell_centred_velocity.hpp"

namespace freeboard::run {

namespace {

std::optional<LogResume> log_resume(const RunContext& context) {
  if (!context.options.resume) return std::nullopt;
  return LogResume{context.loop.time, context.simulation->step_length()};
}

void open_point_log(RunContext& context) {
  RunLogs& logs = context.logs;
  logs.point_probe_columns.assign(std::begin(point_probe_columns), std::end(point_probe_columns));
  if (context.simulation->has_tracers())
    for (const std::string& tracer : context.simulation->tracers().names())
      logs.point_probe_column_names.push_back("tracer_" + tracer);
  // The names are complete before their pointers are taken, so that no reallocation moves them.
  for (const std::string& column : logs.point_probe_column_names)
    logs.point_probe_columns.push_back({column.c_str(), io::ColumnKind::exact});
  logs.point_probes = CsvLog(context.out / "probe_points.csv", logs.point_probe_columns, log_resume(context));
}

// The slot of each probed particle, in the order of the case's entries; particles.size() for an id
// no particle has. One pass over the slots with a binary search among the sorted ids.
std::vector<std::size_t> probe_slots(const dem::Particles& particles, const std::vector<std::int64_t>& ids) {
  std::vector<std::pair<std::int64_t, std::size_t>> sorted;  // (id, entry)
  for (std::size_t k = 0; k < ids.size(); ++k) sorted.emplace_back(ids[k], k);
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::size_t> slots(ids.size(), particles.size());
  for (std::size_t slot = 0; slot < particles.size(); ++slot) {
    const std::int64_t id = particles.id[slot];
    const auto found = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(id, std::size_t(0)));
    if (found != sorted.end() && found->first == id) slots[found->second] = slot;
  }
  return slots;
}

void append_particle_rows(RunContext& context) {
  const dem::Particles& particles = context.simulation->dem().particles();
  const std::vector<std::int64_t>& ids = context.config.probes.particle_ids;
  const std::vector<std::size_t> slots = probe_slots(particles, ids);
  const double time = context.simulation->time(), step = double(context.loop_steps());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::size_t i = slots[k];
    const Vec3 &x = particles.position[i], &v = particles.velocity[i], &w = particles.angular_velocity[i];
    const Vec3& f = particles.force[i];
    context.logs.particle_probes.append(
        {time, step, double(ids[k]), x[0], x[1], x[2], v[0], v[1], v[2], w[0], w[1], w[2], f[0], f[1], f[2]});
  }
}

void append_point_rows(RunContext& context) {
  const Simulation& simulation = *context.simulation;
  const StaggeredGrid& grid = simulation.gas().grid();
  const flow::FlowState& gas = simulation.gas().state();
  const double time = simulation.time(), step = double(context.loop_steps());
  std::vector<io::LogValue> row;
  for (const casefile::PointProbeConfig& point : context.config.probes.points) {
    const Index3 cell = probe_cell(grid, point.position);
    const Vec3 velocity = flow::interstitial_velocity_at(gas, cell);
    row = {time, step, std::string_view(point.name), double(cell[0]), double(cell[1]), double(cell[2])};
    row.insert(row.end(), {gas.pressure(cell), velocity[0], velocity[1], velocity[2], gas.void_fraction(cell)});
    if (simulation.has_tracers())
      for (int tracer = 0; tracer < simulation.tracers().n_tracers(); ++tracer)
        row.emplace_back(simulation.tracers().mass_fraction(tracer)(cell));
    context.logs.point_probes.append(row);
  }
}

}  // namespace

void check_particle_probe_ids(const casefile::CaseConfig& config, const dem::Particles& particles) {
  const std::vector<std::int64_t>& ids = config.probes.particle_ids;
  const std::vector<std::size_t> slots = probe_slots(particles, ids);
  for (std::size_t k = 0; k < ids.size(); ++k)
    FREEBOARD_CHECK(slots[k] < particles.size(), CaseError,
                    config.source_path << ": [[particle_probe]] " << k + 1 << " id = " << ids[k]
                                       << ": no particle of the bed has this id (particles.initial_bed = '"
                                       << config.particles.initial_bed << "')");
}

Index3 probe_cell(const StaggeredGrid& grid, const Vec3& position) {
  Index3 cell;
  for (const Axis axis : all_axes) {
    const int a = index(axis);
    const int n = grid.cells_along(axis);
    cell[a] = std::clamp(int(std::floor((position[a] - grid.origin[a]) / grid.spacing[a])), 0, n - 1);
  }
  return cell;
}

OutputWriter probe_writer(RunContext& context) {
  const casefile::ProbesConfig& probes = context.config.probes;
  OutputWriter writer;
  writer.name = "probes";
  writer.cadence.kind = Cadence::Kind::next_multiple;
  if (!probes.has_probes()) return writer;  // interval 0: never due
  writer.cadence.interval = std::max(probes.interval, context.simulation->step_length());
  writer.writes_at_start = true;
  if (!probes.particle_ids.empty())
    context.logs.particle_probes =
        CsvLog(context.out / "probe_particles.csv", particle_probe_columns, log_resume(context));
  // [[point_probe]] entries need the gas (casefile/probe_checks.hpp).
  if (!probes.points.empty()) open_point_log(context);
  writer.write = [&context](const LoopStepReport&) {
    if (context.logs.particle_probes.is_open()) append_particle_rows(context);
    if (context.logs.point_probes.is_open()) append_point_rows(context);
  };
  return writer;
}

}  // namespace freeboard::run
