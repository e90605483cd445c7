// Run checkpoints: see run_checkpoint.hpp.
#include "run/run_checkpoint.hpp"

#include <string>
#include <vector>

#include "casefile/case_difference.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/average_fields.hpp"
#include "io/bubble_checkpoint.hpp"
#include "io/gas_checkpoint.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/tracer_checkpoint.hpp"

namespace freeboard::run {

namespace {

// The keys a resume may change (case_to_resume), as casefile::differing_keys names them.
const std::vector<std::string> keys_a_resume_may_change =
    {"[run] end_time", "[output] gas_frame_interval", "[averages] start_time", "[neighbour] skin",        "[eruptions]",
     "[probes]",       "[[particle_probe]]",          "[[point_probe]]",       "[output] particle_forces"};

// Why a resume with `given` is refused: every key it changes that a resume may not, with both values.
std::string changed_case_message(const std::filesystem::path& path, const casefile::CaseConfig& stored,
                                 const casefile::CaseConfig& given) {
  std::string message = given.source_path + ": differs from the case of checkpoint '" + path.string() + "'";
  const auto differences =
      casefile::differing_keys(stored.resolved_text, given.resolved_text, keys_a_resume_may_change);
  if (differences.empty()) message += " (in a value the echoed case text does not show)";
  for (const casefile::KeyDifference& difference : differences)
    message += "\n  " + difference.key + ": " + difference.first + " in the checkpoint, " + difference.second + " in " +
               given.source_path;
  return message +
         "\na resume may change only run.end_time, output.gas_frame_interval, averages.start_time, neighbour.skin, "
         "[eruptions], the probes and output.particle_forces; resume with 'freeboard run --resume DIR' alone, or "
         "start a new run in another directory";
}

}  // namespace

void write_run_checkpoint(const std::filesystem::path& path, const Simulation& simulation,
                          const io::TimeLoopState& loop, const io::RunProvenance& provenance) {
  const dem::DemSolver& dem = simulation.dem();
  io::write_hdf5_atomically(path, [&](const io::File& file) {
    io::write_run_provenance(file, provenance);
    io::write_dem_checkpoint(file, dem.particles(), dem.contact_history(), loop,
                             dem.neighbour_list().reference_position());
    if (simulation.has_gas()) io::write_gas_checkpoint(file.root().open_group("checkpoint"), simulation.gas().state());
    if (simulation.has_bubble_tracker())
      io::write_bubble_checkpoint(file.root().open_group("checkpoint"), simulation.bubble_tracker().tracks());
    if (simulation.has_averages())
      io::write_average_checkpoint(file.root().open_group("checkpoint"), simulation.averages().sums());
    if (simulation.has_tracers())
      io::write_tracer_checkpoint(file.root().open_group("checkpoint"), simulation.tracers().names(),
                                  simulation.tracers().checkpoint());
  });
}

CheckpointOrigin read_checkpoint_origin(const std::filesystem::path& path) {
  FREEBOARD_CHECK(std::filesystem::exists(path), CaseError,
                  "--resume: no checkpoint '" << path.string()
                                              << "' (a run writes it at output.checkpoint_interval, "
                                                 "at its end and when stopped)");
  const io::File file = io::File::open_read_only(path);
  const io::Group run = file.root().open_group("run");
  return {io::read_string_dataset(run, "case_text"), io::read_int64_attribute(run, "threads")};
}

casefile::CaseConfig case_to_resume(const std::filesystem::path& path, const CheckpointOrigin& origin,
                                    const casefile::CaseConfig* given) {
  casefile::CaseConfig stored = casefile::read_case_text(origin.case_text, path.string() + ":/run/case_text");
  if (given == nullptr) return stored;
  casefile::CaseConfig comparable = *given;
  comparable.run.end_time = stored.run.end_time;
  comparable.output.gas_frame_interval = stored.output.gas_frame_interval;
  comparable.averages.start_time = stored.averages.start_time;
  // The skin changes only which near misses the list carries and how often it is rebuilt: the restored
  // list is built with the new skin from the checkpoint's reference positions, complete for moves up to
  // half of it. Near misses add no force, so the sums differ only once a re-sort (timed by rebuilds)
  // orders the slots differently: round-off differences from there.
  comparable.neighbour.skin = stored.neighbour.skin;
  // The eruption analysis holds no state of its own in the checkpoint: a resumed run rebuilds it from
  // its gas frames (analyse/eruption_monitor.hpp), so its keys, on_the_fly included, may change.
  comparable.eruptions = stored.eruptions;
  // Nor do the probes and the force parts of the snapshots: they read the state and change none of it.
  comparable.probes = stored.probes;
  comparable.output.particle_forces = stored.output.particle_forces;
  comparable.source_path = stored.source_path;
  comparable.resolved_text = stored.resolved_text;
  if (!(comparable == stored)) throw CaseError(changed_case_message(path, stored, *given));
  return *given;
}

ResumedRun resume_from_checkpoint(const std::filesystem::path& path, const casefile::CaseConfig& config) {
  const io::File file = io::File::open_read_only(path);
  io::DemCheckpoint saved = io::read_dem_checkpoint(file);
  ResumedRun resumed;
  resumed.simulation = std::make_unique<Simulation>(config, saved.particles);
  const bool has_gas = file.root().open_group("checkpoint").has("gas");
  FREEBOARD_CHECK(has_gas == resumed.simulation->has_gas(), IoError,
                  "checkpoint '" << path.string() << "' " << (has_gas ? "holds" : "lacks")
                                 << " a gas state, but the case's run.model is '" << casefile::name(config.run.model)
                                 << "'");
  resumed.simulation->dem().restore(std::move(saved.particles), saved.contacts, saved.neighbour_reference_position,
                                    saved.loop.time, saved.loop.step, saved.loop.n_steps_since_sort,
                                    saved.loop.counters.count("forces_are_current") &&
                                        saved.loop.counters.at("forces_are_current") != 0);
  if (has_gas)
    resumed.simulation->restore_gas(
        io::read_gas_checkpoint(file.root().open_group("checkpoint"), gas_grid_from(config)));
  if (has_gas && saved.is_compact) resumed.simulation->refresh_particle_forcing();
  if (resumed.simulation->has_bubble_tracker())
    resumed.simulation->restore_bubble_tracks(io::read_bubble_checkpoint(file.root().open_group("checkpoint")));
  // Averages with another start time begin afresh (case_to_resume lets the start time change).
  if (resumed.simulation->has_averages() && file.root().open_group("checkpoint").has("averages")) {
    diagnostics::TimeAverageSums sums = io::read_average_checkpoint(file.root().open_group("checkpoint"));
    if (sums.start_time == config.averages.start_time) resumed.simulation->restore_averages(std::move(sums));
  }
  if (resumed.simulation->has_tracers())
    resumed.simulation->restore_tracers(
        io::read_tracer_checkpoint(file.root().open_group("checkpoint"), resumed.simulation->tracers().names()));
  resumed.loop = saved.loop;
  resumed.is_from_compact_checkpoint = saved.is_compact;
  return resumed;
}

}  // namespace freeboard::run
