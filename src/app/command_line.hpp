// command_line: the vocabulary of the freeboard command line (CLI11), shared by the command groups.
//
// Each command is a CLI11 subcommand that declares its own typed options, with their ranges as
// validators, and an action: a few lines into run, analyse or bench. An option is known only to the
// commands that declare it, so an option given to the wrong command is refused by the parser. The
// help text of every command is generated from these declarations; nothing else describes them.
//
// Deliberately not here: what the commands compute (src/run, src/analyse, src/bench) and the choice of
// exit code (main.cpp).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace freeboard::app {

// A command the parser can select, and what it does once its options are parsed. `parser` is owned by
// its parent CLI::App; the action returns the exit code.
struct Command {
  CLI::App* parser = nullptr;
  std::function<int()> action;
};

using CommandTable = std::vector<Command>;

// The whole command line, joined by spaces, as written into the provenance of every output.
struct Invocation {
  std::string command_line;
};

// A subcommand of `parent` in the "Commands" group of the help: `description` is its line in the list of
// commands, `details` (optional) the paragraph at the end of its own help.
CLI::App* add_command(CLI::App& parent, const std::string& name, const std::string& description,
                      const std::string& details = "");

// An integer in [low, high] (CLI::Range, named by the interval for the help).
CLI::Validator integer_in(std::int64_t low, std::int64_t high);

// Real-number rules: the text must parse entirely to a finite number inside the interval; the message
// names the value and the interval (CLI11 prefixes the option's name).
CLI::Validator fraction_open();  // (0, 1)
CLI::Validator fraction();       // (0, 1]
CLI::Validator non_negative();   // [0, inf)

// CLI::ExistingFile and CLI::ExistingDirectory without their word in the help (the option's type name
// says FILE or DIR already).
CLI::Validator existing_file();
CLI::Validator existing_directory();

// The option `name` bound to `member`, shown as `value_name` in the help and accepted when `rule`
// accepts it: how every checked option of every command is declared.
template <class Member>
CLI::Option* add_checked_option(CLI::App& command, const std::string& name, Member& member, const std::string& help,
                                const std::string& value_name, const CLI::Validator& rule) {
  return command.add_option(name, member, help)->type_name(value_name)->check(rule);
}

// `-q,--quiet`: no progress lines on stderr.
CLI::Option* add_quiet_flag(CLI::App& command, bool& quiet);

// The commands, each adding itself (and its subcommands) to `freeboard` and their actions to `commands`.
// app/run_commands.cpp:
void add_run_command(CLI::App& freeboard, CommandTable& commands, const Invocation& invocation);
void add_check_command(CLI::App& freeboard, CommandTable& commands, const Invocation& invocation);
void add_defaults_command(CLI::App& freeboard, CommandTable& commands, const Invocation& invocation);
void add_checkpoint_commands(CLI::App& freeboard, CommandTable& commands, const Invocation& invocation);
// app/analyse_commands.cpp:
void add_analyse_commands(CLI::App& freeboard, CommandTable& commands, const Invocation& invocation);
void add_pool_commands(CLI::App& freeboard, CommandTable& commands, const Invocation& invocation);
// app/bench_commands.cpp:
void add_bench_commands(CLI::App& freeboard, CommandTable& commands, const Invocation& invocation);

}  // namespace freeboard::app
