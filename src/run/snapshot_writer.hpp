// The snapshot writer (run/output_schedule.hpp): particles_NNNNNN.h5 at t = 0 and at every multiple of
// output.snapshot_interval (particles, with output.particle_forces the parts of their forces, and,
// coupled, /gas with the tracers), each appended to the XDMF
// index particles.xmf, followed by the tracer budget row (tracer_budget.csv), the time averages so far
// (averages.h5) and a flush of every CSV log. At the end: final.h5 (a bed for particles.initial_bed) and
// averages.h5. Resumed, the index is rebuilt from the snapshots up to the checkpoint's count that are
// on disk (later ones, written after the checkpoint, are written again).
#pragma once

#include <filesystem>

#include "io/xdmf_series.hpp"
#include "run/output_schedule.hpp"
#include "run/run_context.hpp"

namespace freeboard::run {

// The snapshot file of the current state at `path`.
void write_snapshot_file(const RunContext& context, const std::filesystem::path& path);
// `index` must outlive the writer.
OutputWriter snapshot_writer(RunContext& context, io::XdmfSeries& index);

}  // namespace freeboard::run
