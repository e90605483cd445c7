// CaseConfig: the typed, validated contents of a case file, and the functions that produce it.
//
// Plain structs, one per TOML section, holding SI values that have passed every per-key rule (type,
// range, choices) and every cross-field rule (DEM time step against the contact duration, fill box
// inside the domain and large enough for `count` particles, neighbour skin below the diameter, gas cells
// and time step against the particles and the DEM step, boundary sides and inflow segments, patches
// that cover no gas face, the memory estimate against the machine's). Where a
// module has its own settings struct, CaseConfig holds that struct itself: the contact laws
// (dem::ContactParameters), the neighbour list (dem::NeighbourSettings), the gas
// (flow::GasProperties, flow::FlowSettings, flow::BoundarySet), the coupling, the tracers and the
// eruption analysis. Defaults have one source, the member initializers: those of the modules' structs
// and those below (the DEM ones read from a default-constructed dem::DemSettings); the schema
// (case_schema.cpp) reads every default from a default-constructed CaseConfig.
//
// Coordinates: the domain is the box [0, size] with y vertical, x the bed width and z the slab
// thickness (core/axis.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/staggered_grid.hpp"
#include "core/tvd_limiter.hpp"
#include "core/vec3.hpp"
#include "coupling/interphase_exchange.hpp"
#include "dem/contact_law.hpp"
#include "dem/dem_solver.hpp"
#include "dem/filling.hpp"
#include "dem/integrators.hpp"
#include "dem/particle_list.hpp"
#include "dem/species.hpp"
#include "diagnostics/eruption_settings.hpp"
#include "flow/boundary_conditions.hpp"
#include "flow/flow_settings.hpp"
#include "flow/gas_properties.hpp"
#include "scalar/tracer_injection.hpp"
#include "scalar/tracer_settings.hpp"

