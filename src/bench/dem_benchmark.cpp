// dem_benchmark: bed construction (fill, stir, settle), the timed loop and the key=value report.
#include "bench/dem_benchmark.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include <omp.h>

#include "core/build_info.hpp"
#include "core/random.hpp"
#include "dem/bed_measures.hpp"
#include "dem/dem_solver.hpp"
#include "dem/filling.hpp"
#include "dem/settling.hpp"
#include "io/particle_snapshot.hpp"

namespace freeboard::bench {

namespace {

constexpr double diameter = 1.2e-3, density = 2600.0, jitter = 0.05;

dem::DemSettings bench_settings(double height) {
  dem::DemSettings settings;
  settings.particle_contact = {1000.0, 500.0, 0.94, 0.3, 0.5, false};
  settings.wall_contact = settings.particle_contact;
  settings.domain_size = {{0.2001, height, 0.0096}};
  return settings;
}

// Height of the lattice that holds n particles in the slab, and the box around it.
double fill_height(std::int64_t n) {
  const double spacing = diameter * (1.0 + jitter);
  const dem::FillRegion one_layer{Vec3{}, {{0.2001, 1.0001 * spacing, 0.0096}}};
  const std::int64_t per_layer = dem::lattice_capacity(one_layer, diameter, jitter);
  return (double((n + per_layer - 1) / per_layer) + 1.0) * spacing;
}

dem::Particles settled_bed(std::int64_t n, double height, bool quiet, double& settle_wall_seconds) {
  const auto start = std::chrono::steady_clock::now();
  const double lattice_height = fill_height(n);
  const auto centres = dem::fill_positions({Vec3{}, {{0.2001, lattice_height, 0.0096}}}, n, diameter, jitter,
                                           dem::FillPattern::lattice, 1);
  dem::Particles particles;
  const double radius = 0.5 * diameter, mass = dem::sphere_mass(radius, density);
  SplitMix64 random(2);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    particles.add(dem::ParticleId(i), 0, radius, mass, centres[i]);
    for (int a = 0; a < 3; ++a) particles.velocity[i][a] = random.uniform(-0.2, 0.2);
  }
  dem::DemSettings settings = bench_settings(height);
  settings.time_step *= 3.0;  // t_c/14: stable and accurate enough to pack, three times cheaper
  dem::DemSolver solver(settings, std::move(particles));
  // A deep lattice needs about sqrt(2 * 0.3 H / g) to collapse.
  const double collapse_time = std::sqrt(0.6 * lattice_height / 9.81) + 0.03;
  const dem::SettleReport report = dem::settle_bed(solver, collapse_time, 4.0 * collapse_time, 5e-3, 20.0);
  if (!quiet)
    std::fprintf(stderr, "bench: settled %lld particles in %.3f s simulated (rms speed %.2e m/s)\n",
                 static_cast<long long>(n), report.settle_time, report.rms_speed);
  dem::Particles bed = std::move(solver.particles());  // moved, not copied: peak memory is part of the report
  for (auto& v : bed.velocity) v = {};
  for (auto& w : bed.angular_velocity) w = {};
  bed.allocate_history();
  settle_wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return bed;
}

std::int64_t peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return std::int64_t(usage.ru_maxrss) * 1024;
}

}  // namespace

int run_dem_benchmark(const DemBenchmarkOptions& options) {
  omp_set_num_threads(options.threads);
  const double height = std::max(0.5328, 1.5 * fill_height(options.particles));
  double settle_seconds = 0.0;
  dem::Particles bed;
  if (!options.bed_cache.empty() && std::filesystem::exists(options.bed_cache)) {
    bed = io::read_particle_snapshot(options.bed_cache).particles;
    for (std::size_t i = 0; i < bed.size(); ++i) bed.mass[i] = dem::sphere_mass(bed.radius[i], density);
  } else {
    bed = settled_bed(options.particles, height, options.quiet, settle_seconds);
    if (!options.bed_cache.empty())
      io::write_particle_snapshot(options.bed_cache, bed, 0.0, 0, {"", "", options.threads, "bench dem"});
  }
  const dem::BedMeasures measures = dem::measure_bed(bed, bench_settings(height).domain_size, 5.0 * diameter);

  dem::DemSolver solver(bench_settings(height), std::move(bed));
  solver.step();  // first build and sort outside the timing
  const std::int64_t builds_before = solver.neighbour_list().n_builds();
  const auto start = std::chrono::steady_clock::now();
  double contacts = 0.0;
  for (std::int64_t k = 0; k < options.steps; ++k) {
    solver.step();
    contacts += double(solver.contact_statistics().n_contacts);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double n = double(solver.particles().size());

  std::printf("benchmark=dem\ngit_hash=%s\nbuild_flags=%s\n", build_info().git_hash.c_str(),
              build_info().build_flags.c_str());
  std::printf("particles=%lld\nsteps=%lld\nthreads=%d\ntime_step_s=%.4g\n", static_cast<long long>(n),
              static_cast<long long>(options.steps), options.threads, solver.settings().time_step);
  std::printf("wall_s=%.4f\nparticle_steps_per_second=%.5g\n", wall, n * double(options.steps) / wall);
  std::printf("contacts_per_particle=%.4f\nneighbours_per_particle=%.4f\nrebuilds=%lld\n",
              2.0 * contacts / double(options.steps) / n, double(solver.neighbour_list().n_entries()) / n,
              static_cast<long long>(solver.neighbour_list().n_builds() - builds_before));
  std::printf("solid_fraction=%.4f\nbed_height_m=%.5f\nsettle_wall_s=%.2f\n", measures.solid_fraction,
              measures.bed_height, settle_seconds);
  const std::int64_t rss = peak_rss_bytes();
  std::printf("peak_rss_bytes=%lld\nbytes_per_particle=%.1f\ndata_bytes_per_particle=%.1f\n",
              static_cast<long long>(rss), double(rss) / n, double(solver.bytes()) / n);
  return 0;
}

}  // namespace freeboard::bench
