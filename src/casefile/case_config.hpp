// CaseConfig: the typed, validated contents of a case file, and the functions that produce it.
//
// Plain structs, one per TOML section, holding SI values that have passed every per-key rule (type,
// range, choices) and every cross-field rule (DEM time step against the contact duration, fill box
// inside the domain and large enough for `count` particles, neighbour skin below the diameter). The
// keys, their defaults, ranges, units and help live in one declaration list (casefile/case_schema.cpp);
// this header holds no defaults of its own so that the two cannot drift apart.
//
// Coordinates: the domain is the box [0, size] with y vertical, x the bed width and z the slab
// thickness (core/axis.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/vec3.hpp"

namespace freeboard::casefile {

enum class Integrator { adams_bashforth_3, velocity_verlet };
enum class FillPattern { lattice, random };

// Case-file spellings, indexed by the enum value; the schema's allowed choices are built from these.
inline constexpr std::array<std::string_view, 2> integrator_names = {"adams-bashforth-3", "velocity-verlet"};
inline constexpr std::array<std::string_view, 2> fill_pattern_names = {"lattice", "random"};

constexpr std::string_view name(Integrator integrator) { return integrator_names[static_cast<int>(integrator)]; }
constexpr std::string_view name(FillPattern fill) { return fill_pattern_names[static_cast<int>(fill)]; }

struct RunConfig {
  double end_time;         // simulated time span [s]
  double time_step;        // DEM time step [s]
  Integrator integrator;
  bool force_time_step;    // accept a time step above t_c/10
  std::int64_t seed;       // random number seed for fill and jitter
  friend bool operator==(const RunConfig&, const RunConfig&) = default;
};

struct DomainConfig {
  Vec3 size;               // box edge lengths [m]
  Vec3 gravity;            // gravitational acceleration [m/s^2]
  bool lid;                // a wall at the top (y = size[y])
  friend bool operator==(const DomainConfig&, const DomainConfig&) = default;
};

struct ParticlesConfig {
  std::int64_t count;
  double diameter;         // [m]
  double density;          // solid density [kg/m^3]
  std::string initial_bed; // path of a saved bed file; empty means fill the box
  FillPattern fill;
  Vec3 fill_box_min;       // [m]
  Vec3 fill_box_max;       // [m]
  double fill_jitter;      // lattice gap and random offset as a fraction of the diameter [-]
  friend bool operator==(const ParticlesConfig&, const ParticlesConfig&) = default;
};

struct ContactConfig {
  double normal_stiffness;          // k_n [N/m]
  double tangential_stiffness;      // k_t [N/m]
  double restitution;               // particle-particle e [-]
  double friction;                  // particle-particle Coulomb coefficient [-]
  double tangential_damping_ratio;  // eta_t / eta_n [-]
  double wall_restitution;          // [-]
  double wall_friction;             // [-]
  bool limit_force;                 // clip attractive normal force at the end of a contact
  friend bool operator==(const ContactConfig&, const ContactConfig&) = default;
};

struct NeighbourConfig {
  double skin;                  // Verlet list skin distance [m]
  std::int64_t sort_interval;   // steps between re-sorts by cell; 0 = never
  friend bool operator==(const NeighbourConfig&, const NeighbourConfig&) = default;
};

struct OutputConfig {
  double snapshot_interval;     // [s]; 0 = final state only
  std::string directory;
  friend bool operator==(const OutputConfig&, const OutputConfig&) = default;
};

struct CaseConfig {
  std::string source_path;      // the file (or name) the case was read from
  std::string resolved_text;    // TOML text of every resolved value, stored in the output files
  RunConfig run;
  DomainConfig domain;
  ParticlesConfig particles;
  ContactConfig contact;
  NeighbourConfig neighbour;
  OutputConfig output;
  friend bool operator==(const CaseConfig&, const CaseConfig&) = default;
};

// Reads and validates a case file. Throws CaseError listing every problem found, one per line, each
// naming the file, line, key, value and rule; a missing file or a TOML syntax error is also a CaseError.
CaseConfig read_case_file(const std::string& path);

// As read_case_file, from TOML text; `source_name` stands in for the file name in messages.
CaseConfig read_case_text(const std::string& text, const std::string& source_name);

// A TOML case file with every key at its default, each preceded by its help, unit, range and default.
// It parses back to the default CaseConfig.
std::string defaults_template();

}  // namespace freeboard::casefile
