#include "run/snapshot_writer.hpp"

#include <functional>
#include <vector>

#include "io/average_fields.hpp"
#include "io/gas_fields.hpp"
#include "io/particle_snapshot.hpp"
#include "io/tracer_fields.hpp"
#include "run/log_writers.hpp"

namespace freeboard::run {

void write_snapshot_file(const RunContext& context, const std::filesystem::path& path) {
  const Simulation& simulation = *context.simulation;
  const dem::DemSolver& dem = simulation.dem();
  std::function<void(const io::File&)> also_write;
  if (simulation.has_gas() || dem.records_force_parts())
    also_write = [&](const io::File& file) {
      if (dem.records_force_parts()) io::write_particle_forces(file, dem.particles(), dem.force_parts());
      if (!simulation.has_gas()) return;
      io::write_gas_fields(file, simulation.gas().grid(), simulation.gas().state());
      if (simulation.has_tracers()) io::write_tracer_fields(file, simulation.tracers());
    };
  io::write_particle_snapshot(path, dem.particles(), dem.time(), dem.step_count(), context.provenance, also_write);
}

namespace {

void write_averages(const RunContext& context) {
  const Simulation& simulation = *context.simulation;
  if (simulation.has_averages() && simulation.averages().has_samples())
    io::write_average_file(context.out / "averages.h5", simulation.averages(), context.provenance);
}

}  // namespace

OutputWriter snapshot_writer(RunContext& context, io::XdmfSeries& index) {
  OutputWriter writer;
  writer.name = "snapshots";
  writer.cadence = {Cadence::Kind::nth_multiple, context.config.output.snapshot_interval,
                    &context.loop.counters["snapshots"], 0, 0.0};
  writer.writes_at_start = true;
  const std::int64_t* count = writer.cadence.count;
  writer.write = [&context, &index, count](const LoopStepReport&) {
    const auto path = context.out / io::particle_snapshot_file_name(*count - 1);
    write_snapshot_file(context, path);
    index.add_snapshot(path);
    if (context.simulation->has_tracers()) append_tracer_budget(context);
    write_averages(context);
    context.logs.flush();
  };
  writer.write_at_end = [&context] {
    write_snapshot_file(context, context.out / "final.h5");
    write_averages(context);
  };
  writer.resume = [&context, &index, count] {
    index.rebuild_from_numbered(context.out, *count, io::particle_snapshot_file_name);
  };
  return writer;
}

}  // namespace freeboard::run
