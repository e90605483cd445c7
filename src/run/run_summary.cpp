#include "run/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace freeboard::run {

void PhaseSeconds::add(const LoopStepReport& report) {
  if (!report.coupled) return;
  dem += report.coupled->dem_seconds;
  coupling += report.coupled->coupling_seconds;
  gas += report.coupled->gas_seconds;
  tracers += report.tracer_seconds;
  outer_iterations += report.coupled->flow.outer_iterations;
  ++n_flow_steps;
}

void print_summary(const RunContext& context, const PhaseSeconds& seconds, const RunEnd& end) {
  const casefile::CaseConfig& config = context.config;
  const Simulation& simulation = *context.simulation;
  const dem::DemSolver& dem = simulation.dem();
  const auto& statistics = dem.contact_statistics();
  const double h = simulation.step_length();
  std::printf(
      "status=%s\nmodel=%s\nsimulated_time_s=%.9g\nsteps=%lld\nsession_steps=%lld\nparticles=%zu\nthreads=%d\nwall_s=%."
      "3f\n",
      end.status, std::string(casefile::name(config.run.model)).c_str(), dem.time(),
      static_cast<long long>(dem.step_count()), static_cast<long long>(end.steps_since_start), dem.particles().size(),
      context.options.threads, end.wall_seconds);
  const double dem_steps_since_start = double(end.steps_since_start) * std::llround(h / config.run.time_step);
  std::printf(
      "particle_steps_per_second=%.4g\ncontacts=%lld\nwall_contacts=%lld\nlargest_overlap_m=%.4g\nsnapshots=%lld\n"
      "neighbour_list_builds=%lld\n",
      dem_steps_since_start * double(dem.particles().size()) / std::max(end.wall_seconds, 1e-9),
      static_cast<long long>(statistics.n_contacts), static_cast<long long>(statistics.n_wall_contacts),
      statistics.largest_overlap, static_cast<long long>(context.loop.counters.at("snapshots")),
      static_cast<long long>(dem.neighbour_list().n_builds()));
  if (simulation.has_gas()) {
    const double total = std::max(end.wall_seconds, 1e-9);
    std::printf("flow_steps=%lld\nouter_iterations_per_flow_step=%.2f\n", static_cast<long long>(context.loop_steps()),
                seconds.outer_iterations / double(std::max<std::int64_t>(seconds.n_flow_steps, 1)));
    std::printf("share_dem=%.3f\nshare_coupling=%.3f\nshare_gas=%.3f\nshare_tracers=%.3f\nshare_output=%.3f\n",
                seconds.dem / total, seconds.coupling / total, seconds.gas / total, seconds.tracers / total,
                end.output_seconds / total);
  }
  if (context.eruptions) {
    std::printf("eruptions_with_closed_windows=%zu\n", context.eruptions->analysis().n_events());
    if (end.ended_by_eruptions) std::printf("finished_by=eruptions.stop_after\n");
  }
  std::printf("output=%s\n", context.out.string().c_str());
}

}  // namespace freeboard::run
