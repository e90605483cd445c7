// One path from the case file to the modules' settings: the spellings of every choice, one source of
// defaults, and the README key table generated from the schema.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "casefile/case_config.hpp"
#include "casefile/case_schema.hpp"
#include "casefile/default_boundaries.hpp"
#include "dem/dem_solver.hpp"

using namespace freeboard;
using namespace freeboard::casefile;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("every choice of every bound key round-trips through its member", "[unit][casefile]") {
  int n_choice_keys = 0;
  for (const KeyDeclaration& key : case_keys()) {
    if (key.type != ValueType::choice || !key.member.store) continue;
    ++n_choice_keys;
    for (const std::string& choice : key.choices) {
      INFO(key.section << "." << key.name << " = " << choice);
      CaseConfig config;
      key.member.store(config, Value(choice));
      CHECK(std::get<std::string>(key.member.load(config)) == choice);
    }
  }
  CHECK(n_choice_keys == 14);  // run 2, gas 1, flow 4, coupling 2, tracers 2, particles 1, contact 2
}

TEST_CASE("the boundary spellings round-trip", "[unit][casefile]") {
  for (const std::string_view kind : spellings<flow::BoundaryKind>)
    CHECK(name(enum_from_name<flow::BoundaryKind>(kind)) == kind);
  for (const std::string_view slip : spellings<flow::WallSlip>)
    CHECK(name(enum_from_name<flow::WallSlip>(slip)) == slip);
  CHECK_THROWS_AS(enum_from_name<flow::WallSlip>("sticky"), std::logic_error);
}

TEST_CASE("a choice written in a case reaches the DEM enum and is echoed as written", "[unit][casefile]") {
  for (const std::string_view integrator : spellings<dem::IntegratorKind>) {
    for (const std::string_view fill : spellings<dem::FillPattern>) {
      const std::string text = "[run]\nintegrator = \"" + std::string(integrator) + "\"\n[particles]\nfill = \"" +
                               std::string(fill) + "\"\ncount = 100\n";
      const CaseConfig config = read_case_text(text, "choices.toml");
      CHECK(name(config.run.integrator) == integrator);
      CHECK(name(config.particles.fill) == fill);
      CHECK_THAT(config.resolved_text, Catch::Matchers::Contains("integrator = \"" + std::string(integrator) + "\""));
      CHECK_THAT(config.resolved_text, Catch::Matchers::Contains("fill = \"" + std::string(fill) + "\""));
    }
  }
}

TEST_CASE("an empty case resolves to the default-constructed settings structs", "[unit][casefile]") {
  // One source of defaults: the member initializers. The boundaries follow the domain size
  // (default_boundaries.cpp), not a member initializer.
  const CaseConfig resolved = read_case_text("", "empty.toml");
  CaseConfig expected;
  expected.source_path = resolved.source_path;
  expected.resolved_text = resolved.resolved_text;
  expected.boundaries = default_boundaries(expected.domain.size);
  CHECK(resolved == expected);

  // The DEM engine's own defaults are the case's.
  const dem::DemSettings from_case{resolved.particle_contact, resolved.wall_contact, resolved.domain.size,
                                   resolved.domain.gravity,   resolved.domain.lid,   resolved.run.time_step,
                                   resolved.run.integrator,   resolved.neighbour};
  CHECK(from_case == dem::DemSettings{});
}

TEST_CASE("every key of a plain section is bound to a member", "[unit][casefile]") {
  for (const KeyDeclaration& key : case_keys()) {
    const auto& sections = case_sections();
    const auto section = std::find_if(sections.begin(), sections.end(),
                                      [&](const SectionDeclaration& declared) { return declared.name == key.section; });
    REQUIRE(section != sections.end());
    const bool is_repeated = section->is_repeated;
    INFO(key.section << "." << key.name);
    CHECK(static_cast<bool>(key.member.store) != is_repeated);
  }
}

TEST_CASE("the contact keys fill the particle and wall contact laws", "[unit][casefile]") {
  const CaseConfig config = read_case_text(R"([contact]
normal_stiffness = 2000
tangential_stiffness = 700
restitution = 0.9
friction = 0.2
tangential_damping_ratio = 0.4
wall_restitution = 0.8
wall_friction = 0.1
limit_force = true
)",
                                           "contact.toml");
  // normal_stiffness, tangential_stiffness, restitution, friction, tangential_damping_ratio, limit_force
  CHECK(config.particle_contact == dem::ContactParameters{2000.0, 700.0, 0.9, 0.2, 0.4, true});
  CHECK(config.wall_contact == dem::ContactParameters{2000.0, 700.0, 0.8, 0.1, 0.4, true});
}

TEST_CASE("the README key table is the one the schema generates", "[unit][casefile]") {
  const std::string readme = read_text(std::string(FREEBOARD_SOURCE_DIR) + "/src/casefile/README.md");
  REQUIRE_FALSE(readme.empty());
  const std::string table = key_table_markdown();
  const std::string header = table.substr(0, table.find('\n') + 1);
  const std::size_t start = readme.find(header);
  REQUIRE(start != std::string::npos);
  std::istringstream committed(readme.substr(start));
  std::istringstream generated(table);
  std::string committed_line, generated_line;
  int line = 0;
  while (std::getline(generated, generated_line)) {
    ++line;
    const bool has_line = static_cast<bool>(std::getline(committed, committed_line));
    if (!has_line) committed_line.clear();
    INFO("src/casefile/README.md key table row "
         << line
         << " differs from the schema; regenerate the table with "
            "`freeboard defaults --markdown` and paste it over the old one\n  README: "
         << (has_line ? committed_line : "(end)") << "\n  schema: " << generated_line);
    REQUIRE(committed_line == generated_line);
  }
  // The table ends where the schema's does.
  const bool has_more = static_cast<bool>(std::getline(committed, committed_line));
  INFO("src/casefile/README.md key table has a row the schema lacks: "
       << committed_line << "; regenerate it with `freeboard defaults --markdown`");
  CHECK((!has_more || committed_line.rfind("|", 0) != 0));
}
