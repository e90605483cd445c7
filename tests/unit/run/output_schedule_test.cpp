// The output schedule: which writers are due at which steps, fresh and resumed, with the half-step
// slack for times that are sums of steps, the counters kept in the checkpoint and the gas-frame rule
// that follows a changed interval.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "run/output_schedule.hpp"

using namespace freeboard;
using namespace freeboard::run;

namespace {

struct Counters {
  std::int64_t snapshots = 0, checkpoints = 0;
};

// The writers of a run, in the run's order, each recording "name@step" when it writes.
OutputSchedule schedule_of(Counters& counters, double gas_frame_interval, std::vector<std::string>& written,
                           const int& step) {
  OutputSchedule schedule;
  auto recorder = [&written, &step](std::string name) {
    return [&written, &step, name](const LoopStepReport&) { written.push_back(name + "@" + std::to_string(step)); };
  };
  OutputWriter logs{"logs", {Cadence::Kind::every_step}, false, recorder("logs"), {}, {}, false};
  OutputWriter snapshots{"snapshots",
                         {Cadence::Kind::nth_multiple, 0.01, &counters.snapshots, 0},
                         true,
                         recorder("snapshots"),
                         [&written] { written.push_back("final"); },
                         {}};
  OutputWriter frames{"frames", {Cadence::Kind::next_multiple, gas_frame_interval}, true, recorder("frames"),
                      {},       [&written] { written.push_back("replay"); }};
  OutputWriter checkpoints{"checkpoints",
                           {Cadence::Kind::nth_multiple, 0.02, &counters.checkpoints, 1},
                           false,
                           recorder("checkpoints"),
                           [&written] { written.push_back("checkpoint"); },
                           {}};
  for (OutputWriter* writer : {&logs, &snapshots, &frames, &checkpoints}) schedule.add(*writer);
  return schedule;
}

// Runs steps of 1 ms (times summed as the solver sums them) from step `first` to `last`, returning
// what was written other than the logs.
std::vector<std::string> run_steps(OutputSchedule& schedule, std::vector<std::string>& written, int& step, int first,
                                   int last, bool is_resumed) {
  const double h = 1e-3;
  double time = 0.0;
  for (int k = 0; k < first; ++k) time += h;
  step = first;
  schedule.start(is_resumed, time, h);
  for (step = first + 1; step <= last; ++step) {
    time += h;
    schedule.after_step({}, time, h);
  }
  schedule.finish();
  std::vector<std::string> outputs;
  for (const std::string& entry : written)
    if (entry.rfind("logs@", 0) != 0) outputs.push_back(entry);
  return outputs;
}

}  // namespace

TEST_CASE("a fresh run writes its snapshots, gas frames and checkpoints at the multiples of their intervals",
          "[unit][run]") {
  Counters counters;
  std::vector<std::string> written;
  int step = 0;
  OutputSchedule schedule = schedule_of(counters, 0.004, written, step);
  const std::vector<std::string> expected = {"snapshots@0", "frames@0",  "frames@4",     "frames@8",  "snapshots@10",
                                             "frames@12",   "frames@16", "snapshots@20", "frames@20", "checkpoints@20",
                                             "frames@24",   "final",     "checkpoint"};
  CHECK(run_steps(schedule, written, step, 0, 25, false) == expected);
  CHECK(std::count(written.begin(), written.end(), "logs@25") == 1);
  CHECK(std::count_if(written.begin(), written.end(), [](const std::string& e) { return e.rfind("logs@", 0) == 0; }) ==
        25);
  CHECK(counters.snapshots == 3);
  CHECK(counters.checkpoints == 1);
}

TEST_CASE("a resumed run picks up its counters and the next gas frame from its own time", "[unit][run]") {
  // The checkpoint at 13 ms of a run with snapshots 0 and 10 ms written and no checkpoint before; the
  // gas-frame interval changed from 4 to 5 ms on the resume.
  Counters counters{2, 0};
  std::vector<std::string> written;
  int step = 0;
  OutputSchedule schedule = schedule_of(counters, 0.005, written, step);
  const std::vector<std::string> expected = {"replay",         "frames@15", "snapshots@20", "frames@20",
                                             "checkpoints@20", "final",     "checkpoint"};
  CHECK(run_steps(schedule, written, step, 13, 22, true) == expected);
}

TEST_CASE("the due writers of a table of steps", "[unit][run]") {
  struct Case {
    double time;
    std::int64_t n_snapshots, n_checkpoints;
    std::vector<std::string> due;
  };
  const double h = 1e-4;
  // Times just short of a multiple by round-off (0.1 + 0.2 style) count as on it; half a step short does not.
  const std::vector<Case> cases = {
      {0.0995, 10, 4, {"logs"}},
      {0.09999999999999, 10, 4, {"logs", "snapshots", "checkpoints"}},
      {0.1, 11, 4, {"logs", "checkpoints"}},
      {0.1 - 0.51 * h, 10, 4, {"logs"}},
      {0.1 - 0.49 * h, 10, 4, {"logs", "snapshots", "checkpoints"}},
      {0.02, 3, 0, {"logs", "checkpoints"}},
      {0.02, 2, 1, {"logs", "snapshots"}},
  };
  for (const Case& c : cases) {
    Counters counters{c.n_snapshots, c.n_checkpoints};
    std::vector<std::string> written;
    int step = 0;
    const OutputSchedule schedule = schedule_of(counters, 0.0, written, step);
    INFO("time " << c.time);
    CHECK(schedule.due_writers(c.time, h) == c.due);
  }
  // The gas-frame rule: the first multiple after the time plus half a step.
  CHECK(next_multiple_after(0.013, 0.004, 1e-3) == Approx(0.016).epsilon(1e-15));
  CHECK(next_multiple_after(0.016 - 1e-12, 0.004, 1e-3) == Approx(0.02).epsilon(1e-15));
}
