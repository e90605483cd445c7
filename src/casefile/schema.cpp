// Range arithmetic and descriptions of the schema vocabulary (see schema.hpp).
#include "casefile/schema.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "casefile/toml_text.hpp"

namespace freeboard::casefile {

bool is_inside(const Range& range, double value) {
  // Written as "inside" tests so that NaN, which fails every comparison, is outside.
  const bool above_lower = range.is_lower_open ? value > range.lower : value >= range.lower;
  const bool below_upper = range.is_upper_open ? value < range.upper : value <= range.upper;
  return above_lower && below_upper;
}

namespace {

bool is_integral(ValueType type) { return type == ValueType::integer || type == ValueType::integer_vector; }

std::string format_bound(double bound, ValueType type) {
  if (type == ValueType::integer_vector && std::isinf(bound)) {
    // Components are held as int (Index3), so that is the widest range they can have.
    return std::to_string(bound > 0 ? std::numeric_limits<int>::max() : std::numeric_limits<int>::min());
  }
  if (is_integral(type)) {
    // TOML integers are signed 64-bit, so an integer key is never above 2^63 - 1 anyway.
    if (std::isinf(bound)) return bound > 0 ? "9223372036854775807" : "-9223372036854775808";
    return std::to_string(static_cast<std::int64_t>(bound));
  }
  if (std::isinf(bound)) return bound > 0 ? "inf" : "-inf";
  return format_shortest(bound);
}

}  // namespace

std::string format_range(const Range& range, ValueType type) {
  // An unbounded integer end is shown as the TOML limit, which is inside the range, hence closed.
  const bool is_upper_open = range.is_upper_open && !(is_integral(type) && std::isinf(range.upper));
  const bool is_lower_open = range.is_lower_open && !(is_integral(type) && std::isinf(range.lower));
  std::string text = is_lower_open ? "(" : "[";
  text += format_bound(range.lower, type) + ", " + format_bound(range.upper, type);
  text += is_upper_open ? ")" : "]";
  return text;
}

const char* type_name(ValueType type) {
  switch (type) {
    case ValueType::real: return "real";
    case ValueType::integer: return "integer";
    case ValueType::boolean: return "boolean";
    case ValueType::string: return "string";
    case ValueType::choice: return "choice";
    case ValueType::vector: return "vector of 3 reals";
    case ValueType::integer_vector: return "vector of 3 integers";
    case ValueType::real_list: return "array of reals";
  }
  throw std::logic_error("type_name: unknown ValueType");
}

std::string type_description(ValueType type) {
  switch (type) {
    case ValueType::real: return "a real number";
    case ValueType::integer: return "an integer";
    case ValueType::boolean: return "true or false";
    case ValueType::string: return "a string";
    case ValueType::choice: return "one of the listed strings";
    case ValueType::vector: return "an array of 3 numbers";
    case ValueType::integer_vector: return "an array of 3 integers";
    case ValueType::real_list: return "an array of numbers";
  }
  throw std::logic_error("type_description: unknown ValueType");
}

std::string parent_section(const std::string& section) {
  const std::size_t dot = section.rfind('.');
  return dot == std::string::npos ? std::string() : section.substr(0, dot);
}

std::string local_section_name(const std::string& section) {
  const std::size_t dot = section.rfind('.');
  return dot == std::string::npos ? section : section.substr(dot + 1);
}

std::string section_header(const SectionDeclaration& section) {
  return section.is_repeated ? "[[" + section.name + "]]" : "[" + section.name + "]";
}

}  // namespace freeboard::casefile
