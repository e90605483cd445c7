// freeboard: the command-line entry point. Parses the command, validates input, dispatches.
//
//   freeboard run CASE.toml [--out DIR] [--threads N] [--max-steps N] [--quiet]
//   freeboard run [CASE.toml] --resume DIR [--threads N] [--max-steps N] [--quiet]
//   freeboard analyse DIR [--threshold X] [--averages-from T]   diagnostics from a run's snapshots
//   freeboard analyse vortices DIR [--void-threshold X] [--gamma-radius N] [--min-core-cells N] [--eruptions FILE]
//   freeboard analyse eruptions DIR [--void-threshold X] [--tracer-threshold X] [--interstitial-velocity U]
//   freeboard pool eruptions OUT TABLE... [--from T] [--interstitial-velocity U]   several eruption tables as one sample
//   freeboard pool vortices OUT TABLE... [--from T]                               several eruption-vortex tables as one sample
//   freeboard checkpoint compact DIR OUT.h5   DIR's checkpoint cut to a file to carry to another machine
//   freeboard check CASE.toml          validate only, write nothing
//   freeboard defaults                 print the fully commented template case
//   freeboard bench dem --particles N --steps S --threads T [--bed FILE]
//   freeboard bench flow [--steps S] [--linear-solver automatic|direct|iterative] [--coupling simple|simplec]
//   freeboard bench coupled (--case FILE | --bed FILE) [--steps S] [--threads T]
//   freeboard --help | --version
// Only this file catches exceptions: CaseError (bad input) exits with 2, every other error with 1.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "bench/coupled_benchmark.hpp"
#include "bench/dem_benchmark.hpp"
#include "run/case_run.hpp"
#include "analyse/eruption_pooling.hpp"
#include "analyse/vortex_pooling.hpp"
#include "analyse/eruption_snapshot_analysis.hpp"
#include "analyse/snapshot_analysis.hpp"
#include "analyse/vortex_analysis.hpp"
#include "run/run_checkpoint.hpp"
#include "bench/flow_benchmark.hpp"
#include "casefile/case_config.hpp"
#include "core/build_info.hpp"
#include "core/error.hpp"
#include "io/compact_checkpoint.hpp"

