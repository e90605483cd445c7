// dem_run: the particle-only time loop with snapshots, final bed and checkpoint.
#include "app/dem_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "app/case_to_dem.hpp"
#include "app/progress_line.hpp"
#include "app/stop_signal.hpp"
#include "dem/dem_solver.hpp"
#include "io/dem_checkpoint.hpp"
#include "io/particle_snapshot.hpp"
#include "io/xdmf_series.hpp"

namespace freeboard::app {

int run_dem_case(const casefile::CaseConfig& config, const RunOptions& options) {
  const auto& out = options.output_directory;
  std::filesystem::create_directories(out);
  const io::RunProvenance provenance{config.resolved_text, config.source_path, options.threads,
                                     options.command_line};

  dem::DemSolver solver(dem_settings_from(config), initial_particles(config));
  io::XdmfSeries series(out / "particles.xmf");
  std::int64_t n_snapshots = 0;
  auto write_snapshot = [&]() {
    const auto path = out / io::particle_snapshot_file_name(n_snapshots++);
    io::write_particle_snapshot(path, solver.particles(), solver.time(), solver.step_count(), provenance);
    series.add_particle_snapshot(path);
  };

  install_stop_handlers();
  const double interval = config.output.snapshot_interval;
  const double h = config.run.time_step;
  const auto n_steps = std::int64_t(std::llround(config.run.end_time / h));
  if (interval > 0.0) write_snapshot();
  ProgressLine progress(options.quiet, config.run.end_time, solver.particles().size());
  const auto wall_start = std::chrono::steady_clock::now();
  bool stopped = false;
  while (solver.step_count() < n_steps) {
    if (stop_was_requested()) {
      stopped = true;
      break;
    }
    solver.step();
    progress.update(solver.time(), solver.step_count());
    if (interval > 0.0 && solver.time() >= double(n_snapshots) * interval - 0.5 * h) write_snapshot();
  }
  progress.finish();
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  io::write_particle_snapshot(out / "final.h5", solver.particles(), solver.time(), solver.step_count(), provenance);
  io::TimeLoopState loop{solver.time(),
                         solver.step_count(),
                         solver.steps_since_sort(),
                         {{"snapshots", n_snapshots}, {"forces_are_current", solver.forces_are_current() ? 1 : 0}}};
  io::write_dem_checkpoint_file(out / "checkpoint.h5", solver.particles(), solver.contact_history(), loop, provenance,
                                solver.neighbour_list().reference_position());

  const auto& statistics = solver.contact_statistics();
  std::printf("status=%s\nsimulated_time_s=%.9g\nsteps=%lld\nparticles=%zu\nthreads=%d\nwall_s=%.3f\n",
              stopped ? "stopped" : "finished", solver.time(), static_cast<long long>(solver.step_count()),
              solver.particles().size(), options.threads, wall_seconds);
  std::printf("particle_steps_per_second=%.4g\ncontacts=%lld\nwall_contacts=%lld\nlargest_overlap_m=%.4g\nsnapshots=%lld\n",
              double(solver.step_count()) * double(solver.particles().size()) / std::max(wall_seconds, 1e-9),
              static_cast<long long>(statistics.n_contacts), static_cast<long long>(statistics.n_wall_contacts),
              statistics.largest_overlap, static_cast<long long>(n_snapshots));
  std::printf("output=%s\n", out.string().c_str());
  return stopped ? 130 : 0;
}

}  // namespace freeboard::app
