// Per-key validation of a TOML document (see resolve_document.hpp).
#include "casefile/resolve_document.hpp"

#include <algorithm>
#include <limits>
#include <optional>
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

std::string in_unit(const KeyDeclaration& key) { return key.unit.empty() || key.unit == "-" ? "" : " in " + key.unit; }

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

// A vector of reals, or of integers for ValueType::integer_vector (where a real element is an error,
// as for an integer key).
Conversion convert_vector(const toml::node& node, const KeyDeclaration& key) {
  const bool is_integer = key.type == ValueType::integer_vector;
  const std::string expected =
      std::string(is_integer ? "expected an array of 3 integers" : "expected an array of 3 numbers") + in_unit(key);
  const toml::array* array = node.as_array();
  if (array == nullptr) return broken(expected + ", got " + node_description(node));
  if (array->size() != 3) return broken(expected + ", got " + std::to_string(array->size()) + " elements");
  // Index3 holds int; a wider TOML integer is outside every integer vector's range.
  const Range widest = closed(std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  const std::optional<Range> range = is_integer && !key.range ? std::optional<Range>(widest) : key.range;
  Vec3 vector;
  std::string outside;
  int n_outside = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const toml::node& element = *array->get(static_cast<std::size_t>(axis));
    const char* axis_name = axis == 0 ? "x" : axis == 1 ? "y" : "z";
    if (element.is_floating_point() && !is_integer) {
      vector[axis] = element.as_floating_point()->get();
    } else if (element.is_integer()) {
      vector[axis] = static_cast<double>(element.as_integer()->get());
    } else {
      return broken(expected + ", " + axis_name + " is " + node_description(element));
    }
    if (range && !is_inside(*range, vector[axis])) {
      outside += (outside.empty() ? "" : ", ") + std::string(axis_name) + " = " + format_shortest(vector[axis]);
      ++n_outside;
    }
  }
  if (n_outside > 0) {
    return broken("each component must be in " + format_range(*range, key.type) + " (" + outside +
                  (n_outside == 1 ? " is not)" : " are not)"));
  }
  if (is_integer)
    return {Index3{static_cast<int>(vector[0]), static_cast<int>(vector[1]), static_cast<int>(vector[2])}, ""};
  return {vector, ""};
}

// One or more numbers, each inside the key's range.
Conversion convert_list(const toml::node& node, const KeyDeclaration& key) {
  const std::string expected = "expected an array of numbers" + in_unit(key);
  const toml::array* array = node.as_array();
  if (array == nullptr) return broken(expected + ", got " + node_description(node));
  if (array->empty()) return broken(expected + ", got an empty array");
  std::vector<double> numbers;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    if (element.is_floating_point()) numbers.push_back(element.as_floating_point()->get());
    else if (element.is_integer()) numbers.push_back(static_cast<double>(element.as_integer()->get()));
    else return broken(expected + ", element " + std::to_string(i + 1) + " is " + node_description(element));
    if (key.range && !is_inside(*key.range, numbers.back()))
      return broken("each element must be in " + format_range(*key.range, key.type) + " (element " +
                    std::to_string(i + 1) + " = " + format_shortest(numbers.back()) + " is not)");
  }
  return {std::move(numbers), ""};
}

