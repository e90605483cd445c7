// Particle list files (see particle_list_file.hpp).
#include "io/particle_list_file.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/hdf5_file.hpp"

namespace freeboard::io {

namespace {

constexpr std::size_t most_problems = 20;

// The columns of a row, in the order of `column_names`.
enum Column { x, y, z, diameter, density, vx, vy, vz, wx, wy, wz, species, frozen, n_columns };
constexpr std::array<const char*, n_columns> column_names = {"x",  "y",  "z",  "diameter", "density", "vx",    "vy",
                                                             "vz", "wx", "wy", "wz",       "species", "frozen"};

// The shortest text that reads back to `value`.
std::string shortest(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Collects the problems of one file; `where` is "file:line" or "file, row n".
struct Findings {
  std::filesystem::path path;
  std::vector<std::string> problems;
  void add(const std::string& where, const std::string& what) {
    if (problems.size() < most_problems) problems.push_back(where + ": " + what);
    else if (problems.size() == most_problems) problems.push_back("(further problems not shown)");
  }
  void throw_if_any() const {
    if (problems.empty()) return;
    std::string text;
    for (const std::string& problem : problems) text += (text.empty() ? "" : "\n") + problem;
    throw CaseError(text);
  }
};

// The checks of one particle, whatever the file's form; `name` gives the column or dataset of a value.
template <class Name>
void check_particle(const dem::ListedParticle& p, const ParticleListRules& rules, const std::string& where, Name name,
                    Findings& findings) {
  if (!(std::isfinite(p.diameter) && p.diameter > 0.0 && p.diameter <= 1.0))
    findings.add(where, name(diameter) + " = " + shortest(p.diameter) + ": must be a finite number in (0, 1] m");
  if (!(std::isfinite(p.density) && p.density > 0.0 && p.density <= 1e5))
    findings.add(where,
                 name(density) + " = " + shortest(p.density) + ": must be a finite number in (0, 100000] kg/m^3");
  const double radius = std::isfinite(p.diameter) && p.diameter > 0.0 ? 0.5 * p.diameter : 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double value = p.position[axis], upper = rules.domain_size[axis] - radius;
    if (!(value >= radius && value <= upper))
      findings.add(where, name(Column(x + axis)) + " = " + shortest(value) +
                              ": the sphere must lie inside the domain, [" + shortest(radius) + ", " + shortest(upper) +
                              "] m");
    if (!std::isfinite(p.velocity[axis]))
      findings.add(where, name(Column(vx + axis)) + " = " + shortest(p.velocity[axis]) + ": must be finite");
    if (!std::isfinite(p.angular_velocity[axis]))
      findings.add(where, name(Column(wx + axis)) + " = " + shortest(p.angular_velocity[axis]) + ": must be finite");
  }
  if (p.species >= rules.n_species)
    findings.add(where, name(species) + " = " + std::to_string(p.species) + ": must be below the number of species, " +
                            std::to_string(rules.n_species));
}

std::string trimmed(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return "";
  const std::size_t last = text.find_last_not_of(" \t\r");
  return std::string(text.substr(first, last - first + 1));
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trimmed(std::string_view(line).substr(start, comma - start)));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

std::optional<double> parse_number(const std::string& field) {
  double value = 0.0;
  const char* end = field.data() + field.size();
  const auto [last, error] = std::from_chars(field.data(), end, value);
  if (error != std::errc() || last != end || field.empty()) return std::nullopt;
  return value;
}

// Where each column is in the header, or -1; reports unknown, repeated and missing columns.
std::array<int, n_columns> header_columns(const std::string& header, const std::string& where, Findings& findings) {
  std::array<int, n_columns> place;
  place.fill(-1);
  const std::vector<std::string> names = split_fields(header);
  for (std::size_t k = 0; k < names.size(); ++k) {
    int column = -1;
    for (int c = 0; c < n_columns; ++c)
      if (names[k] == column_names[c]) column = c;
    if (column < 0) findings.add(where, "unknown column '" + names[k] + "'");
    else if (place[column] >= 0) findings.add(where, "column '" + names[k] + "' given twice");
    else place[column] = int(k);
  }
  for (const Column required : {x, y, z, diameter})
    if (place[required] < 0) findings.add(where, "missing the column '" + std::string(column_names[required]) + "'");
  return place;
}

// One data line into a particle; false (with the problems reported) when a field is not a number.
bool parse_row(const std::vector<std::string>& fields, const std::array<int, n_columns>& place,
               const ParticleListRules& rules, const std::string& where, Findings& findings,
               dem::ListedParticle& particle) {
  std::array<double, n_columns> values{};
  values[density] = rules.default_density;
  bool is_valid = true;
  for (int c = 0; c < n_columns; ++c) {
    if (place[c] < 0) continue;
    if (std::size_t(place[c]) >= fields.size()) {
      findings.add(where, "column '" + std::string(column_names[c]) + "' is missing from the row");
      is_valid = false;
      continue;
    }
    const std::optional<double> number = parse_number(fields[std::size_t(place[c])]);
    if (!number) {
      findings.add(where, std::string(column_names[c]) + " = '" + fields[std::size_t(place[c])] + "': not a number");
      is_valid = false;
    } else {
      values[c] = *number;
    }
  }
  if (!(values[species] >= 0.0 && values[species] <= 65535.0 && values[species] == std::floor(values[species]))) {
    findings.add(where, "species = " + shortest(values[species]) + ": must be a whole number in [0, 65535]");
    is_valid = false;
  }
  if (!(values[frozen] == 0.0 || values[frozen] == 1.0)) {
    findings.add(where, "frozen = " + shortest(values[frozen]) + ": must be 0 or 1");
    is_valid = false;
  }
  particle.position = {{values[x], values[y], values[z]}};
  particle.velocity = {{values[vx], values[vy], values[vz]}};
  particle.angular_velocity = {{values[wx], values[wy], values[wz]}};
  particle.diameter = values[diameter];
  particle.density = values[density];
  particle.species = std::uint16_t(is_valid ? values[species] : 0.0);
  particle.frozen = values[frozen] == 1.0;
  return is_valid;
}

std::vector<dem::ListedParticle> read_csv(const std::filesystem::path& path, const ParticleListRules& rules) {
  std::ifstream file(path);
  FREEBOARD_CHECK(file.is_open(), CaseError, path.string() << ": cannot open the particle file (particles.file)");
  Findings findings{path, {}};
  std::vector<dem::ListedParticle> particles;
  std::optional<std::array<int, n_columns>> place;
  std::string line;
  for (int number = 1; std::getline(file, line); ++number) {
    const std::string content = trimmed(line);
    if (content.empty() || content.front() == '#') continue;
    const std::string where = path.string() + ":" + std::to_string(number);
    if (!place) {
      place = header_columns(content, where, findings);
      if (!findings.problems.empty()) break;
      continue;
    }
    dem::ListedParticle particle;
    if (parse_row(split_fields(content), *place, rules, where, findings, particle))
      check_particle(
          particle, rules, where, [](Column c) { return std::string(column_names[c]); }, findings);
    particles.push_back(particle);
  }
  if (!place) findings.add(path.string(), "no header line naming the columns (x, y, z, diameter, ...)");
  findings.throw_if_any();
  return particles;
}

std::vector<dem::ListedParticle> read_hdf5(const std::filesystem::path& path, const ParticleListRules& rules) {
  const File file = File::open_read_only(path);
  const Group group = file.root().open_group("particles");
  const std::vector<Vec3> position = read_vec3_dataset(group, "position");
  const std::size_t n = position.size();
  const auto rows = [&](const std::string& name, auto read, auto fallback) {
    if (!group.has(name)) return decltype(read(group, name))(n, fallback);
    auto values = read(group, name);
    FREEBOARD_CHECK(values.size() == n, CaseError,
                    group.describe(name) << " has " << values.size() << " rows, /particles/position has " << n);
    return values;
  };
  FREEBOARD_CHECK(group.has("diameter"), CaseError, group.describe("diameter") << " is missing (particles.file)");
  const std::vector<double> diameters = rows("diameter", read_double_dataset, 0.0);
  const std::vector<double> densities = rows("density", read_double_dataset, rules.default_density);
  const std::vector<Vec3> velocities = rows("velocity", read_vec3_dataset, Vec3{});
  const std::vector<Vec3> spins = rows("angular_velocity", read_vec3_dataset, Vec3{});
  const std::vector<std::uint16_t> species = rows("species", read_uint16_dataset, std::uint16_t{0});
  const std::vector<std::uint16_t> frozen = rows("frozen", read_uint16_dataset, std::uint16_t{0});
  const std::array<const char*, n_columns> datasets = {"position[0]",
                                                       "position[1]",
                                                       "position[2]",
                                                       "diameter",
                                                       "density",
                                                       "velocity[0]",
                                                       "velocity[1]",
                                                       "velocity[2]",
                                                       "angular_velocity[0]",
                                                       "angular_velocity[1]",
                                                       "angular_velocity[2]",
                                                       "species",
                                                       "frozen"};
  Findings findings{path, {}};
  std::vector<dem::ListedParticle> particles(n);
  for (std::size_t i = 0; i < n; ++i) {
    particles[i] = {position[i], velocities[i], spins[i], diameters[i], densities[i], species[i], frozen[i] != 0};
    const std::string where = path.string() + ", row " + std::to_string(i + 1);
    if (frozen[i] > 1) findings.add(where, "/particles/frozen = " + std::to_string(frozen[i]) + ": must be 0 or 1");
    check_particle(
        particles[i], rules, where, [&](Column c) { return "/particles/" + std::string(datasets[c]); }, findings);
  }
  findings.throw_if_any();
  return particles;
}

}  // namespace

std::vector<dem::ListedParticle> read_particle_list(const std::filesystem::path& path, const ParticleListRules& rules) {
  if (path.extension() == ".csv") return read_csv(path, rules);
  try {
    return read_hdf5(path, rules);
  } catch (const IoError& error) {
    // A file that is not the HDF5 layout above is bad input of the case, like a bad CSV row.
    throw CaseError(path.string() + ": not a particle list (particles.file): " + error.what());
  }
}

}  // namespace freeboard::io
