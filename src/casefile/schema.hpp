// Schema vocabulary: how one case-file key or section is declared.
//
// A KeyDeclaration states everything Freeboard knows about a key: section, name, type, default (or
// required), allowed range with open or closed ends, allowed choices, unit and help text. Parsing,
// validation, the `freeboard defaults` template, the echo of resolved values and src/casefile/README.md
// are all driven by these declarations; the declarations themselves are in case_schema.cpp. This file
// holds only the types and the range arithmetic, no keys.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/vec3.hpp"

namespace freeboard::casefile {

// `choice` is a lower-case string from a fixed list; `vector` is a TOML array of exactly 3 numbers.
enum class ValueType { real, integer, boolean, string, choice, vector };

// A resolved value; choices are held as their string. monostate means "not resolved".
using Value = std::variant<std::monostate, double, std::int64_t, bool, std::string, Vec3>;

// Allowed interval of a number, or of each component of a vector. An infinite end means unbounded.
struct Range {
  double lower;
  double upper;
  bool is_lower_open;
  bool is_upper_open;
};

constexpr Range closed(double lower, double upper) { return {lower, upper, false, false}; }
constexpr Range open_closed(double lower, double upper) { return {lower, upper, true, false}; }
constexpr Range at_least(double lower) { return {lower, std::numeric_limits<double>::infinity(), false, true}; }

// Every member has a default member initializer so that declarations can name only what they need.
struct KeyDeclaration {
  std::string section{};
  std::string name{};
  ValueType type = ValueType::real;
  // For a required key this is only the example value written into the template.
  Value default_value{};
  // "section.name" of another key whose resolved value is the default (e.g. fill box = domain size).
  std::string default_from{};
  bool is_required = false;
  std::optional<Range> range{};
  std::vector<std::string> choices{};
  std::string unit{};  // SI; "-" for dimensionless, "" for counts, strings, choices and booleans
  std::string help{};
};

struct SectionDeclaration {
  std::string name;
  std::string help;
};

// True if `value` lies in `range`; NaN lies in no range.
bool is_inside(const Range& range, double value);

// "(0, 1]", "[0, 1e+12]"; integer keys print whole numbers and an unbounded upper end as the largest
// TOML integer, 2^63 - 1.
std::string format_range(const Range& range, ValueType type);

// "real number", "integer", ... as used in "expected a real number".
std::string type_description(ValueType type);

}  // namespace freeboard::casefile