namespace freeboard::casefile {

// What the case simulates: particles in the gas (the CFD-DEM model) or particles alone.
enum class Model { cfd_dem, dem };

// Case-file spellings of every enum a key chooses, indexed by the enum value: the one table. The
// schema's allowed choices, the reading of a choice (enum_from_name) and its echo (name) all use it.
template <typename Enum>
inline constexpr std::array<std::string_view, 0> spellings = {};
template <>
inline constexpr std::array<std::string_view, 2> spellings<Model> = {"cfd-dem", "dem"};
template <>
inline constexpr std::array<std::string_view, 2> spellings<dem::IntegratorKind> = {"adams-bashforth-3",
                                                                                   "velocity-verlet"};
template <>
inline constexpr std::array<std::string_view, 2> spellings<dem::FillPattern> = {"lattice", "random"};
template <>
inline constexpr std::array<std::string_view, 4> spellings<dem::SizeDistribution> = {"fixed", "normal", "log-normal",
                                                                                     "table"};
template <>
inline constexpr std::array<std::string_view, 2> spellings<dem::FractionBasis> = {"number", "mass"};
template <>
inline constexpr std::array<std::string_view, 2> spellings<dem::ContactLawKind> = {"linear-spring-dashpot",
                                                                                   "hertz-mindlin"};
template <>
inline constexpr std::array<std::string_view, 2> spellings<dem::NormalDamping> = {"calibrated", "continuous"};
template <>
inline constexpr std::array<std::string_view, 2> spellings<flow::EquationOfState> = {"ideal-gas", "incompressible"};
template <>
inline constexpr std::array<std::string_view, 2> spellings<flow::TimeScheme> = {"backward-euler", "bdf2"};
template <>
inline constexpr std::array<std::string_view, 2> spellings<flow::PressureCoupling> = {"simple", "simplec"};
template <>
inline constexpr std::array<std::string_view, 3> spellings<TvdLimiter> = {"upwind", "van-leer", "barton"};
template <>
inline constexpr std::array<std::string_view, 3> spellings<coupling::DragLaw> = {"beetstra", "gidaspow", "di-felice"};
template <>
inline constexpr std::array<std::string_view, 2> spellings<coupling::CouplingMode> = {"two-way", "one-way"};
template <>
inline constexpr std::array<std::string_view, 3> spellings<scalar::TracerIntegrator> = {"ssp-rk3", "heun", "imex"};
template <>
inline constexpr std::array<std::string_view, 3> spellings<flow::LinearSolverKind> = {"automatic", "direct",
                                                                                      "iterative"};
template <>
inline constexpr std::array<std::string_view, 4> spellings<flow::BoundaryKind> = {"wall", "inflow", "outlet",
                                                                                  "periodic"};
template <>
inline constexpr std::array<std::string_view, 2> spellings<flow::WallSlip> = {"no-slip", "free-slip"};
// Indexed by 2 * axis + side (flow::Side: low = 0, high = 1).
inline constexpr std::array<std::string_view, 6> boundary_side_names = {"x-low",  "x-high", "y-low",
                                                                        "y-high", "z-low",  "z-high"};

// The case-file name of an enum value.
template <typename Enum>
requires std::is_enum_v<Enum>
constexpr std::string_view name(Enum value) {
  static_assert(spellings<Enum>.size() > 0, "an enum a key chooses needs its spellings");
  return spellings<Enum>[static_cast<std::size_t>(value)];
}
constexpr std::string_view side_name(Axis axis, flow::Side side) {
  return boundary_side_names[2 * static_cast<int>(axis) + static_cast<int>(side)];
}

// The enum value a case-file name stands for; a name not in the table is a programming error (the
// schema has already checked the choice).
template <typename Enum>
Enum enum_from_name(std::string_view text) {
  const auto& names = spellings<Enum>;
  const auto found = std::find(names.begin(), names.end(), text);
  if (found == names.end()) throw std::logic_error("'" + std::string(text) + "' is not a declared choice");
  return static_cast<Enum>(found - names.begin());
}

struct RunConfig {
  double end_time = 0.1;                            // simulated time span [s]
  double time_step = dem::DemSettings{}.time_step;  // DEM time step [s]
  Model model = Model::cfd_dem;
  dem::IntegratorKind integrator = dem::DemSettings{}.integrator;
  bool force_time_step = false;  // accept a time step above t_c/10
  std::int64_t seed = 1;         // random number seed for fill and jitter
  friend bool operator==(const RunConfig&, const RunConfig&) = default;
};

struct DomainConfig {
  Vec3 size = dem::DemSettings{}.domain_size;  // box edge lengths [m]
  Vec3 gravity = dem::DemSettings{}.gravity;   // gravitational acceleration [m/s^2]
  bool lid = dem::DemSettings{}.lid;           // a wall at the top (y = size[y])
  friend bool operator==(const DomainConfig&, const DomainConfig&) = default;
};

// The particles and how the initial bed is made: filled (dem/filling.hpp) with one kind of particle
// (count, diameter, density) or with the [[species]] entries, or stated particle by particle
// ([[particle]] entries or `file`), or a saved bed. Whatever the source, the particles whose centres
// lie in the freeze box are held fixed.
struct ParticlesConfig {
  std::int64_t count = 20000;
  double diameter = 1.2e-3;               // [m]
  double density = 2600.0;                // solid density [kg/m^3]
  std::string initial_bed;                // path of a saved bed file; empty means fill the box
  std::string file;                       // CSV or HDF5 list of particles (io/particle_list_file.hpp); empty: none
  Vec3 freeze_box_min{};                  // [m]; the default empty box freezes none
  Vec3 freeze_box_max{};                  // [m]
  std::vector<dem::Species> species;      // [[species]] entries, in file order (species index = place)
  std::vector<dem::ListedParticle> list;  // [[particle]] entries, in file order
  dem::FillPattern fill = dem::FillPattern::lattice;
  Vec3 fill_box_min{};                      // [m]
  Vec3 fill_box_max = DomainConfig{}.size;  // [m]; the case file's default is its domain.size
  double fill_jitter = 0.1;                 // lattice gap and random offset as a fraction of the diameter [-]
  friend bool operator==(const ParticlesConfig&, const ParticlesConfig&) = default;
};

struct OutputConfig {
  double snapshot_interval = 0.01;   // [s]; 0 = final state only
  double checkpoint_interval = 0.1;  // [s]; 0 = at the end and on a stop only
  double gas_frame_interval = 0.0;   // [s]; 0 = no gas frames
  std::string directory = "output";
  bool particle_forces = false;  // contact, drag and pressure-gradient force datasets in each snapshot
  friend bool operator==(const OutputConfig&, const OutputConfig&) = default;
};

// One gas probe: a named point whose cell values probe_points.csv traces.
struct PointProbeConfig {
  std::string name;
  Vec3 position{};  // [m]
  friend bool operator==(const PointProbeConfig&, const PointProbeConfig&) = default;
};

// The probes of a run: particles followed by id ([[particle_probe]]) and gas points ([[point_probe]]),
// written every `interval` (run/probe_writer.hpp).
struct ProbesConfig {
  double interval = 0.0;                   // [s]; 0 = every time-loop step
  std::vector<std::int64_t> particle_ids;  // [[particle_probe]] entries, in file order
  std::vector<PointProbeConfig> points;    // [[point_probe]] entries, in file order
  bool has_probes() const { return !particle_ids.empty() || !points.empty(); }
  friend bool operator==(const ProbesConfig&, const ProbesConfig&) = default;
};

struct AveragesConfig {
  double start_time = 1e4;  // [s]; averaging starts after it; 1e4 = never
  friend bool operator==(const AveragesConfig&, const AveragesConfig&) = default;
};

struct BubblesConfig {
  double interval = 0.0;   // [s] between frames; 0 = off
  double threshold = 0.8;  // void fraction [-]
  friend bool operator==(const BubblesConfig&, const BubblesConfig&) = default;
};

// The eruption and release-pattern analysis: its thresholds (diagnostics/eruption_settings.hpp) and
// which tracer it follows (empty: the first).
struct EruptionsConfig {
  diagnostics::EruptionSettings settings;
  std::string tracer;
  bool on_the_fly = false;      // analyse at every gas frame of the run (analyse/eruption_monitor.hpp)
  std::int64_t stop_after = 0;  // end the run once the on-the-fly analysis has this many eruptions; 0: never
  friend bool operator==(const EruptionsConfig&, const EruptionsConfig&) = default;
};

// The gas grid and the numerics of the gas solver.
struct FlowConfig {
  Index3 cells{61, 148, 1};       // gas cells along x, y, z; z = 1 is the pseudo-2D slab
  double time_step = 1e-4;        // gas time step [s], a whole number of DEM steps
  Vec3 initial_velocity{};        // gas velocity u of the interior faces at the start [m/s]
  double initial_pressure = 0.0;  // uniform pressure of the interior cells at the start [Pa]; 0: hydrostatic
  flow::FlowSettings settings;
  friend bool operator==(const FlowConfig&, const FlowConfig&) = default;
};

// One passive tracer: its name (used in output dataset names), molecular diffusivity, initial mass
// fraction everywhere, and the patches of inflow sides through which it enters.
struct TracerConfig {
  std::string name;
  double diffusivity = 1.1e-5;         // [m^2/s]
  double initial_mass_fraction = 0.0;  // [-]
  std::vector<scalar::TracerInjection> injections;
  friend bool operator==(const TracerConfig&, const TracerConfig&) = default;
};

struct CaseConfig {
  std::string source_path;    // the file (or name) the case was read from
  std::string resolved_text;  // TOML text of every resolved value, stored in the output files
  RunConfig run;
  DomainConfig domain;
  flow::GasProperties gas;
  FlowConfig flow;
  coupling::CouplingSettings coupling;
  // Every side: the [[boundary]] entries of the file over the default set (default_boundaries.hpp).
  flow::BoundarySet boundaries;
  scalar::TracerSettings tracer_settings;  // [tracers]
  std::vector<TracerConfig> tracers;       // [[tracer]] entries, in file order
  ParticlesConfig particles;
  // [contact]: the stiffnesses, tangential damping, limit_force, law, damping, moduli, impact speed
  // and rolling friction are shared; restitution and friction are particle_contact's,
  // wall_restitution and wall_friction wall_contact's.
  dem::ContactParameters particle_contact;
  dem::ContactParameters wall_contact;
  double overlap_limit = dem::DemSettings{}.overlap_limit;  // [contact] overlap_limit [-]
  dem::NeighbourSettings neighbour;
  OutputConfig output;
  ProbesConfig probes;
  AveragesConfig averages;
  BubblesConfig bubbles;
  EruptionsConfig eruptions;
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

// The key table of src/casefile/README.md, in Markdown: one row per declared key (section, key, type,
// default, range or choices, unit, help), sections in declaration order; `freeboard defaults --markdown`
// prints it.
std::string key_table_markdown();

}  // namespace freeboard::casefile
