// Reading a case file: TOML syntax, per-key rules, typed config, cross-field rules, echo.
//
// The public entry points of casefile (declared in case_config.hpp). Problems of one stage are all
// reported together; a later stage runs only when the earlier ones passed, because its rules need
// well-formed values (the time-step rule needs a valid stiffness, for example).
#include <toml++/toml.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "casefile/boundary_entries.hpp"
#include "casefile/build_config.hpp"
#include "casefile/case_config.hpp"
#include "casefile/case_schema.hpp"
#include "casefile/case_text.hpp"
#include "casefile/cross_checks.hpp"
#include "casefile/default_boundaries.hpp"
#include "casefile/problems.hpp"
#include "casefile/resolve_document.hpp"
#include "core/error.hpp"

namespace freeboard::casefile {

CaseConfig read_case_file(const std::string& path) {
  std::error_code ignored;
  FREEBOARD_CHECK(!std::filesystem::is_directory(path, ignored), CaseError,
                  path << ": cannot read the case file: it is a directory");
  std::ifstream file(path, std::ios::binary);
  FREEBOARD_CHECK(file.is_open(), CaseError, path << ": cannot open the case file: " << std::strerror(errno));
  std::ostringstream contents;
  contents << file.rdbuf();
  FREEBOARD_CHECK(!file.bad(), CaseError, path << ": cannot read the case file: " << std::strerror(errno));
  return read_case_text(contents.str(), path);
}

CaseConfig read_case_text(const std::string& text, const std::string& source_name) {
  // 1. TOML syntax.
  toml::table document;
  try {
    document = toml::parse(std::string_view(text), std::string_view(source_name));
  } catch (const toml::parse_error& error) {
    throw CaseError(source_name + ":" + std::to_string(error.source().begin.line) + ":" +
                    std::to_string(error.source().begin.column) +
                    ": TOML syntax error: " + std::string(error.description()));
  }

  // 2. Per-key rules and defaults.
  Problems problems;
  const ResolvedValues values = resolve_document(document, case_sections(), case_keys(), problems);
  throw_if_any(problems, source_name);

  // 3. Typed config and the rules that relate keys.
  CaseConfig config = build_config(values);
  check_cross_fields(config, values, problems);
  throw_if_any(problems, source_name);

  // 4. The echo: every key, and all six sides, including those the default set supplies.
  ResolvedValues echoed = values;
  echoed.entries = boundary_entries(config.boundaries, case_keys());
  for (const char* section : {"tracer", "particle_probe", "point_probe", "species", "particle"})
    for (const ResolvedValues* entry : values.entries_of(section)) echoed.entries.push_back(*entry);
  config.source_path = source_name;
  config.resolved_text = case_text(echoed, case_sections(), TextStyle::echo);
  return config;
}

std::string defaults_template() {
  Problems missing_required_keys;
  ResolvedValues defaults = resolve_document(toml::table{}, case_sections(), case_keys(), missing_required_keys);
  // A required key has no default; the template shows its example value instead.
  for (ResolvedKey& key : defaults.keys) {
    if (key.declaration->is_required) key.value = key.declaration->default_value;
  }
  defaults.entries = boundary_entries(default_boundaries(defaults.vector("domain", "size")), case_keys());
  // An example tracer through the reference bed's orifice, example probes, two species that between
  // them use every species key, and a frozen target particle, from the declarations' example values.
  const toml::table example = toml::parse(R"([[tracer]]
name = "orifice_gas"
[[tracer.injection]]
from = [0.09513, 0.0, 0.0]
to = [0.10497, 0.0, 0.0096]
[[particle_probe]]
id = 0
[[point_probe]]
name = "plenum"
position = [0.1, 0.05, 0.0048]
[[species]]
distribution = "normal"
diameter = 1.2e-3
standard_deviation = 0.1e-3
minimum_diameter = 0.9e-3
maximum_diameter = 1.5e-3
density = 2600.0
mass_fraction = 0.5
[[species]]
distribution = "table"
diameters = [0.8e-3, 1.0e-3]
fractions = [0.4, 0.6]
fraction_basis = "mass"
density = 2500.0
mass_fraction = 0.5
[[particle]]
position = [0.1, 0.05, 0.0048]
diameter = 5.0e-3
density = 7800.0
frozen = true
)");
  Problems example_problems;
  const ResolvedValues example_values = resolve_document(example, case_sections(), case_keys(), example_problems);
  for (const char* section : {"tracer", "particle_probe", "point_probe", "species", "particle"})
    for (const ResolvedValues* entry : example_values.entries_of(section)) defaults.entries.push_back(*entry);
  return case_text(defaults, case_sections(), TextStyle::commented_template);
}

}  // namespace freeboard::casefile
