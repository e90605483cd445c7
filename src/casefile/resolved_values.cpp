// Look-up of resolved values by section and key name (see resolved_values.hpp).
#include "casefile/resolved_values.hpp"

#include <stdexcept>

namespace freeboard::casefile {

namespace {

template <typename T>
const T& get_as(const ResolvedKey& key) {
  const T* value = std::get_if<T>(&key.value);
  if (value == nullptr) {
    throw std::logic_error("ResolvedValues: [" + key.declaration->section + "] " + key.declaration->name +
                           " is unresolved or of another type");
  }
  return *value;
}

}  // namespace

std::vector<const ResolvedValues*> ResolvedValues::entries_of(std::string_view section) const {
  std::vector<const ResolvedValues*> found;
  for (const ResolvedValues& entry : entries) {
    if (entry.section == section) found.push_back(&entry);
  }
  return found;
}

const ResolvedKey& ResolvedValues::find(std::string_view section, std::string_view name) const {
  for (const ResolvedKey& key : keys) {
    if (key.declaration->section == section && key.declaration->name == name) return key;
  }
  throw std::logic_error("ResolvedValues: no declared key [" + std::string(section) + "] " + std::string(name));
}

const ResolvedKey& ResolvedValues::find(std::string_view dotted_name) const {
  const std::size_t dot = dotted_name.find('.');
  if (dot == std::string_view::npos)
    throw std::logic_error("ResolvedValues: '" + std::string(dotted_name) + "' has no section");
  return find(dotted_name.substr(0, dot), dotted_name.substr(dot + 1));
}

double ResolvedValues::real(std::string_view section, std::string_view name) const {
  return get_as<double>(find(section, name));
}
std::int64_t ResolvedValues::integer(std::string_view section, std::string_view name) const {
  return get_as<std::int64_t>(find(section, name));
}
bool ResolvedValues::boolean(std::string_view section, std::string_view name) const {
  return get_as<bool>(find(section, name));
}
const std::string& ResolvedValues::text(std::string_view section, std::string_view name) const {
  return get_as<std::string>(find(section, name));
}
Vec3 ResolvedValues::vector(std::string_view section, std::string_view name) const {
  return get_as<Vec3>(find(section, name));
}
Index3 ResolvedValues::integer_vector(std::string_view section, std::string_view name) const {
  return get_as<Index3>(find(section, name));
}

const std::vector<double>& ResolvedValues::real_list(std::string_view section, std::string_view name) const {
  return get_as<std::vector<double>>(find(section, name));
}
bool ResolvedValues::has_value(std::string_view section, std::string_view name) const {
  return !std::holds_alternative<std::monostate>(find(section, name).value);
}
int ResolvedValues::line(std::string_view section, std::string_view name) const { return find(section, name).line; }

}  // namespace freeboard::casefile
