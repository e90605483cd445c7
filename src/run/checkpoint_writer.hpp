// The checkpoint writer (run/output_schedule.hpp): checkpoint.h5 (run/run_checkpoint.hpp) at every
// multiple of output.checkpoint_interval after t = 0 and at the end, with the eruption tables of the
// on-the-fly analysis so far (eruptions.csv, release_classes.csv, eruptions.h5) and a progress line.
// Every CSV log is flushed first, so that on disk they hold every row up to the checkpoint
// (run/run_log.hpp). Its counter, raised before the write, is kept in the checkpoint itself.
#pragma once

#include "run/output_schedule.hpp"
#include "run/run_context.hpp"

namespace freeboard::run {

OutputWriter checkpoint_writer(RunContext& context);

}  // namespace freeboard::run
