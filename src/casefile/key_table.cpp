// The Markdown key table of the casefile README, from the declarations (see case_config.hpp).
//
// A row per key, in the order of case_sections() and, within a section, of the declarations. Values are
// printed as the template prints them (toml_text.hpp); a `|` in a help text is escaped so that it stays
// inside its cell.
#include "casefile/case_config.hpp"
#include "casefile/case_schema.hpp"
#include "casefile/toml_text.hpp"

namespace freeboard::casefile {

namespace {

std::string escape_cell(const std::string& text) {
  std::string cell;
  for (const char c : text) {
    if (c == '|') cell += '\\';
    cell += c;
  }
  return cell;
}

std::string default_cell(const KeyDeclaration& key) {
  if (key.is_required) return "required";
  if (!key.default_from.empty()) return key.default_from;
  return format_toml_value(key.default_value, key.type);
}

// The range, or the choices, and the entries the key belongs to.
std::string range_cell(const KeyDeclaration& key) {
  std::string cell = key.range ? format_range(*key.range, key.type) : "";
  for (std::size_t i = 0; i < key.choices.size(); ++i) cell += (i > 0 ? ", " : "") + quote_toml_string(key.choices[i]);
  if (key.applies_when) {
    cell += std::string(cell.empty() ? "" : "; ") + "only where " + key.applies_when->key + " =";
    for (std::size_t i = 0; i < key.applies_when->choices.size(); ++i) {
      cell += (i > 0 ? ", " : " ") + quote_toml_string(key.applies_when->choices[i]);
    }
  }
  return cell;
}

std::string row(const SectionDeclaration& section, const KeyDeclaration& key) {
  const std::string cells[] = {section.is_repeated ? section_header(section) : section.name,
                               key.name,
                               type_name(key.type),
                               default_cell(key),
                               range_cell(key),
                               key.unit,
                               key.help};
  std::string line = "|";
  for (const std::string& cell : cells) {
    if (!cell.empty()) line.append(" ").append(escape_cell(cell));
    line.append(" |");
  }
  return line + "\n";
}

}  // namespace

std::string key_table_markdown() {
  std::string table = "| Section | Key | Type | Default | Range | Unit | Help |\n|---|---|---|---|---|---|---|\n";
  for (const SectionDeclaration& section : case_sections()) {
    for (const KeyDeclaration& key : case_keys()) {
      if (key.section == section.name) table += row(section, key);
    }
  }
  return table;
}

}  // namespace freeboard::casefile
