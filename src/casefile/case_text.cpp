// TOML text of resolved values (see case_text.hpp).
#include "casefile/case_text.hpp"

#include "casefile/toml_text.hpp"

namespace freeboard::casefile {

namespace {

const char* type_name(ValueType type) {
  switch (type) {
    case ValueType::real: return "real";
    case ValueType::integer: return "integer";
    case ValueType::boolean: return "boolean";
    case ValueType::string: return "string";
    case ValueType::choice: return "choice";
    case ValueType::vector: return "vector of 3 reals";
  }
  return "";
}

// "# type: real; unit: s; range: (0, 10000]; default: 0.1"
std::string rule_comment(const KeyDeclaration& key, const Value& value) {
  std::string line = std::string("# type: ") + type_name(key.type);
  if (!key.unit.empty()) line += "; unit: " + key.unit;
  if (key.range) {
    line += std::string(key.type == ValueType::vector ? "; each component in " : "; range: ") +
            format_range(*key.range, key.type);
  }
  if (!key.choices.empty()) {
    line += "; choices: ";
    for (std::size_t i = 0; i < key.choices.size(); ++i) {
      if (i > 0) line += ", ";
      line += quote_toml_string(key.choices[i]);
    }
  }
  if (key.is_required) {
    line += "; required (no default; the value below is an example)";
  } else if (!key.default_from.empty()) {
    line += "; default: the value of " + key.default_from;
  } else {
    line += "; default: " + format_toml_value(value, key.type);
  }
  return line;
}

}  // namespace

std::string case_text(const ResolvedValues& values, const std::vector<SectionDeclaration>& sections, TextStyle style) {
  const bool is_template = style == TextStyle::commented_template;
  std::string text;
  if (is_template) {
    text += "# Freeboard case file: every key at its default value (written by `freeboard defaults`).\n"
            "# SI units throughout. Vectors are [x, y, z] arrays: y vertical, x the bed width, z the slab\n"
            "# thickness. Keys left out of a case file take the default shown here.\n";
  }
  for (const SectionDeclaration& section : sections) {
    if (!text.empty()) text += "\n";
    if (is_template) text += "# " + section.help + "\n";
    text += "[" + section.name + "]\n";
    for (const ResolvedKey& key : values.keys) {
      const KeyDeclaration& declaration = *key.declaration;
      if (declaration.section != section.name) continue;
      const std::string assignment = declaration.name + " = " + format_toml_value(key.value, declaration.type);
      if (!is_template) {
        text += assignment + "\n";
        continue;
      }
      text += "\n# " + declaration.help + "\n" + rule_comment(declaration, key.value) + "\n";
      text += (declaration.default_from.empty() ? "" : "# ") + assignment + "\n";
    }
  }
  return text;
}

}  // namespace freeboard::casefile
