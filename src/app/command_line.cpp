// command_line: the validators and helpers the command groups share (app/command_line.hpp).
#include "app/command_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace freeboard::app {

namespace {

// A validator named `rule` that accepts the whole text as a finite number for which `accepts` holds.
CLI::Validator real_rule(const std::string& rule, bool (*accepts)(double)) {
  return CLI::Validator(
      [rule, accepts](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        const bool is_number = !text.empty() && end == text.c_str() + text.size() && std::isfinite(value);
        if (is_number && accepts(value)) return {};
        return "Value " + text + " is not a number in " + rule;
      },
      rule);
}

// `text` broken into lines of at most `width` characters at spaces.
std::string wrapped(const std::string& text, std::size_t width) {
  std::string result, line;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find(' ', start), text.size());
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      result += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  return result + line;
}

CLI::Validator without_description(CLI::Validator validator) {
  validator.description("");
  return validator;
}

}  // namespace

CLI::App* add_command(CLI::App& parent, const std::string& name, const std::string& description,
                      const std::string& details) {
  CLI::App* command = parent.add_subcommand(name, description);
  command->group("Commands");
  if (!details.empty()) command->footer(wrapped(details, 100));
  return command;
}

CLI::Validator integer_in(std::int64_t low, std::int64_t high) {
  return CLI::Range(low, high, "[" + std::to_string(low) + ", " + std::to_string(high) + "]");
}

CLI::Validator fraction_open() {
  return real_rule("(0, 1)", [](double value) { return value > 0.0 && value < 1.0; });
}

CLI::Validator fraction() {
  return real_rule("(0, 1]", [](double value) { return value > 0.0 && value <= 1.0; });
}

CLI::Validator non_negative() {
  return real_rule("[0, inf)", [](double value) { return value >= 0.0; });
}

CLI::Validator existing_file() { return without_description(CLI::ExistingFile); }

CLI::Validator existing_directory() { return without_description(CLI::ExistingDirectory); }

CLI::Option* add_quiet_flag(CLI::App& command, bool& quiet) {
  return command.add_flag("-q,--quiet", quiet, "no progress lines on stderr");
}

}  // namespace freeboard::app