namespace {

using freeboard::CaseError;

constexpr const char* usage = R"(freeboard: CFD-DEM simulation of gas-fluidized beds

usage:
  freeboard run CASE.toml [--out DIR] [--threads N] [--max-steps N] [--quiet]
      run a case; outputs go to DIR (default: the case's output.directory); --max-steps stops
      cleanly with a checkpoint after N time-loop steps (gas steps of a cfd-dem case)
  freeboard run [CASE.toml] --resume DIR [--threads N] [--max-steps N] [--quiet]
      continue the run in DIR from DIR/checkpoint.h5, bit for bit with the same thread count (the
      checkpoint's, unless --threads says otherwise); CASE, when given, may change run.end_time (a
      finished run taken further first keeps its averages.h5 as DIR/averages-START-ENDs.h5),
      output.gas_frame_interval, averages.start_time (averages then begin afresh),
      neighbour.skin (round-off differences from there) and the [eruptions] keys (the analysis
      replays the run's gas frames) only
  freeboard analyse DIR [--threshold X] [--averages-from T] [--quiet]
      bubbles, bed surface, bubble tracks and time averages from the snapshots of the run in DIR, with
      the case's bubbles.threshold and averages.start_time unless given; writes DIR/from-snapshots/
  freeboard analyse vortices DIR [--void-threshold X] [--gamma-radius N] [--min-core-cells N]
                   [--eruptions FILE] [--out OUT] [--quiet]
      freeboard vortices (Graftieaux Gamma1/Gamma2 cores, tracks, counter-rotating pairs) in the
      snapshots of the run in DIR, gas cells where eps > X (default 0.95), a (2N+1)^2 window (N = 3),
      cores of at least N cells (9); writes OUT (default DIR/from-snapshots/) vortex_*.csv and vortices.h5; with
      --eruptions (an eruptions.csv of 'analyse eruptions') also whether a toroidal pair followed each
      eruption, in eruption_vortices.csv, and the fraction of eruptions with one
  freeboard analyse eruptions DIR [--void-threshold X] [--tracer-threshold X] [--interstitial-velocity U]
                   [--tracer NAME] [--out OUT] [--quiet]
      bubble eruptions and their tracer release patterns (classes P1-P5) from the gas frames of the run
      in DIR (its snapshots if it wrote none), with the case's [eruptions] keys unless given; U is the
      interstitial velocity at minimum fluidisation for alpha = u_b/U; writes OUT (default DIR/from-snapshots/)
  freeboard pool eruptions OUT TABLE... [--from T] [--interstitial-velocity U]
      the eruptions of several eruptions.csv (segments of a carried run, or realizations) as one
      sample: the rows whose window was complete and t_e >= T (default 0), their class frequencies
      with Wilson 95 % intervals and mean alpha (U: interstitial velocity at minimum fluidisation,
      default 0 = unknown); writes OUT/eruptions.csv and OUT/release_classes.csv
  freeboard pool vortices OUT TABLE... [--from T]
      the eruptions of several eruption_vortices.csv (of 'analyse vortices --eruptions') as one
      sample, the same rows: the fraction with a toroidal pair, its Wilson 95 % interval, the mean
      delay and the count of each status; writes OUT/eruption_vortices.csv
  freeboard checkpoint compact DIR OUT.h5
      write OUT.h5, the checkpoint of the run in DIR in compact form (particle kinematics and springs
      in single precision, no forces or integrator history; a seventh of the size): copied to
      NEWDIR/checkpoint.h5 on another machine, 'run --resume NEWDIR' continues the run from it, not
      bit for bit, its eruption analysis starting afresh
  freeboard check CASE.toml
      validate a case file and report every problem; writes nothing
  freeboard defaults
      print a fully commented template case with every key and its default
  freeboard bench dem [--particles N] [--steps S] [--threads T] [--bed FILE] [--quiet]
      time the DEM engine on a settled slab bed of the reference paper (key=value output)
  freeboard bench flow [--steps S] [--linear-solver automatic|direct|iterative] [--coupling simple|simplec]
                   [--velocity-relaxation A] [--pressure-relaxation A] [--freeze-pressure-matrix on|off] [--log] [--quiet]
      time the gas solver on the paper's 61 x 148 x 1 grid with a bed-like void fraction and the jet;
      --log prints the outer iterations and residuals of every step
  freeboard bench coupled (--case FILE | --bed FILE) [--steps S] [--threads T] [--quiet]
      time S coupled flow steps of a cfd-dem case (or of the reference case on a settled bed) against
      the DEM alone on the same particles
  freeboard --help | --version

exit codes: 0 success, 1 runtime failure, 2 bad input, 130 stopped by a signal
)";

struct Arguments {
  std::vector<std::string> positional;
  std::string out, bed, case_file, linear_solver, coupling, freeze_pressure_matrix, resume;   // empty: the defaults
  long long threads = 0, particles = 20000, steps = 0, max_steps = 0;   // steps 0: the benchmark's own default
  double velocity_relaxation = 0.0, pressure_relaxation = 0.0;   // 0: the solver's defaults
  std::optional<double> threshold, averages_from;                 // analyse: the case's unless given
  std::optional<double> from_time;                                // pool eruptions and vortices
  std::optional<double> void_threshold;                           // analyse vortices and eruptions: theirs unless given
  std::optional<long long> gamma_radius, min_core_cells;          // analyse vortices
  std::optional<double> tracer_threshold, interstitial_velocity;  // analyse eruptions
  std::string tracer;
  std::string eruption_table;                                     // analyse vortices: an eruptions.csv to match
  bool quiet = false, log = false;
};

long long integer_option(const std::string& flag, const std::string& text, long long low, long long high) {
  std::size_t used = 0;
  long long value = 0;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  FREEBOARD_CHECK(used == text.size() && value >= low && value <= high, CaseError,
                  "command line: " << flag << " = '" << text << "': must be an integer in [" << low << ", " << high
                                   << "]");
  return value;
}

// A real-number option: the whole of `text` must parse to a finite number that `accepts`; otherwise a
// CaseError naming the option, the text and `rule`.
template <class Accepts>
double real_option(const std::string& flag, const std::string& text, Accepts&& accepts, const char* rule) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  FREEBOARD_CHECK(used == text.size() && std::isfinite(value) && accepts(value), CaseError,
                  "command line: " << flag << " = '" << text << "': must be " << rule);
  return value;
}

double fraction_option(const std::string& flag, const std::string& text) {
  return real_option(flag, text, [](double value) { return value > 0.0 && value <= 1.0; }, "a number in (0, 1]");
}

double number_option(const std::string& flag, const std::string& text) {
  return real_option(flag, text, [](double) { return true; }, "a number");
}

double time_option(const std::string& flag, const std::string& text) {
  return real_option(flag, text, [](double value) { return value >= 0.0; }, "a time >= 0 in seconds");
}

double velocity_option(const std::string& flag, const std::string& text) {
  return real_option(flag, text, [](double value) { return value >= 0.0; }, "a velocity >= 0 in m/s");
}

Arguments parse(int argc, char** argv) {
  Arguments arguments;
  for (int k = 2; k < argc; ++k) {
    const std::string word = argv[k];
    auto value = [&]() -> std::string {
      FREEBOARD_CHECK(k + 1 < argc, CaseError, "command line: " << word << " needs a value");
      return argv[++k];
    };
    if (word == "--out") arguments.out = value();
    else if (word == "--bed") arguments.bed = value();
    else if (word == "--case") arguments.case_file = value();
    else if (word == "--threads") arguments.threads = integer_option(word, value(), 1, 1024);
    else if (word == "--particles") arguments.particles = integer_option(word, value(), 1, 100000000);
    else if (word == "--steps") arguments.steps = integer_option(word, value(), 1, 1000000000);
    else if (word == "--max-steps") arguments.max_steps = integer_option(word, value(), 1, 1000000000000LL);
    else if (word == "--resume") arguments.resume = value();
    else if (word == "--linear-solver") arguments.linear_solver = value();
    else if (word == "--coupling") arguments.coupling = value();
    else if (word == "--velocity-relaxation") arguments.velocity_relaxation = fraction_option(word, value());
    else if (word == "--pressure-relaxation") arguments.pressure_relaxation = fraction_option(word, value());
    else if (word == "--freeze-pressure-matrix") arguments.freeze_pressure_matrix = value();
    else if (word == "--threshold") arguments.threshold = fraction_option(word, value());
    else if (word == "--averages-from") arguments.averages_from = time_option(word, value());
    else if (word == "--from") arguments.from_time = time_option(word, value());
    else if (word == "--void-threshold") arguments.void_threshold = number_option(word, value());
    else if (word == "--gamma-radius") arguments.gamma_radius = integer_option(word, value(), 1, 50);
    else if (word == "--min-core-cells") arguments.min_core_cells = integer_option(word, value(), 1, 100000000);
    else if (word == "--tracer-threshold") arguments.tracer_threshold = fraction_option(word, value());
    else if (word == "--interstitial-velocity") arguments.interstitial_velocity = velocity_option(word, value());
    else if (word == "--tracer") arguments.tracer = value();
    else if (word == "--eruptions") arguments.eruption_table = value();
    else if (word == "--log") arguments.log = true;
    else if (word == "--quiet" || word == "-q") arguments.quiet = true;
    else if (!word.empty() && word[0] == '-') throw CaseError("command line: unknown option '" + word + "'; see freeboard --help");
    else arguments.positional.push_back(word);
  }
  return arguments;
}

std::string joined(int argc, char** argv) {
  std::string text;
  for (int k = 0; k < argc; ++k) {
    if (k > 0) text += ' ';
    text += argv[k];
  }
  return text;
}

// `freeboard run [CASE] --resume DIR`: the case and thread count of the checkpoint unless overridden.
int resume_run(const Arguments& arguments, const std::string& command_line) {
  FREEBOARD_CHECK(arguments.positional.size() <= 1, CaseError,
                  "command line: 'run --resume DIR' takes at most one case file; see freeboard --help");
  FREEBOARD_CHECK(arguments.out.empty(), CaseError,
                  "command line: --out cannot be combined with --resume: a resumed run writes into DIR");
  const std::filesystem::path directory = arguments.resume;
  const std::filesystem::path checkpoint = directory / "checkpoint.h5";
  const freeboard::run::CheckpointOrigin origin = freeboard::run::read_checkpoint_origin(checkpoint);
  std::optional<freeboard::casefile::CaseConfig> given;
  if (!arguments.positional.empty()) given = freeboard::casefile::read_case_file(arguments.positional[0]);
  const auto config = freeboard::run::case_to_resume(checkpoint, origin, given ? &*given : nullptr);
  const int threads = arguments.threads > 0 ? int(arguments.threads) : int(origin.threads);
  if (threads != origin.threads)
    std::fprintf(stderr, "warning: resuming with %d threads, the checkpoint was written with %lld: the run continues, "
                         "but not bit for bit\n", threads, static_cast<long long>(origin.threads));
  omp_set_num_threads(threads);
  freeboard::run::RunOptions options{directory, threads, arguments.quiet, command_line, true, arguments.max_steps};
  return freeboard::run::run_case(config, options);
}

// `freeboard checkpoint compact DIR OUT.h5` (io/compact_checkpoint.hpp); prints key=value lines.
int compact_checkpoint(const Arguments& arguments) {
  FREEBOARD_CHECK(arguments.positional.size() == 3 && arguments.positional[0] == "compact", CaseError,
                  "command line: 'checkpoint' takes 'compact DIR OUT.h5'; see freeboard --help");
  const std::filesystem::path checkpoint = std::filesystem::path(arguments.positional[1]) / "checkpoint.h5";
  const std::filesystem::path compact = arguments.positional[2];
  FREEBOARD_CHECK(std::filesystem::exists(checkpoint), CaseError,
                  "checkpoint compact: no checkpoint '" << checkpoint.string()
                                                         << "' (a run writes it at output.checkpoint_interval, at its end and when stopped)");
  freeboard::io::write_compact_checkpoint(checkpoint, compact);
  std::printf("checkpoint=%s\ncompact=%s\ncheckpoint_bytes=%lld\ncompact_bytes=%lld\n", checkpoint.string().c_str(),
              compact.string().c_str(), static_cast<long long>(std::filesystem::file_size(checkpoint)),
              static_cast<long long>(std::filesystem::file_size(compact)));
  return 0;
}

// `freeboard pool eruptions|vortices OUT TABLE...` (analyse/eruption_pooling.hpp, analyse/vortex_pooling.hpp).
int pool_tables(const Arguments& arguments) {
  const bool is_known = !arguments.positional.empty() &&
                        (arguments.positional[0] == "eruptions" || arguments.positional[0] == "vortices");
  FREEBOARD_CHECK(is_known && arguments.positional.size() >= 3, CaseError,
                  "command line: 'pool' takes 'eruptions OUT TABLE...' (eruptions.csv files) or 'vortices OUT TABLE...' "
                  "(eruption_vortices.csv files), with at least one table; see freeboard --help");
  const std::vector<std::filesystem::path> tables(arguments.positional.begin() + 2, arguments.positional.end());
  const double from_time = arguments.from_time.value_or(0.0);
  if (arguments.positional[0] == "vortices") {
    FREEBOARD_CHECK(!arguments.interstitial_velocity, CaseError,
                    "command line: --interstitial-velocity belongs to 'pool eruptions', not 'pool vortices'");
    return freeboard::analyse::pool_vortices({arguments.positional[1], tables, from_time});
  }
  return freeboard::analyse::pool_eruptions(
      {arguments.positional[1], tables, from_time, arguments.interstitial_velocity.value_or(0.0)});
}

int dispatch(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "--help";
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(usage, stdout);
    return 0;
  }
  if (command == "--version") {
    const auto& build = freeboard::build_info();
    std::printf("freeboard %s (git %s; %s)\n", build.version.c_str(), build.git_hash.c_str(), build.build_flags.c_str());
    return 0;
  }
  const Arguments arguments = parse(argc, argv);
  FREEBOARD_CHECK(arguments.eruption_table.empty() || (command == "analyse" && !arguments.positional.empty() &&
                                                       arguments.positional[0] == "vortices"),
                  CaseError, "command line: --eruptions belongs to 'analyse vortices DIR'; see freeboard --help");
  if (command == "defaults") {
    std::fputs(freeboard::casefile::defaults_template().c_str(), stdout);
    return 0;
  }
  if (command == "run" && !arguments.resume.empty()) return resume_run(arguments, joined(argc, argv));
  if (command == "checkpoint") return compact_checkpoint(arguments);
  FREEBOARD_CHECK(!arguments.from_time || command == "pool", CaseError,
                  "command line: --from belongs to 'pool eruptions' and 'pool vortices'; see freeboard --help");
  if (command == "pool") return pool_tables(arguments);
  if (command == "check" || command == "run") {
    FREEBOARD_CHECK(arguments.positional.size() == 1, CaseError,
                    "command line: '" << command << "' takes exactly one case file; see freeboard --help");
    const auto config = freeboard::casefile::read_case_file(arguments.positional[0]);
    if (command == "check") {
      std::printf("%s: ok\n", arguments.positional[0].c_str());
      return 0;
    }
    const int threads = arguments.threads > 0 ? int(arguments.threads) : omp_get_max_threads();
    omp_set_num_threads(threads);
    freeboard::run::RunOptions options{arguments.out.empty() ? config.output.directory : arguments.out, threads,
                                       arguments.quiet, joined(argc, argv), false, arguments.max_steps};
    return freeboard::run::run_case(config, options);
  }
  if (command == "analyse" && arguments.positional.size() == 2 && arguments.positional[0] == "vortices") {
    FREEBOARD_CHECK(!arguments.threshold && !arguments.averages_from, CaseError,
                    "command line: --threshold and --averages-from belong to 'analyse DIR', not 'analyse vortices'");
    std::optional<int> gamma_radius, min_core_cells;
    if (arguments.gamma_radius) gamma_radius = int(*arguments.gamma_radius);
    if (arguments.min_core_cells) min_core_cells = int(*arguments.min_core_cells);
    FREEBOARD_CHECK(!arguments.tracer_threshold && !arguments.interstitial_velocity && arguments.tracer.empty(), CaseError,
                    "command line: --tracer-threshold, --interstitial-velocity and --tracer belong to 'analyse eruptions DIR'");
    return freeboard::analyse::analyse_vortices({arguments.positional[1], arguments.void_threshold, gamma_radius,
                                             min_core_cells, arguments.eruption_table, arguments.quiet,
                                             joined(argc, argv), arguments.out});
  }
  if (command == "analyse" && arguments.positional.size() == 2 && arguments.positional[0] == "eruptions") {
    FREEBOARD_CHECK(!arguments.threshold && !arguments.averages_from, CaseError,
                    "command line: 'analyse eruptions' takes --void-threshold, not --threshold or --averages-from; see freeboard --help");
    FREEBOARD_CHECK(!arguments.gamma_radius && !arguments.min_core_cells, CaseError,
                    "command line: --gamma-radius and --min-core-cells belong to 'analyse vortices DIR'");
    return freeboard::analyse::analyse_eruptions({arguments.positional[1], arguments.void_threshold, arguments.tracer_threshold,
                                              arguments.interstitial_velocity, arguments.tracer, arguments.quiet,
                                              joined(argc, argv), arguments.out});
  }
  if (command == "analyse") {
    FREEBOARD_CHECK(!arguments.tracer_threshold && !arguments.interstitial_velocity && arguments.tracer.empty(),
                    CaseError, "command line: --tracer-threshold, --interstitial-velocity and --tracer "
                               "belong to 'analyse eruptions DIR'; see freeboard --help");
    FREEBOARD_CHECK(arguments.positional.size() == 1, CaseError,
                    "command line: 'analyse' takes exactly one run directory (or 'vortices' or 'eruptions' and one); "
                    "see freeboard --help");
    FREEBOARD_CHECK(arguments.out.empty(), CaseError,
                    "command line: --out belongs to 'run', 'analyse vortices' and 'analyse eruptions'; 'analyse DIR' "
                    "writes DIR/from-snapshots/");
    FREEBOARD_CHECK(!arguments.void_threshold && !arguments.gamma_radius && !arguments.min_core_cells, CaseError,
                    "command line: --void-threshold, --gamma-radius and --min-core-cells belong to 'analyse vortices DIR' "
                    "or 'analyse eruptions DIR'");
    return freeboard::analyse::analyse_snapshots(
        {arguments.positional[0], arguments.threshold, arguments.averages_from, arguments.quiet, joined(argc, argv)});
  }
  if (command == "bench") {
    FREEBOARD_CHECK(arguments.positional.size() == 1 &&
                        (arguments.positional[0] == "dem" || arguments.positional[0] == "flow" ||
                         arguments.positional[0] == "coupled"),
                    CaseError, "command line: bench needs a benchmark name: 'dem', 'flow' or 'coupled'");
    if (arguments.positional[0] == "coupled") {
      freeboard::bench::CoupledBenchmarkOptions options;
      options.bed = arguments.bed;
      options.case_file = arguments.case_file;
      if (arguments.steps > 0) options.flow_steps = arguments.steps;
      options.threads = arguments.threads > 0 ? int(arguments.threads) : 1;
      options.quiet = arguments.quiet;
      return freeboard::bench::run_coupled_benchmark(options);
    }
    if (arguments.positional[0] == "flow") {
      freeboard::bench::FlowBenchmarkOptions options;
      if (arguments.steps > 0) options.steps = arguments.steps;
      options.linear_solver = arguments.linear_solver;
      options.coupling = arguments.coupling;
      options.velocity_relaxation = arguments.velocity_relaxation;
      options.pressure_relaxation = arguments.pressure_relaxation;
      options.freeze_pressure_matrix = arguments.freeze_pressure_matrix;
      options.log_steps = arguments.log;
      options.quiet = arguments.quiet;
      return freeboard::bench::run_flow_benchmark(options);
    }
    freeboard::bench::DemBenchmarkOptions options{arguments.particles, arguments.steps > 0 ? arguments.steps : 1000,
                                                arguments.threads > 0 ? int(arguments.threads) : 1, arguments.bed,
                                                arguments.quiet};
    return freeboard::bench::run_dem_benchmark(options);
  }
  throw CaseError("command line: unknown command '" + command + "'; see freeboard --help");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(argc, argv);
  } catch (const freeboard::CaseError& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 1;
  }
}
