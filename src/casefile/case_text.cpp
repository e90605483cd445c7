// TOML text of resolved values (see case_text.hpp).
#include "casefile/case_text.hpp"

#include <set>
#include <variant>

#include "casefile/toml_text.hpp"

namespace freeboard::casefile {

namespace {

// "# type: real; unit: s; range: (0, 10000]; default: 0.1"
std::string rule_comment(const KeyDeclaration& key, const Value& value) {
  std::string line = std::string("# type: ") + type_name(key.type);
  if (!key.unit.empty()) line += "; unit: " + key.unit;
  if (key.range) {
    const bool is_vector =
        key.type == ValueType::vector || key.type == ValueType::integer_vector || key.type == ValueType::real_list;
    line += std::string(is_vector ? "; each component in " : "; range: ") + format_range(*key.range, key.type);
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
  if (key.applies_when) {
    line += "; only for " + key.applies_when->key + " =";
    for (std::size_t i = 0; i < key.applies_when->choices.size(); ++i) {
      line += (i > 0 ? ", " : " ") + quote_toml_string(key.applies_when->choices[i]);
    }
  }
  return line;
}

struct Printer {
  const std::vector<SectionDeclaration>& sections;
  bool is_template;
  std::set<const KeyDeclaration*> documented;  // keys of repeated sections, documented at first use
  std::string text;
};

void print_plain_section(const ResolvedValues& values, const SectionDeclaration& section, Printer& out) {
  if (!out.text.empty()) out.text += "\n";
  if (out.is_template) out.text += "# " + section.help + "\n";
  out.text += "[" + section.name + "]\n";
  for (const ResolvedKey& key : values.keys) {
    const KeyDeclaration& declaration = *key.declaration;
    if (declaration.section != section.name) continue;
    const std::string assignment = declaration.name + " = " + format_toml_value(key.value, declaration.type);
    if (!out.is_template) {
      out.text += assignment + "\n";
      continue;
    }
    out.text += "\n# " + declaration.help + "\n" + rule_comment(declaration, key.value) + "\n";
    out.text += (declaration.default_from.empty() ? "" : "# ") + assignment + "\n";
  }
}

// The entries of `section` held by `owner`, each followed by the entries of the sections nested in it.
// In the template they are commented out, and each key is documented where it first appears.
void print_entries(const ResolvedValues& owner, const SectionDeclaration& section, Printer& out) {
  const std::string comment = out.is_template ? "# " : "";
  const bool is_nested = !parent_section(section.name).empty();
  bool is_first = true;
  for (const ResolvedValues* entry : owner.entries_of(section.name)) {
    if (out.is_template && is_nested && is_first) out.text += "\n# " + section.help + "\n";
    is_first = false;
    out.text += "\n" + comment + section_header(section) + "\n";
    for (const ResolvedKey& key : entry->keys) {
      // A key that does not apply to the entry's kind is unresolved and not written.
      if (std::holds_alternative<std::monostate>(key.value)) continue;
      const KeyDeclaration& declaration = *key.declaration;
      if (out.is_template && out.documented.insert(&declaration).second) {
        out.text += "\n# " + declaration.help + "\n" + rule_comment(declaration, key.value) + "\n";
      }
      out.text += comment + declaration.name + " = " + format_toml_value(key.value, declaration.type) + "\n";
    }
    for (const SectionDeclaration& child : out.sections) {
      if (parent_section(child.name) == section.name) print_entries(*entry, child, out);
    }
  }
}

}  // namespace

std::string case_text(const ResolvedValues& values, const std::vector<SectionDeclaration>& sections, TextStyle style) {
  Printer out{sections, style == TextStyle::commented_template, {}, {}};
  if (out.is_template) {
    out.text +=
        "# Freeboard case file: every key at its default value (written by `freeboard defaults`).\n"
        "# SI units throughout. Vectors are [x, y, z] arrays: y vertical, x the bed width, z the slab\n"
        "# thickness. Keys left out of a case file take the default shown here.\n";
  }
  for (const SectionDeclaration& section : sections) {
    if (!parent_section(section.name).empty()) continue;
    if (!section.is_repeated) {
      print_plain_section(values, section, out);
      continue;
    }
    if (out.is_template) out.text += "\n# " + section.help + "\n# " + section.template_note + "\n";
    print_entries(values, section, out);
  }
  return out.text;
}

}  // namespace freeboard::casefile
