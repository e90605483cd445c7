// Per-key validation of a TOML document (see resolve_document.hpp).
#include "casefile/resolve_document.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "casefile/suggestion.hpp"
#include "casefile/toml_text.hpp"

namespace freeboard::casefile {

namespace {

int line_of(const toml::source_region& source) { return static_cast<int>(source.begin.line); }

std::string node_description(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a real number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

// The value as it would be written in the case file, for the subject of a message.
std::string node_text(const toml::node& node) {
  if (const auto* text = node.as_string()) return quote_toml_string(text->get());
  if (const auto* integer = node.as_integer()) return std::to_string(integer->get());
  if (const auto* real = node.as_floating_point()) return format_toml_real(real->get());
  if (const auto* boolean = node.as_boolean()) return boolean->get() ? "true" : "false";
  if (const auto* array = node.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < array->size(); ++i) text += (i > 0 ? ", " : "") + node_text(*array->get(i));
    return text + "]";
  }
  if (const auto* table = node.as_table()) {
    std::string text = "{";
    bool is_first = true;
    for (const auto& [key, value] : *table) {
      text += (is_first ? " " : ", ") + std::string(key.str()) + " = " + node_text(value);
      is_first = false;
    }
    return text + " }";
  }
  std::ostringstream stream;
  if (const auto* date = node.as_date()) stream << *date;
  if (const auto* time = node.as_time()) stream << *time;
  if (const auto* date_time = node.as_date_time()) stream << *date_time;
  return stream.str();
}

std::string in_unit(const KeyDeclaration& key) {
  return key.unit.empty() || key.unit == "-" ? "" : " in " + key.unit;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "'" : ", '") + name + "'";
  return list;
}

// The outcome of checking one value: the accepted value, or the rule it breaks.
struct Conversion {
  Value value;
  std::string rule;
};

Conversion broken(std::string rule) { return {std::monostate{}, std::move(rule)}; }

Conversion convert_number(const toml::node& node, const KeyDeclaration& key) {
  double number = 0.0;
  if (key.type == ValueType::integer) {
    if (!node.is_integer()) return broken("expected an integer, got " + node_description(node));
    number = static_cast<double>(node.as_integer()->get());
  } else if (node.is_floating_point()) {
    number = node.as_floating_point()->get();
  } else if (node.is_integer()) {
    number = static_cast<double>(node.as_integer()->get());
  } else {
    return broken("expected a real number" + in_unit(key) + ", got " + node_description(node));
  }
  if (key.range && !is_inside(*key.range, number)) return broken("must be in " + format_range(*key.range, key.type));
  if (key.type == ValueType::integer) return {node.as_integer()->get(), ""};
  return {number, ""};
}

Conversion convert_vector(const toml::node& node, const KeyDeclaration& key) {
  const std::string expected = "expected an array of 3 numbers" + in_unit(key);
  const toml::array* array = node.as_array();
  if (array == nullptr) return broken(expected + ", got " + node_description(node));
  if (array->size() != 3) return broken(expected + ", got " + std::to_string(array->size()) + " elements");
  Vec3 vector;
  std::string outside;
  int n_outside = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const toml::node& element = *array->get(static_cast<std::size_t>(axis));
    const char* axis_name = axis == 0 ? "x" : axis == 1 ? "y" : "z";
    if (element.is_floating_point()) {
      vector[axis] = element.as_floating_point()->get();
    } else if (element.is_integer()) {
      vector[axis] = static_cast<double>(element.as_integer()->get());
    } else {
      return broken(expected + ", " + axis_name + " is " + node_description(element));
    }
    if (key.range && !is_inside(*key.range, vector[axis])) {
      outside += (outside.empty() ? "" : ", ") + std::string(axis_name) + " = " + format_shortest(vector[axis]);
      ++n_outside;
    }
  }
  if (n_outside > 0) {
    return broken("each component must be in " + format_range(*key.range, key.type) + " (" + outside +
                  (n_outside == 1 ? " is not)" : " are not)"));
  }
  return {vector, ""};
}

Conversion convert(const toml::node& node, const KeyDeclaration& key) {
  switch (key.type) {
    case ValueType::real:
    case ValueType::integer: return convert_number(node, key);
    case ValueType::vector: return convert_vector(node, key);
    case ValueType::boolean:
      if (!node.is_boolean()) return broken("expected true or false, got " + node_description(node));
      return {node.as_boolean()->get(), ""};
    case ValueType::string:
      if (!node.is_string()) return broken("expected a string, got " + node_description(node));
      return {node.as_string()->get(), ""};
    case ValueType::choice: {
      if (!node.is_string()) return broken("expected one of " + quoted_list(key.choices) + ", got " + node_description(node));
      const std::string& text = node.as_string()->get();
      for (const std::string& choice : key.choices) {
        if (text == choice) return {text, ""};
      }
      std::string rule = "must be one of " + quoted_list(key.choices);
      if (const auto near = closest_name(text, key.choices)) rule += "; did you mean '" + *near + "'?";
      return broken(rule);
    }
  }
  throw std::logic_error("convert: unknown ValueType");
}

