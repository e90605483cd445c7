// freeboard: the command-line entry point. Declares the commands (app/command_line.hpp), parses the
// command line with CLI11 and runs the action of the command given.
//
// `freeboard --help` lists the commands, `freeboard COMMAND [SUBCOMMAND] --help` the options of one;
// the help is generated from the declarations of the options. Only this file catches exceptions and
// chooses the exit code: 0 for success and for --help and --version, 2 for bad input (a command line
// the parser refuses, or a CaseError), 1 for every other error; a run stopped by SIGINT/SIGTERM returns
// 130 from run::run_case.
#include <CLI/CLI.hpp>

#include <cctype>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "app/command_line.hpp"
#include "core/build_info.hpp"
#include "core/error.hpp"
#include "run/stop_signal.hpp"

namespace {

using namespace freeboard::app;

using AddCommands = void (*)(CLI::App&, CommandTable&, const Invocation&);

// The table of commands, in the order of `freeboard --help`.
constexpr AddCommands command_groups[] = {
    add_run_command,          // run CASE, run [CASE] --resume DIR
    add_check_command,        // check CASE
    add_defaults_command,     // defaults
    add_analyse_commands,     // analyse DIR, analyse eruptions DIR, analyse vortices DIR
    add_pool_commands,        // pool eruptions OUT TABLE..., pool vortices OUT TABLE...
    add_checkpoint_commands,  // checkpoint compact DIR OUT.h5
    add_bench_commands,       // bench dem, bench flow, bench coupled
};

std::string joined(int argc, char** argv) {
  std::string text;
  for (int k = 0; k < argc; ++k) {
    if (k > 0) text += ' ';
    text += argv[k];
  }
  return text;
}

void declare(CLI::App& freeboard, CommandTable& commands, const Invocation& invocation) {
  const auto& build = freeboard::build_info();
  freeboard.set_version_flag("--version",
                             "freeboard " + build.version + " (git " + build.git_hash + "; " + build.build_flags + ")");
  freeboard.require_subcommand(1);
  freeboard.get_formatter()->column_width(32);
  freeboard.get_formatter()->label("SUBCOMMAND", "COMMAND");
  for (AddCommands add : command_groups) add(freeboard, commands, invocation);
  // After the commands, which would otherwise inherit it.
  freeboard.footer(
      "'freeboard COMMAND --help' shows the options of one.\n"
      "exit codes: 0 success, 1 runtime failure, 2 bad input, 130 stopped by a signal");
}

// The deepest command the parser selected (`freeboard` itself when none).
const CLI::App* given_command(const CLI::App& freeboard) {
  const CLI::App* command = &freeboard;
  while (!command->get_subcommands().empty()) command = command->get_subcommands().front();
  return command;
}

// "freeboard analyse vortices": the words that select `command`.
std::string command_path(const CLI::App* command) {
  std::string path = command->get_name();
  for (const CLI::App* parent = command->get_parent(); parent != nullptr; parent = parent->get_parent())
    path = parent->get_name() + " " + path;
  return path;
}

// The words of the command line that `command` has no place for, options first ("--from" in
// 'run --from 1.0 CASE'): the parser may have refused a later word for them (1.0 as the case file).
std::string unexpected_words(const CLI::App& command) {
  std::string options, others;
  for (const std::string& word : command.remaining()) {
    const bool is_option = word.size() > 1 && word[0] == '-' && !std::isdigit(static_cast<unsigned char>(word[1]));
    std::string& list = is_option ? options : others;
    list += (list.empty() ? "" : ", ") + word;
  }
  if (!options.empty()) return "'" + command_path(&command) + "' has no option " + options;
  if (!others.empty()) return "'" + command_path(&command) + "' takes no further argument " + others;
  return {};
}

// The message of a refused command line: a missing or unknown command with the list of commands there
// are, else the words the command has no place for, else CLI11's message.
std::string refusal(const CLI::App& command, const CLI::ParseError& error) {
  const bool lacks_command = error.get_name() == "RequiredError" && command.get_require_subcommand_min() > 0 &&
                             command.get_subcommands().empty();
  if (lacks_command) {
    std::string names;
    for (const CLI::App* subcommand : command.get_subcommands({}))
      names += (names.empty() ? "" : ", ") + subcommand->get_name();
    const std::vector<std::string> words = command.remaining();
    if (words.empty()) return "'" + command_path(&command) + "' needs a command: " + names;
    return "'" + command_path(&command) + "' has no command '" + words.front() + "'; it has " + names;
  }
  const std::string unexpected = unexpected_words(command);
  return unexpected.empty() ? std::string(error.what()) : unexpected;
}

int refuse(const CLI::App& freeboard, const CLI::ParseError& error) {
  if (error.get_exit_code() == 0) return freeboard.exit(error);  // --help, --version
  const CLI::App* command = given_command(freeboard);
  std::cerr << "error: command line: " << refusal(*command, error) << "; see '" << command_path(command)
            << " --help'\n";
  return 2;
}

int run_given_command(const CLI::App& freeboard, const CommandTable& commands) {
  const CLI::App* given = given_command(freeboard);
  for (const Command& command : commands)
    if (command.parser == given) return command.action();
  throw freeboard::CaseError("command line: '" + command_path(given) + "' needs a command; see '" +
                             command_path(given) + " --help'");
}

}  // namespace

int main(int argc, char** argv) {
  // `freeboard run`: the stop handlers from the first instant (run/stop_signal.hpp), so that a signal
  // during the parsing and the set-up is a clean stop too, not the default death.
  if (argc > 1 && std::string_view(argv[1]) == "run") freeboard::run::install_stop_handlers();
  CLI::App freeboard("freeboard: CFD-DEM simulation of gas-fluidized beds", "freeboard");
  CommandTable commands;
  try {
    declare(freeboard, commands, Invocation{joined(argc, argv)});
    if (argc == 1) {
      std::cout << freeboard.help();
      return 0;
    }
    freeboard.parse(argc, argv);
    return run_given_command(freeboard, commands);
  } catch (const CLI::ParseError& error) {
    return refuse(freeboard, error);
  } catch (const freeboard::CaseError& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 1;
  }
}
