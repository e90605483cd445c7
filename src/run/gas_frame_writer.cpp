#include "run/gas_frame_writer.hpp"

#include <vector>

#include "diagnostics/particle_cell_velocity.hpp"
#include "io/atomic_file.hpp"
#include "io/gas_fields.hpp"
#include "io/particle_snapshot.hpp"
#include "io/tracer_fields.hpp"

namespace freeboard::run {

namespace {

double gas_frame_interval(const RunContext& context) {
  return context.simulation->has_gas() ? context.config.output.gas_frame_interval : 0.0;
}

void write_gas_frame(const RunContext& context, const std::filesystem::path& path) {
  const Simulation& simulation = *context.simulation;
  io::write_hdf5_atomically(path, [&](const io::File& file) {
    io::write_run_provenance(file, context.provenance);
    const StaggeredGrid& grid = simulation.gas().grid();
    io::write_gas_fields(file, grid, simulation.gas().state());
    io::write_particle_velocity(file, grid, diagnostics::cell_particle_velocity(grid, simulation.dem().particles()));
    if (simulation.has_tracers()) io::write_tracer_fields(file, simulation.tracers());
  });
}

}  // namespace

void start_eruption_monitor(RunContext& context) {
  const casefile::CaseConfig& config = context.config;
  if (config.eruptions.on_the_fly && gas_frame_interval(context) > 0.0)
    context.eruptions =
        std::make_unique<analyse::EruptionMonitor>(config.eruptions.settings, config.particles.diameter,
                                                   analyse::eruption_tracer(config, "", "run", context.out));
}

OutputWriter gas_frame_writer(RunContext& context, io::XdmfSeries& index) {
  OutputWriter writer;
  writer.name = "gas_frames";
  writer.cadence = {Cadence::Kind::next_multiple, gas_frame_interval(context), nullptr, 0, 0.0};
  writer.writes_at_start = true;
  std::int64_t* count = &context.loop.counters["gas_frames"];
  writer.write = [&context, &index, count](const LoopStepReport&) {
    const auto path = context.out / io::gas_frame_file_name((*count)++);
    write_gas_frame(context, path);
    index.add_snapshot(path);
    if (context.eruptions) context.eruptions->add_frame(path);
  };
  writer.resume = [&context, &index, count] {
    index.rebuild_from_numbered(context.out, *count, io::gas_frame_file_name);
    if (!context.eruptions) return;
    const auto first = context.loop.counters.find("first_gas_frame");
    for (std::int64_t k = first == context.loop.counters.end() ? 0 : first->second; k < *count; ++k)
      context.eruptions->add_frame(context.out / io::gas_frame_file_name(k));
  };
  return writer;
}

}  // namespace freeboard::run