Conversion convert(const toml::node& node, const KeyDeclaration& key) {
  switch (key.type) {
    case ValueType::real:
    case ValueType::integer: return convert_number(node, key);
    case ValueType::vector:
    case ValueType::integer_vector: return convert_vector(node, key);
    case ValueType::real_list: return convert_list(node, key);
    case ValueType::boolean:
      if (!node.is_boolean()) return broken("expected true or false, got " + node_description(node));
      return {node.as_boolean()->get(), ""};
    case ValueType::string:
      if (!node.is_string()) return broken("expected a string, got " + node_description(node));
      return {node.as_string()->get(), ""};
    case ValueType::choice: {
      if (!node.is_string())
        return broken("expected one of " + quoted_list(key.choices) + ", got " + node_description(node));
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

const SectionDeclaration* find_section(const std::vector<SectionDeclaration>& sections, std::string_view name) {
  for (const SectionDeclaration& section : sections) {
    if (section.name == name) return &section;
  }
  return nullptr;
}

// The sections directly inside `parent` ("" for the top level of the document).
std::vector<const SectionDeclaration*> child_sections(const std::vector<SectionDeclaration>& sections,
                                                      const std::string& parent) {
  std::vector<const SectionDeclaration*> children;
  for (const SectionDeclaration& section : sections) {
    if (parent_section(section.name) == parent) children.push_back(&section);
  }
  return children;
}

std::string section_header_of(const std::vector<SectionDeclaration>& sections, const std::string& name) {
  const SectionDeclaration* section = find_section(sections, name);
  return section != nullptr ? section_header(*section) : "[" + name + "]";
}

std::vector<std::string> key_names(const std::vector<KeyDeclaration>& keys, const std::string& section) {
  std::vector<std::string> names;
  for (const KeyDeclaration& key : keys) {
    if (key.section == section) names.push_back(key.name);
  }
  return names;
}

const KeyDeclaration* find_key(const std::vector<KeyDeclaration>& keys, std::string_view section,
                               std::string_view name) {
  for (const KeyDeclaration& key : keys) {
    if (key.section == section && key.name == name) return &key;
  }
  return nullptr;
}

// "did you mean" for a key: first within its own section (including the names of the repeated sections
// nested in it), then a key of that name in another section.
std::string key_suggestion(const std::vector<SectionDeclaration>& sections, const std::vector<KeyDeclaration>& keys,
                           const std::string& section, const std::string& name) {
  std::vector<std::string> candidates = key_names(keys, section);
  for (const SectionDeclaration* child : child_sections(sections, section)) {
    if (!section.empty()) candidates.push_back(local_section_name(child->name));
  }
  if (const auto near = closest_name(name, candidates)) return "; did you mean '" + *near + "'?";
  for (const KeyDeclaration& key : keys) {
    if (key.section != section && key.name == name) {
      return "; did you mean '" + section_header_of(sections, key.section) + " " + key.name + "'?";
    }
  }
  return "";
}

void report_unknown_section(const std::string& name, const toml::node& node,
                            const std::vector<SectionDeclaration>& sections, Problems& problems) {
  std::string rule = "unknown section";
  std::vector<std::string> names;
  std::string list;
  for (const SectionDeclaration* section : child_sections(sections, "")) {
    names.push_back(section->name);
    list += (list.empty() ? "" : ", ") + section_header(*section);
  }
  if (const auto near = closest_name(name, names)) {
    rule += "; did you mean " + section_header_of(sections, *near) + "?";
  } else {
    rule += "; the sections are " + list;
  }
  problems.push_back({line_of(node.source()), "[" + name + "]", rule});
}

void report_key_outside_section(const std::string& name, const toml::node& node,
                                const std::vector<SectionDeclaration>& sections,
                                const std::vector<KeyDeclaration>& keys, Problems& problems) {
  std::string rule = "key outside any section";
  for (const KeyDeclaration& key : keys) {
    if (key.name == name) {
      rule += "; did you mean '" + section_header_of(sections, key.section) + " " + key.name + "'?";
      break;
    }
  }
  problems.push_back({line_of(node.source()), name + " = " + node_text(node), rule});
}

// Whether a key or nested section with `condition` belongs in `entry`: yes, no, or unknown when the
// condition key itself was rejected (its own problem is reported; nothing more is said).
enum class Applicability { applies, does_not_apply, unknown };

Applicability applicability(const std::optional<Condition>& condition, const ResolvedValues& entry) {
  if (!condition) return Applicability::applies;
  for (const ResolvedKey& key : entry.keys) {
    if (key.declaration->name != condition->key) continue;
    const std::string* text = std::get_if<std::string>(&key.value);
    if (text == nullptr) return Applicability::unknown;
    const bool is_listed =
        std::find(condition->choices.begin(), condition->choices.end(), *text) != condition->choices.end();
    return is_listed ? Applicability::applies : Applicability::does_not_apply;
  }
  throw std::logic_error("applicability: the condition key '" + condition->key + "' is not in the entry");
}

// `only for kind = "outlet"; this entry has kind = "wall"`
std::string not_applicable_rule(const Condition& condition, const ResolvedValues& entry) {
  std::string allowed;
  for (std::size_t i = 0; i < condition.choices.size(); ++i) {
    allowed += (i == 0                              ? ""
                : i + 1 == condition.choices.size() ? " or "
                                                    : ", ") +
               quote_toml_string(condition.choices[i]);
  }
  return "only for " + condition.key + " = " + allowed + "; this entry has " + condition.key + " = " +
         quote_toml_string(entry.text(entry.section, condition.key));
}

// Converts the written value of `slot`'s key, or reports why it is rejected.
void resolve_written_key(const toml::node& node, int line, const std::string& subject, ResolvedKey& slot,
                         Problems& problems) {
  Conversion conversion = convert(node, *slot.declaration);
  slot.line = line;
  if (conversion.rule.empty()) {
    slot.value = std::move(conversion.value);
  } else {
    problems.push_back({line, subject + " " + slot.declaration->name + " = " + node_text(node), conversion.rule});
  }
}

// Whether an entry's key takes its default from a key outside its own section, which only the whole
// document resolves.
bool defaults_from_document(const KeyDeclaration& key) {
  return !key.default_from.empty() && key.default_from.substr(0, key.default_from.find('.')) != key.section;
}

// Keys the file leaves out: required ones are missing, the others take their default, in declaration
// order so that a default taken from another key sees that key resolved. `where` supplies the defaults
// taken from other keys; `is_applicable` says whether a key belongs here at all.
template <typename IsApplicable, typename LineOfSection>
void resolve_left_out_keys(ResolvedValues& values, const ResolvedValues& where,
                           const std::vector<SectionDeclaration>& sections, IsApplicable is_applicable,
                           LineOfSection line_of_section, Problems& problems) {
  for (ResolvedKey& slot : values.keys) {
    if (slot.line > 0) continue;
    const KeyDeclaration& key = *slot.declaration;
    if (!is_applicable(key)) continue;
    if (key.is_required) {
      const std::string subject = values.label.empty() ? section_header_of(sections, key.section) : values.label;
      problems.push_back({line_of_section(key), subject + " " + key.name,
                          "missing required key (" + type_description(key.type) + in_unit(key) + ")"});
    } else if (!key.default_from.empty()) {
      slot.value = where.find(key.default_from).value;
    } else {
      slot.value = key.default_value;
    }
  }
}

struct Schema {
  const std::vector<SectionDeclaration>& sections;
  const std::vector<KeyDeclaration>& keys;
};

std::vector<ResolvedValues> resolve_entries(const toml::node& node, const SectionDeclaration& section,
                                            const std::string& parent_label, const Schema& schema, Problems& problems);

// One entry of a repeated section: its keys, then the entries of the sections nested in it.
ResolvedValues resolve_entry(const toml::table& table, const SectionDeclaration& section, std::string label,
                             const Schema& schema, Problems& problems) {
  ResolvedValues entry;
  entry.section = section.name;
  entry.label = std::move(label);
  entry.header_line = line_of(table.source());
  for (const KeyDeclaration& key : schema.keys) {
    if (key.section == section.name) entry.keys.push_back({&key, std::monostate{}, 0});
  }
  const std::vector<const SectionDeclaration*> children = child_sections(schema.sections, section.name);
  const auto find_child = [&](std::string_view local_name) -> const SectionDeclaration* {
    for (const SectionDeclaration* child : children) {
      if (local_section_name(child->name) == local_name) return child;
    }
    return nullptr;
  };

  // 1. Names that are neither a key nor a nested section.
  for (const auto& [name_view, node] : table) {
    const std::string name(name_view.str());
    if (find_key(schema.keys, section.name, name) != nullptr || find_child(name) != nullptr) continue;
    problems.push_back({line_of(name_view.source()), entry.label + " " + name,
                        "unknown key" + key_suggestion(schema.sections, schema.keys, section.name, name)});
  }

  // 2. Written keys in declaration order, so that a condition key (kind) is resolved before the keys
  // that depend on it.
  for (ResolvedKey& slot : entry.keys) {
    const KeyDeclaration& key = *slot.declaration;
    const toml::node* node = table.get(key.name);
    if (node == nullptr) continue;
    const int line = line_of(node->source());
    if (applicability(key.applies_when, entry) == Applicability::does_not_apply) {
      slot.line = line;
      problems.push_back({line, entry.label + " " + key.name + " = " + node_text(*node),
                          not_applicable_rule(*key.applies_when, entry)});
      continue;
    }
    resolve_written_key(*node, line, entry.label, slot, problems);
  }

  // 3. Left-out keys, where they apply; those defaulting to a key of a plain section wait for the
  // document (resolve_defaults_from_document).
  resolve_left_out_keys(
      entry, entry, schema.sections,
      [&](const KeyDeclaration& key) {
        return !defaults_from_document(key) && applicability(key.applies_when, entry) == Applicability::applies;
      },
      [&](const KeyDeclaration&) { return entry.header_line; }, problems);

  // 4. Nested repeated sections ([[boundary.segment]] inside a [[boundary]]).
  for (const SectionDeclaration* child : children) {
    const toml::node* node = table.get(local_section_name(child->name));
    if (node == nullptr) continue;
    if (applicability(child->applies_when, entry) == Applicability::does_not_apply) {
      problems.push_back({line_of(node->source()), entry.label + " " + section_header(*child),
                          not_applicable_rule(*child->applies_when, entry)});
      continue;
    }
    for (ResolvedValues& nested : resolve_entries(*node, *child, entry.label, schema, problems)) {
      entry.entries.push_back(std::move(nested));
    }
  }
  return entry;
}

// Left-out keys of the entries (and nested entries) of `values` whose default is a key of a plain
// section ([[species]] restitution defaults to contact.restitution), now that `document` has those.
void resolve_defaults_from_document(ResolvedValues& values, const ResolvedValues& document) {
  for (ResolvedValues& entry : values.entries) {
    for (ResolvedKey& slot : entry.keys) {
      if (slot.line == 0 && defaults_from_document(*slot.declaration) &&
          applicability(slot.declaration->applies_when, entry) == Applicability::applies)
        slot.value = document.find(slot.declaration->default_from).value;
    }
    resolve_defaults_from_document(entry, document);
  }
}

// Every entry of a repeated section, numbered from 1 in file order for the messages.
std::vector<ResolvedValues> resolve_entries(const toml::node& node, const SectionDeclaration& section,
                                            const std::string& parent_label, const Schema& schema, Problems& problems) {
  const std::string header = section_header(section);
  const std::string prefix = parent_label.empty() ? header : parent_label + " " + header;
  const toml::array* array = node.as_array();
  if (array == nullptr || !array->is_array_of_tables()) {
    problems.push_back({line_of(node.source()), prefix,
                        "expected " + header + " entries (an array of tables), got " + node_description(node)});
    return {};
  }
  std::vector<ResolvedValues> entries;
  for (std::size_t i = 0; i < array->size(); ++i) {
    entries.push_back(
        resolve_entry(*array->get(i)->as_table(), section, prefix + " " + std::to_string(i + 1), schema, problems));
  }
  return entries;
}

}  // namespace

ResolvedValues resolve_document(const toml::table& document, const std::vector<SectionDeclaration>& sections,
                                const std::vector<KeyDeclaration>& keys, Problems& problems) {
  const Schema schema{sections, keys};
  // The document holds the keys of the plain top-level sections; repeated sections become entries.
  ResolvedValues resolved;
  for (const KeyDeclaration& key : keys) {
    const SectionDeclaration* section = find_section(sections, key.section);
    if (section != nullptr && !section->is_repeated) resolved.keys.push_back({&key, std::monostate{}, 0});
  }
  const auto slot_of = [&](const KeyDeclaration& key) -> ResolvedKey& {
    for (ResolvedKey& slot : resolved.keys) {
      if (slot.declaration == &key) return slot;
    }
    throw std::logic_error("resolve_document: [" + key.section + "] " + key.name + " has no slot");
  };

  // 1. Every entry of the document: known section and key, right type, inside range or choices.
  for (const auto& [section_key, section_node] : document) {
    const std::string section_name(section_key.str());
    const SectionDeclaration* section = find_section(sections, section_name);
    if (section == nullptr || !parent_section(section_name).empty()) {
      if (section_node.is_table() || section_node.is_array_of_tables()) {
        report_unknown_section(section_name, section_node, sections, problems);
      } else {
        report_key_outside_section(section_name, section_node, sections, keys, problems);
      }
      continue;
    }
    if (section->is_repeated) {
      for (ResolvedValues& entry : resolve_entries(section_node, *section, "", schema, problems)) {
        resolved.entries.push_back(std::move(entry));
      }
      continue;
    }
    const toml::table* table = section_node.as_table();
    if (table == nullptr) {
      problems.push_back(
          {line_of(section_node.source()), section_name + " = " + node_text(section_node),
           "expected the section [" + section_name + "] (a table), got " + node_description(section_node)});
      continue;
    }
    for (const auto& [key_name_view, value_node] : *table) {
      const std::string key_name(key_name_view.str());
      const KeyDeclaration* key = find_key(keys, section_name, key_name);
      if (key == nullptr) {
        problems.push_back({line_of(key_name_view.source()), "[" + section_name + "] " + key_name,
                            "unknown key" + key_suggestion(sections, keys, section_name, key_name)});
        continue;
      }
      resolve_written_key(value_node, line_of(key_name_view.source()), "[" + section_name + "]", slot_of(*key),
                          problems);
    }
  }

  // 2. Keys the document leaves out.
  resolve_left_out_keys(
      resolved, resolved, sections, [](const KeyDeclaration&) { return true; },
      [&](const KeyDeclaration& key) {
        const toml::node* section_node = document.get(key.section);
        return section_node != nullptr ? line_of(section_node->source()) : 0;
      },
      problems);
  resolve_defaults_from_document(resolved, resolved);
  return resolved;
}

}  // namespace freeboard::casefile
