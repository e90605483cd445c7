// Schema vocabulary: how one case-file key or section is declared.
//
// A KeyDeclaration states everything Freeboard knows about a key: section, name, type, default (or
// required), allowed range with open or closed ends, allowed choices, unit, help text and the member of
// CaseConfig it fills (from which its default is also read, see case_schema.cpp). Parsing,
// validation, the `freeboard defaults` template, the echo of resolved values and src/casefile/README.md
// are all driven by these declarations; the declarations themselves are in case_schema.cpp. This file
// holds only the types and the range arithmetic, no keys.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/staggered_grid.hpp"
#include "core/vec3.hpp"

namespace freeboard::casefile {

struct CaseConfig;

// `choice` is a lower-case string from a fixed list; `vector` is a TOML array of exactly 3 numbers;
// `integer_vector` is a TOML array of exactly 3 integers (cell counts), held as an Index3 and so limited
// to the range of int; `real_list` is a TOML array of one or more numbers (a table of diameters).
enum class ValueType { real, integer, boolean, string, choice, vector, integer_vector, real_list };

// A resolved value; choices are held as their string. monostate means "not resolved".
using Value = std::variant<std::monostate, double, std::int64_t, bool, std::string, Vec3, Index3, std::vector<double>>;

// Allowed interval of a number, or of each component of a vector. An infinite end means unbounded.
struct Range {
  double lower;
  double upper;
  bool is_lower_open;
  bool is_upper_open;
};

constexpr Range closed(double lower, double upper) { return {lower, upper, false, false}; }
constexpr Range open_closed(double lower, double upper) { return {lower, upper, true, false}; }
constexpr Range open(double lower, double upper) { return {lower, upper, true, true}; }
constexpr Range closed_open(double lower, double upper) { return {lower, upper, false, true}; }
constexpr Range at_least(double lower) { return {lower, std::numeric_limits<double>::infinity(), false, true}; }

// Every member has a default member initializer so that declarations can name only what they need.
// A key or section that only some entries of a repeated section may hold: those whose choice key `key`
// resolved to one of `choices` (`pressure` only where `kind = "outlet"`). Written elsewhere, it is an error.
struct Condition {
  std::string key;
  std::vector<std::string> choices;
};

// The member of CaseConfig a key fills: `store` writes a resolved value into it, `load` reads it back
// as a Value (a choice as its case-file name). Unset for a key that build_config.cpp reads by hand
// (the keys of repeated sections, whose entries become list elements).
struct MemberBinding {
  std::function<void(CaseConfig&, const Value&)> store;
  std::function<Value(const CaseConfig&)> load;
};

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
  MemberBinding member{};
  std::string help{};
  // Only in entries of a repeated section: the entries the key belongs to; unset means every entry.
  std::optional<Condition> applies_when{};
};

// A plain section is one TOML table ([run]). A repeated section is an array of tables ([[boundary]]);
// a dotted name ("boundary.segment") is an array of tables inside each entry of its parent, written
// [[boundary.segment]] after that entry's header. Entries are optional; what a case does without them
// is up to build_config.cpp (the boundaries keep their default set).
struct SectionDeclaration {
  std::string name;
  std::string help;
  bool is_repeated = false;
  // For a nested repeated section: the parent entries it may appear in (segments only in inflows).
  std::optional<Condition> applies_when{};
  // For a top-level repeated section: what the template says of its commented-out entries.
  std::string template_note{};
};

// "boundary" for "boundary.segment"; empty for a top-level section.
std::string parent_section(const std::string& section);
// "segment" for "boundary.segment": the key under which the entries sit in the parent's table.
std::string local_section_name(const std::string& section);
// "[run]", "[[boundary]]", "[[boundary.segment]]": the header the section is written with.
std::string section_header(const SectionDeclaration& section);

// True if `value` lies in `range`; NaN lies in no range.
bool is_inside(const Range& range, double value);

// "(0, 1]", "[0, 1e+12]"; integer keys print whole numbers and an unbounded upper end as the largest
// TOML integer, 2^63 - 1 (for integer vectors the largest int).
std::string format_range(const Range& range, ValueType type);

// "real", "vector of 3 reals", ...: the type as the template and the key table name it.
const char* type_name(ValueType type);

// "real number", "integer", ... as used in "expected a real number".
std::string type_description(ValueType type);

}  // namespace freeboard::casefile
