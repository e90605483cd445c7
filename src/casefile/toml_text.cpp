// TOML text of values (see toml_text.hpp).
#include "casefile/toml_text.hpp"

#include <charconv>
#include <cstdio>
#include <stdexcept>

namespace freeboard::casefile {

std::string format_shortest(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string format_toml_real(double value) {
  std::string text = format_shortest(value);
  // TOML reads "2600" as an integer; a digit-only literal needs a fraction to stay a float.
  if (text.find_first_not_of("-0123456789") == std::string::npos) text += ".0";
  return text;
}

std::string format_significant(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, value);
  return buffer;
}

std::string quote_toml_string(std::string_view text) {
  std::string quoted = "\"";
  for (const char character : text) {
    switch (character) {
      case '"': quoted += "\\\""; break;
      case '\\': quoted += "\\\\"; break;
      case '\n': quoted += "\\n"; break;
      case '\t': quoted += "\\t"; break;
      case '\r': quoted += "\\r"; break;
      default:
        if (static_cast<unsigned char>(character) < 0x20 || character == 0x7f) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(character));
          quoted += escape;
        } else {
          quoted += character;
        }
    }
  }
  return quoted + "\"";
}

std::string format_toml_vector(const Vec3& vector) {
  std::string text = "[";
  text += format_toml_real(vector[0]) + ", " + format_toml_real(vector[1]) + ", " + format_toml_real(vector[2]);
  return text + "]";
}

std::string format_toml_integer_vector(const Index3& vector) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "[" + std::to_string(...).
  std::string text = "[";
  for (int axis = 0; axis < 3; ++axis) {
    if (axis > 0) text += ", ";
    text += std::to_string(vector[axis]);
  }
  return text + "]";
}

std::string format_toml_value(const Value& value, ValueType type) {
  switch (type) {
    case ValueType::real: return format_toml_real(std::get<double>(value));
    case ValueType::integer: return std::to_string(std::get<std::int64_t>(value));
    case ValueType::boolean: return std::get<bool>(value) ? "true" : "false";
    case ValueType::string:
    case ValueType::choice: return quote_toml_string(std::get<std::string>(value));
    case ValueType::vector: return format_toml_vector(std::get<Vec3>(value));
    case ValueType::integer_vector: return format_toml_integer_vector(std::get<Index3>(value));
    case ValueType::real_list: {
      std::string text = "[";
      for (const double number : std::get<std::vector<double>>(value)) {
        if (text.size() > 1) text += ", ";
        text += format_toml_real(number);
      }
      return text + "]";
    }
  }
  throw std::logic_error("format_toml_value: unknown ValueType");
}

}  // namespace freeboard::casefile
