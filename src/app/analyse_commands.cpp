// analyse_commands: `freeboard analyse` (DIR, eruptions, vortices) and `freeboard pool` (eruptions,
// vortices), the post-processing of finished runs (app/command_line.hpp). The options are bound to the
// members of the analyse module's option structs; the module checks them again for its other callers.
#include <memory>

#include "analyse/eruption_pooling.hpp"
#include "analyse/eruption_snapshot_analysis.hpp"
#include "analyse/snapshot_analysis.hpp"
#include "analyse/table_pooling.hpp"
#include "analyse/vortex_analysis.hpp"
#include "analyse/vortex_pooling.hpp"
#include "app/command_line.hpp"
#include "core/error.hpp"

namespace freeboard::app {

namespace {

// The help of `analyse DIR`, `analyse eruptions DIR` and `analyse vortices DIR`: the line in the list of
// commands, then the paragraph of their own help.
constexpr const char* analyse_help[] =
    {"bubbles, bed surface, bubble tracks and time averages from the snapshots of a run",
     "'analyse DIR' writes DIR/from-snapshots/, with the case's bubbles.threshold and averages.start_time unless "
     "given. 'analyse vortices DIR' and 'analyse eruptions DIR' have options of their own (see their --help)."};
constexpr const char* eruptions_help[] =
    {"bubble eruptions and their tracer release patterns (classes P1-P5)",
     "From the gas frames of the run in DIR (its snapshots if it wrote none), with the case's [eruptions] keys "
     "unless given; writes OUT/eruptions.csv, release_classes.csv and eruptions.h5."};

constexpr const char* vortices_help[] =
    {"vortex cores, tracks and counter-rotating pairs in the snapshots of a run",
     "Graftieaux Gamma1/Gamma2 cores in the gas cells of the snapshots of the run in DIR, their tracks and their "
     "counter-rotating pairs; writes OUT/vortex_cores.csv, vortex_tracks.csv, vortex_pairs.csv and vortices.h5. "
     "With --eruptions, also whether a toroidal pair followed each eruption, in OUT/eruption_vortices.csv, and the "
     "fraction of eruptions with one."};

void add_run_directory(CLI::App& command, std::filesystem::path& run_directory) {
  command.add_option("DIR", run_directory, "the run directory")->required()->type_name("");
}

void add_out(CLI::App& command, std::filesystem::path& output_directory) {
  command.add_option("--out", output_directory, "output directory (default DIR/from-snapshots/)")->type_name("OUT");
}

void add_vortices(CLI::App& analyse, CommandTable& commands, const Invocation& invocation) {
  CLI::App* command = add_command(analyse, "vortices", vortices_help[0], vortices_help[1]);
  auto options = std::make_shared<analyse::VortexAnalysisOptions>();
  options->command_line = invocation.command_line;
  add_run_directory(*command, options->run_directory);
  add_checked_option(*command, "--void-threshold", options->void_threshold,
                     "a cell is gas where eps > X (default 0.95)", "X", fraction_open());
  add_checked_option(*command, "--gamma-radius", options->gamma_radius,
                     "the (2N+1)^2 window of Gamma1/Gamma2 (default 3)", "N", integer_in(1, 50));
  add_checked_option(*command, "--min-core-cells", options->min_core_cells, "cores of at least N cells (default 9)",
                     "N", integer_in(1, 100000000));
  add_checked_option(*command, "--eruptions", options->eruption_table,
                     "an eruptions.csv of 'analyse eruptions' to match", "FILE", existing_file());
  add_out(*command, options->output_directory);
  add_quiet_flag(*command, options->quiet);
  commands.push_back({command, [options] { return analyse::analyse_vortices(*options); }});
}

void add_eruptions(CLI::App& analyse, CommandTable& commands, const Invocation& invocation) {
  CLI::App* command = add_command(analyse, "eruptions", eruptions_help[0], eruptions_help[1]);
  auto options = std::make_shared<analyse::EruptionAnalysisOptions>();
  options->command_line = invocation.command_line;
  add_run_directory(*command, options->run_directory);
  add_checked_option(*command, "--void-threshold", options->void_threshold, "a cell is bubble where eps > X", "X",
                     fraction_open());
  add_checked_option(*command, "--tracer-threshold", options->tracer_threshold,
                     "released gas is where the tracer exceeds X times its largest value in the bubble", "X",
                     fraction());
  add_checked_option(*command, "--interstitial-velocity", options->interstitial_minimum_fluidisation_velocity,
                     "interstitial velocity at minimum fluidisation U [m/s], for alpha = u_b/U", "U", non_negative());
  command->add_option("--tracer", options->tracer, "the tracer (default: [eruptions] tracer, else the case's first)")
      ->type_name("NAME");
  add_out(*command, options->output_directory);
  add_quiet_flag(*command, options->quiet);
  commands.push_back({command, [options] { return analyse::analyse_eruptions(*options); }});
}

// What both pool commands take: OUT, the tables and the earliest eruption time --from.
void add_pool_tables(CLI::App& command, analyse::PoolOptions& options, const std::string& tables_help) {
  command.add_option("OUT", options.output_directory, "output directory")->required()->type_name("");
  command.add_option("TABLE", options.tables, tables_help)->required()->type_name("")->check(existing_file());
  add_checked_option(command, "--from", options.from_time, "rows with t_e >= T [s]", "T", non_negative())
      ->capture_default_str();
}

// The pool commands' help: the line in the list of commands, then the paragraph of their own help.
constexpr const char* pool_eruptions_help[] =
    {"the eruptions of several eruptions.csv as one sample",
     "The tables of segments of a carried run, or of realizations. Keeps the rows whose release window was complete "
     "and t_e >= T; writes them to OUT/eruptions.csv, and their class frequencies with Wilson 95 % intervals and "
     "mean alpha to OUT/release_classes.csv."};
constexpr const char* pool_vortices_help[] =
    {"the eruptions of several eruption_vortices.csv as one sample",
     "The tables of 'analyse vortices --eruptions'; keeps the rows 'pool eruptions' keeps. Writes them to "
     "OUT/eruption_vortices.csv and prints the fraction with a toroidal pair, its Wilson 95 % interval, the mean "
     "delay and the count of each status."};

void add_pool_eruptions(CLI::App& pool, CommandTable& commands) {
  CLI::App* command = add_command(pool, "eruptions", pool_eruptions_help[0], pool_eruptions_help[1]);
  auto options = std::make_shared<analyse::EruptionPoolOptions>();
  add_pool_tables(*command, *options, "eruptions.csv files");
  add_checked_option(*command, "--interstitial-velocity", options->interstitial_minimum_fluidisation_velocity,
                     "interstitial velocity at minimum fluidisation U [m/s] for alpha (0: unknown)", "U",
                     non_negative())
      ->capture_default_str();
  commands.push_back({command, [options] { return analyse::pool_eruptions(*options); }});
}

void add_pool_vortices(CLI::App& pool, CommandTable& commands) {
  CLI::App* command = add_command(pool, "vortices", pool_vortices_help[0], pool_vortices_help[1]);
  auto options = std::make_shared<analyse::VortexPoolOptions>();
  add_pool_tables(*command, *options, "eruption_vortices.csv files");
  commands.push_back({command, [options] { return analyse::pool_vortices(*options); }});
}

}  // namespace

void add_analyse_commands(CLI::App& freeboard, CommandTable& commands, const Invocation& invocation) {
  CLI::App* command = add_command(freeboard, "analyse", analyse_help[0], analyse_help[1]);
  auto options = std::make_shared<analyse::AnalysisOptions>();
  options->command_line = invocation.command_line;
  command->add_option("DIR", options->run_directory, "the run directory")->type_name("");
  add_checked_option(*command, "--threshold", options->threshold,
                     "a cell is bubble where eps > X (default: bubbles.threshold)", "X", fraction_open());
  add_checked_option(*command, "--averages-from", options->averages_start,
                     "time averages from T [s] (default: averages.start_time)", "T", non_negative());
  add_quiet_flag(*command, options->quiet);
  commands.push_back({command, [options] {
                        FREEBOARD_CHECK(!options->run_directory.empty(), CaseError,
                                        "command line: 'analyse' needs a run directory DIR, or 'eruptions DIR' or "
                                        "'vortices DIR'; see 'freeboard analyse --help'");
                        return analyse::analyse_snapshots(*options);
                      }});
  add_eruptions(*command, commands, invocation);
  add_vortices(*command, commands, invocation);
  // The options of 'analyse DIR' before 'eruptions' or 'vortices' would be ignored: refuse them.
  for (CLI::App* subcommand : command->get_subcommands({}))
    for (CLI::Option* option : command->get_options())
      if (option != command->get_help_ptr()) subcommand->excludes(option);
}

void add_pool_commands(CLI::App& freeboard, CommandTable& commands, const Invocation&) {
  CLI::App* pool = add_command(freeboard, "pool", "the tables of several runs or segments as one sample");
  pool->require_subcommand(1);
  add_pool_eruptions(*pool, commands);
  add_pool_vortices(*pool, commands);
}

}  // namespace freeboard::app
