// The gas-frame writer (run/output_schedule.hpp), for the coupled model with output.gas_frame_interval
// > 0: gas_NNNNNN.h5 (/gas, the cell particle velocity for the dome's motion in the eruption analysis,
// and the tracers; no particles) at t = 0 and at every multiple of the interval, each appended to the
// XDMF index gas.xmf and, with [eruptions] on_the_fly, fed to the eruption analysis
// (analyse/eruption_monitor.hpp), which reads each frame back from its file as `analyse eruptions`
// does. The interval may change on a resume, so the next frame time follows from the time and the
// numbering from the checkpoint's counter. Resumed, the index is rebuilt from the frames up to the
// counter that are on disk, and the analysis replays them from the checkpoint's first_gas_frame (after
// a compact checkpoint the earlier frames are not there, io/compact_checkpoint.hpp).
#pragma once

#include "io/xdmf_series.hpp"
#include "run/output_schedule.hpp"
#include "run/run_context.hpp"

namespace freeboard::run {

// Sets context.eruptions when the case analyses eruptions on the fly; call before any writer.
void start_eruption_monitor(RunContext& context);
// `index` must outlive the writer.
OutputWriter gas_frame_writer(RunContext& context, io::XdmfSeries& index);

}  // namespace freeboard::run