std::vector<std::string> section_names(const std::vector<SectionDeclaration>& sections) {
  std::vector<std::string> names;
  for (const SectionDeclaration& section : sections) names.push_back(section.name);
  return names;
}

std::vector<std::string> key_names(const std::vector<KeyDeclaration>& keys, const std::string& section) {
  std::vector<std::string> names;
  for (const KeyDeclaration& key : keys) {
    if (key.section == section) names.push_back(key.name);
  }
  return names;
}

const KeyDeclaration* find_key(const std::vector<KeyDeclaration>& keys, std::string_view section, std::string_view name) {
  for (const KeyDeclaration& key : keys) {
    if (key.section == section && key.name == name) return &key;
  }
  return nullptr;
}

// "did you mean" for a key: first within its own section, then a key of that name in another section.
std::string key_suggestion(const std::vector<KeyDeclaration>& keys, const std::string& section, const std::string& name) {
  if (const auto near = closest_name(name, key_names(keys, section))) return "; did you mean '" + *near + "'?";
  std::vector<std::string> qualified;
  for (const KeyDeclaration& key : keys) {
    if (key.section != section && key.name == name) qualified.push_back("[" + key.section + "] " + key.name);
  }
  if (!qualified.empty()) return "; did you mean '" + qualified.front() + "'?";
  return "";
}

void report_unknown_section(const std::string& name, const toml::node& node, const std::vector<SectionDeclaration>& sections,
                            Problems& problems) {
  std::string rule = "unknown section";
  const std::vector<std::string> names = section_names(sections);
  if (const auto near = closest_name(name, names)) {
    rule += "; did you mean [" + *near + "]?";
  } else {
    std::string list;
    for (const std::string& section : names) list += (list.empty() ? "[" : ", [") + section + "]";
    rule += "; the sections are " + list;
  }
  problems.push_back({line_of(node.source()), "[" + name + "]", rule});
}

void report_key_outside_section(const std::string& name, const toml::node& node, const std::vector<KeyDeclaration>& keys,
                                Problems& problems) {
  std::string rule = "key outside any section";
  for (const KeyDeclaration& key : keys) {
    if (key.name == name) {
      rule += "; did you mean '[" + key.section + "] " + key.name + "'?";
      break;
    }
  }
  problems.push_back({line_of(node.source()), name + " = " + node_text(node), rule});
}

}  // namespace

ResolvedValues resolve_document(const toml::table& document, const std::vector<SectionDeclaration>& sections,
                                const std::vector<KeyDeclaration>& keys, Problems& problems) {
  ResolvedValues resolved;
  for (const KeyDeclaration& key : keys) resolved.keys.push_back({&key, std::monostate{}, 0});

  // 1. Every entry of the document: known section and key, right type, inside range or choices.
  const std::vector<std::string> declared_sections = section_names(sections);
  for (const auto& [section_key, section_node] : document) {
    const std::string section_name(section_key.str());
    const bool is_declared =
        std::find(declared_sections.begin(), declared_sections.end(), section_name) != declared_sections.end();
    if (!is_declared) {
      if (section_node.is_table() || section_node.is_array_of_tables()) {
        report_unknown_section(section_name, section_node, sections, problems);
      } else {
        report_key_outside_section(section_name, section_node, keys, problems);
      }
      continue;
    }
    const toml::table* table = section_node.as_table();
    if (table == nullptr) {
      problems.push_back({line_of(section_node.source()), section_name + " = " + node_text(section_node),
                          "expected the section [" + section_name + "] (a table), got " + node_description(section_node)});
      continue;
    }
    for (const auto& [key_name_view, value_node] : *table) {
      const std::string key_name(key_name_view.str());
      const KeyDeclaration* key = find_key(keys, section_name, key_name);
      if (key == nullptr) {
        problems.push_back({line_of(key_name_view.source()), "[" + section_name + "] " + key_name,
                            "unknown key" + key_suggestion(keys, section_name, key_name)});
        continue;
      }
      Conversion conversion = convert(value_node, *key);
      ResolvedKey& slot = resolved.keys[static_cast<std::size_t>(key - keys.data())];
      slot.line = line_of(key_name_view.source());
      if (conversion.rule.empty()) {
        slot.value = std::move(conversion.value);
      } else {
        problems.push_back({slot.line, "[" + section_name + "] " + key_name + " = " + node_text(value_node), conversion.rule});
      }
    }
  }

  // 2. Keys the document leaves out: required ones are missing, the others take their default, in
  // declaration order so that a default taken from another key sees that key resolved.
  for (ResolvedKey& slot : resolved.keys) {
    if (slot.line > 0) continue;
    const KeyDeclaration& key = *slot.declaration;
    if (key.is_required) {
      const toml::node* section_node = document.get(key.section);
      problems.push_back({section_node != nullptr ? line_of(section_node->source()) : 0, "[" + key.section + "] " + key.name,
                          "missing required key (" + type_description(key.type) + in_unit(key) + ")"});
    } else if (!key.default_from.empty()) {
      slot.value = resolved.find(key.default_from).value;
    } else {
      slot.value = key.default_value;
    }
  }
  return resolved;
}

}  // namespace freeboard::casefile
