// The flattening and comparison of case_difference.hpp.
#include "casefile/case_difference.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <utility>

#include "casefile/toml_text.hpp"

namespace freeboard::casefile {

namespace {

struct FlatKey {
  std::string key, value;
  std::uint32_t line;  // of the value in its text
};
using FlatKeys = std::vector<FlatKey>;

// The value as the echoed case writes it (reals in their shortest exact form).
std::string value_text(const toml::node& node) {
  if (const auto* real = node.as_floating_point()) return format_toml_real(real->get());
  if (const auto* text = node.as_string()) return quote_toml_string(text->get());
  if (const toml::array* array = node.as_array()) {
    std::string joined;
    for (const toml::node& element : *array) joined += (joined.empty() ? "" : ", ") + value_text(element);
    return "[" + joined + "]";
  }
  std::ostringstream text;
  node.visit([&](const auto& value) { text << toml::toml_formatter(value, toml::format_flags::none); });
  return text.str();
}

// Whether `key` or the section it lies in (its "[section]" or "[[section]]" prefix) is ignored.
bool is_ignored(const std::string& key, const std::vector<std::string>& ignored) {
  return std::any_of(ignored.begin(), ignored.end(), [&](const std::string& entry) {
    return key == entry || (key.rfind(entry + " ", 0) == 0 && entry.back() == ']');
  });
}

// The label of a nested section: "[contact]" at the top, "[[boundary]] 2 [[boundary.segment]] 1" in an entry.
std::string nested_label(const std::string& label, const std::string& section_label) {
  const bool in_entry = label.rfind("[[", 0) == 0;
  return in_entry ? label + " " + section_label : section_label;
}

void flatten(const toml::table& table, const std::string& section, const std::string& label, FlatKeys& keys) {
  for (const auto& [name, node] : table) {
    const std::string dotted = section.empty() ? std::string(name.str()) : section + "." + std::string(name.str());
    if (const toml::table* inner = node.as_table()) {
      flatten(*inner, dotted, nested_label(label, "[" + dotted + "]"), keys);
    } else if (const toml::array* array = node.as_array(); array && array->is_array_of_tables()) {
      for (std::size_t k = 0; k < array->size(); ++k)
        flatten(*array->get(k)->as_table(), dotted, nested_label(label, "[[" + dotted + "]] " + std::to_string(k + 1)),
                keys);
    } else {
      keys.push_back({label.empty() ? std::string(name.str()) : label + " " + std::string(name.str()), value_text(node),
                      node.source().begin.line});
    }
  }
}

FlatKeys flat_keys(const std::string& text) {
  FlatKeys keys;
  flatten(toml::parse(text), "", "", keys);
  // toml++ visits a table's keys in name order; the text's order is the one its reader knows.
  std::stable_sort(keys.begin(), keys.end(), [](const FlatKey& a, const FlatKey& b) { return a.line < b.line; });
  return keys;
}

const std::string* value_of(const FlatKeys& keys, const std::string& key) {
  for (const FlatKey& flat : keys)
    if (flat.key == key) return &flat.value;
  return nullptr;
}

}  // namespace

std::vector<KeyDifference> differing_keys(const std::string& first, const std::string& second,
                                          const std::vector<std::string>& ignored) {
  const FlatKeys a = flat_keys(first), b = flat_keys(second);
  std::vector<KeyDifference> differences;
  const std::string unset = "(not set)";
  for (const auto& [key, value, line] : a) {
    if (is_ignored(key, ignored)) continue;
    const std::string* other = value_of(b, key);
    if (!other || *other != value) differences.push_back({key, value, other ? *other : unset});
  }
  for (const auto& [key, value, line] : b)
    if (!is_ignored(key, ignored) && !value_of(a, key)) differences.push_back({key, unset, value});
  return differences;
}

}  // namespace freeboard::casefile
