// memory_benchmark: the three STREAM kernels, timed best of the repeats.
#include "bench/memory_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include <omp.h>

#include "core/build_info.hpp"

namespace freeboard::bench {

namespace {

// Seconds of the best of `repeats` runs of `kernel`.
template <typename Kernel>
double best_seconds(int repeats, Kernel kernel) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    kernel();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

}  // namespace

int run_memory_benchmark(const MemoryBenchmarkOptions& options) {
  omp_set_num_threads(options.threads);
  const std::int64_t n = options.megabytes * 1024 * 1024 / std::int64_t(sizeof(double));
  // Uninitialised storage, first touched by the threads that later stream it (their pages are then
  // local to them), as the particle arrays are in a run.
  const std::unique_ptr<double[]> a(new double[std::size_t(n)]), b(new double[std::size_t(n)]),
      c(new double[std::size_t(n)]);
  double* const pa = a.get();
  double* const pb = b.get();
  double* const pc = c.get();
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    pa[i] = 1.0;
    pb[i] = 2.0;
    pc[i] = 0.5;
  }
  const double s = 3.0;
  const double copy = best_seconds(options.repeats, [&] {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) pa[i] = pb[i];
  });
  const double scale = best_seconds(options.repeats, [&] {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) pa[i] = s * pb[i];
  });
  const double triad = best_seconds(options.repeats, [&] {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) pa[i] = pb[i] + s * pc[i];
  });
  // A check that the kernels ran (and were not optimised away): a = b + s c = 2 + 1.5.
  double sum = 0.0;
  for (std::int64_t i = 0; i < n; i += 4096) sum += pa[i];
  const double bytes = double(n) * double(sizeof(double));
  std::printf("benchmark=memory\ngit_hash=%s\nbuild_flags=%s\nthreads=%d\narray_bytes=%.0f\nrepeats=%d\n",
              build_info().git_hash.c_str(), build_info().build_flags.c_str(), options.threads, bytes, options.repeats);
  std::printf("copy_bytes_per_second=%.4g\nscale_bytes_per_second=%.4g\ntriad_bytes_per_second=%.4g\n",
              2.0 * bytes / copy, 2.0 * bytes / scale, 3.0 * bytes / triad);
  std::printf("check=%.6g\n", sum / double((n + 4095) / 4096));
  return 0;
}

}  // namespace freeboard::bench
