// run_commands: `freeboard run`, `check`, `defaults` and `checkpoint compact`, the commands around one
// case and its run directory (app/command_line.hpp).
#include <omp.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "app/command_line.hpp"
#include "casefile/case_config.hpp"
#include "casefile/case_notes.hpp"
#include "core/error.hpp"
#include "io/compact_checkpoint.hpp"
#include "run/case_run.hpp"
#include "run/case_to_dem.hpp"
#include "run/output_lock.hpp"
#include "run/run_checkpoint.hpp"
#include "run/stop_signal.hpp"

namespace freeboard::app {

namespace {

struct RunArguments {
  std::string case_file;         // optional with --resume
  std::filesystem::path out;     // empty: the case's output.directory
  std::filesystem::path resume;  // empty: a fresh run
  std::optional<int> threads;    // unset: OpenMP's default, or the checkpoint's with --resume
  std::int64_t max_steps = 0;    // 0: no limit
  bool quiet = false;
  bool take_over = false;  // take over a stale lock of the output folder (run/output_lock.hpp)
};

// Exit status of a run command stopped by a signal before it wrote anything.
int stopped_before_start() {
  std::fprintf(stderr, "stopped by a signal during the set-up, before anything was written\n");
  return 130;
}

// `freeboard run [CASE] --resume DIR`: the case and thread count of the checkpoint unless overridden.
int resume_run(const RunArguments& arguments, const std::string& command_line) {
  const run::OutputLock lock(arguments.resume, command_line, arguments.take_over);
  const std::filesystem::path checkpoint = arguments.resume / "checkpoint.h5";
  const run::CheckpointOrigin origin = run::read_checkpoint_origin(checkpoint);
  std::optional<casefile::CaseConfig> given;
  if (!arguments.case_file.empty()) given = casefile::read_case_file(arguments.case_file);
  const casefile::CaseConfig config = run::case_to_resume(checkpoint, origin, given ? &*given : nullptr);
  const int threads = arguments.threads.value_or(int(origin.threads));
  if (threads != origin.threads)
    std::fprintf(stderr,
                 "warning: resuming with %d threads, the checkpoint was written with %lld: the run continues, "
                 "but not bit for bit\n",
                 threads, static_cast<long long>(origin.threads));
  omp_set_num_threads(threads);
  run::RunOptions options;
  options.output_directory = arguments.resume;
  options.threads = threads;
  options.quiet = arguments.quiet;
  options.command_line = command_line;
  options.resume = true;
  options.max_steps = arguments.max_steps;
  options.taken_over_lock = lock.taken_over_from();
  if (run::stop_was_requested()) return stopped_before_start();
  return run::run_case(config, options);
}

int fresh_run(const RunArguments& arguments, const std::string& command_line) {
  FREEBOARD_CHECK(!arguments.case_file.empty(), CaseError,
                  "command line: 'run' needs a case file CASE.toml, or --resume DIR; see 'freeboard run --help'");
  const casefile::CaseConfig config = casefile::read_case_file(arguments.case_file);
  const int threads = arguments.threads.value_or(omp_get_max_threads());
  omp_set_num_threads(threads);
  run::RunOptions options;
  options.output_directory = arguments.out.empty() ? std::filesystem::path(config.output.directory) : arguments.out;
  options.threads = threads;
  options.quiet = arguments.quiet;
  options.command_line = command_line;
  options.max_steps = arguments.max_steps;
  const run::OutputLock lock(options.output_directory, command_line, arguments.take_over);
  options.taken_over_lock = lock.taken_over_from();
  if (run::stop_was_requested()) return stopped_before_start();
  return run::run_case(config, options);
}

int print(const std::string& text) {
  std::fputs(text.c_str(), stdout);
  return 0;
}

// `freeboard checkpoint compact DIR OUT.h5` (io/compact_checkpoint.hpp); prints key=value lines.
int compact_checkpoint(const std::filesystem::path& directory, const std::filesystem::path& compact) {
  const std::filesystem::path checkpoint = directory / "checkpoint.h5";
  FREEBOARD_CHECK(std::filesystem::exists(checkpoint), CaseError,
                  "checkpoint compact: no checkpoint '"
                      << checkpoint.string()
                      << "' (a run writes it at output.checkpoint_interval, at its end and when stopped)");
  io::write_compact_checkpoint(checkpoint, compact);
  std::printf("checkpoint=%s\ncompact=%s\ncheckpoint_bytes=%lld\ncompact_bytes=%lld\n", checkpoint.string().c_str(),
              compact.string().c_str(), static_cast<long long>(std::filesystem::file_size(checkpoint)),
              static_cast<long long>(std::filesystem::file_size(compact)));
  return 0;
}

struct CompactArguments {
  std::filesystem::path run_directory;
  std::filesystem::path compact;
};

}  // namespace

void add_run_command(CLI::App& freeboard, CommandTable& commands, const Invocation& invocation) {
  CLI::App* command = add_command(
      freeboard, "run", "run a case, or continue a run from its checkpoint",
      "With --resume the run continues from DIR/checkpoint.h5, bit for bit with the same thread count (the "
      "checkpoint's unless --threads says otherwise). CASE, when given, may change run.end_time (a finished run "
      "taken further first keeps its averages.h5 as DIR/averages-START-ENDs.h5), output.gas_frame_interval, "
      "averages.start_time (averages then begin afresh), neighbour.skin (round-off differences from there), the "
      "[eruptions] keys (the analysis replays the run's gas frames), the probes ([probes], [[particle_probe]], "
      "[[point_probe]]: their logs go on from the checkpoint) and output.particle_forces only.");
  auto arguments = std::make_shared<RunArguments>();
  add_checked_option(*command, "CASE.toml", arguments->case_file, "the case file; optional with --resume", "",
                     existing_file());
  CLI::Option* out =
      command->add_option("--out", arguments->out, "output directory (default: the case's output.directory)")
          ->type_name("DIR");
  command->add_option("--resume", arguments->resume, "continue the run in DIR")->type_name("DIR")->excludes(out);
  add_checked_option(*command, "--threads", arguments->threads,
                     "OpenMP threads (default: OpenMP's, or the checkpoint's)", "N", integer_in(1, 1024));
  add_checked_option(*command, "--max-steps", arguments->max_steps,
                     "stop cleanly with a checkpoint after N time-loop steps (gas steps of a cfd-dem case)", "N",
                     integer_in(1, 1000000000000));
  add_quiet_flag(*command, arguments->quiet);
  command->add_flag("--take-over", arguments->take_over,
                    "take over the output folder's lock left by a run that ended without releasing it");
  commands.push_back({command, [arguments, invocation] {
                        if (!arguments->resume.empty()) return resume_run(*arguments, invocation.command_line);
                        return fresh_run(*arguments, invocation.command_line);
                      }});
}

void add_check_command(CLI::App& freeboard, CommandTable& commands, const Invocation&) {
  CLI::App* command = add_command(freeboard, "check", "validate a case file and report every problem; writes nothing");
  auto case_file = std::make_shared<std::string>();
  auto bed_comes_later = std::make_shared<bool>(false);
  command->add_option("CASE.toml", *case_file, "the case file")->required()->type_name("")->check(existing_file());
  command->add_flag("--bed-comes-later", *bed_comes_later,
                    "do not read particles.initial_bed: a case of a chain whose earlier case has not written it yet");
  commands.push_back({command, [case_file, bed_comes_later] {
                        const casefile::CaseConfig config = casefile::read_case_file(*case_file);
                        // The initial bed as the run makes it: a particle file's rows, a saved bed's
                        // existence and its fit in the domain are checked too.
                        if (config.particles.initial_bed.empty() || !*bed_comes_later) run::initial_particles(config);
                        std::printf("%s: ok\n", case_file->c_str());
                        for (const std::string& note : casefile::case_notes(config))
                          std::printf("note: %s\n", note.c_str());
                        return 0;
                      }});
}

void add_defaults_command(CLI::App& freeboard, CommandTable& commands, const Invocation&) {
  CLI::App* command =
      add_command(freeboard, "defaults", "print a fully commented template case with every key and its default");
  auto markdown = std::make_shared<bool>(false);
  command->add_flag("--markdown", *markdown,
                    "print the table of keys (section, key, type, default, range, unit, help) in "
                    "Markdown instead, as in src/casefile/README.md");
  commands.push_back({command, [markdown] {
                        return print(*markdown ? casefile::key_table_markdown() : casefile::defaults_template());
                      }});
}

void add_checkpoint_commands(CLI::App& freeboard, CommandTable& commands, const Invocation&) {
  CLI::App* checkpoint = add_command(freeboard, "checkpoint", "the checkpoint of a run in other forms");
  checkpoint->require_subcommand(1);
  CLI::App* command = add_command(
      *checkpoint, "compact", "write the checkpoint of the run in DIR in compact form, a seventh of the size",
      "The compact form keeps the particle kinematics and springs in single precision, and no forces or integrator "
      "history. Copied to NEWDIR/checkpoint.h5 in another checkout, 'run --resume NEWDIR' continues the run from it, "
      "not bit for bit, its eruption analysis starting afresh.");
  auto arguments = std::make_shared<CompactArguments>();
  command->add_option("DIR", arguments->run_directory, "the run directory")
      ->required()
      ->type_name("")
      ->check(existing_directory());
  command->add_option("OUT.h5", arguments->compact, "the compact checkpoint to write")->required()->type_name("");
  commands.push_back(
      {command, [arguments] { return compact_checkpoint(arguments->run_directory, arguments->compact); }});
}

}  // namespace freeboard::app
