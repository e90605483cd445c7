// memory_benchmark: `freeboard bench memory`, the memory bandwidth the DEM engine's streaming loops
// can reach on this machine.
//
// STREAM's copy (a = b), scale (a = s b) and triad (a = b + s c) kernels (McCalpin, "Memory bandwidth
// and machine balance in current high performance computers", IEEE TCCA Newsletter, 1995) over arrays
// far larger than the caches, threaded like the engine's particle loops (static OpenMP schedule, each
// thread touching its own part first). Counted as STREAM counts: the bytes read plus the bytes written,
// without the write-allocate reads. The best of the repeats is reported, as STREAM does, since a
// drifting virtual machine only ever makes a repeat slower. Prints key=value lines (bench/README.md).
#pragma once

#include <cstdint>

namespace freeboard::bench {

struct MemoryBenchmarkOptions {
  std::int64_t megabytes = 256;  // per array; three arrays
  int repeats = 10;
  int threads = 1;
};

int run_memory_benchmark(const MemoryBenchmarkOptions& options);

}  // namespace freeboard::bench
