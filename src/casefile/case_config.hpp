// CaseConfig: the typed, validated contents of a case file, and the functions that produce it.
//
// Plain structs, one per TOML section, holding SI values that have passed every per-key rule (type,
// range, choices) and every cross-field rule (DEM time step against the contact duration, fill box
// inside the domain and large enough for `count` particles, neighbour skin below the diameter, gas cells
// and time step against the particles and the DEM step, boundary sides and inflow segments). The keys,
// their defaults, ranges, units and help live in one declaration list (casefile/case_schema.cpp); this
// header holds no defaults of its own so that the two cannot drift apart. The gas phase is described
// with the flow module's own structs (flow/gas_properties.hpp, flow/flow_settings.hpp,
// flow/boundary_conditions.hpp), whose member defaults the schema repeats (a test holds them equal).
//
// Coordinates: the domain is the box [0, size] with y vertical, x the bed width and z the slab
// thickness (core/axis.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/staggered_grid.hpp"
#include "core/tvd_limiter.hpp"
#include "core/vec3.hpp"
#include "coupling/interphase_exchange.hpp"
#include "diagnostics/eruption_settings.hpp"
#include "flow/boundary_conditions.hpp"
#include "flow/flow_settings.hpp"
#include "flow/gas_properties.hpp"
#include "scalar/tracer_injection.hpp"
#include "scalar/tracer_settings.hpp"

namespace freeboard::casefile {

// What the case simulates: particles in the gas (the CFD-DEM model) or particles alone.
enum class Model { cfd_dem, dem };
enum class Integrator { adams_bashforth_3, velocity_verlet };
enum class FillPattern { lattice, random };

// Case-file spellings, indexed by the enum value; the schema's allowed choices are built from these.
inline constexpr std::array<std::string_view, 2> model_names = {"cfd-dem", "dem"};
inline constexpr std::array<std::string_view, 2> integrator_names = {"adams-bashforth-3", "velocity-verlet"};
inline constexpr std::array<std::string_view, 2> fill_pattern_names = {"lattice", "random"};

inline constexpr std::array<std::string_view, 2> equation_of_state_names = {"ideal-gas", "incompressible"};
inline constexpr std::array<std::string_view, 2> time_scheme_names = {"backward-euler", "bdf2"};
inline constexpr std::array<std::string_view, 2> pressure_coupling_names = {"simple", "simplec"};
inline constexpr std::array<std::string_view, 3> tvd_limiter_names = {"upwind", "van-leer", "barton"};
inline constexpr std::array<std::string_view, 3> drag_law_names = {"beetstra", "gidaspow", "di-felice"};
inline constexpr std::array<std::string_view, 3> tracer_integrator_names = {"ssp-rk3", "heun", "imex"};
inline constexpr std::array<std::string_view, 3> linear_solver_names = {"automatic", "direct", "iterative"};
inline constexpr std::array<std::string_view, 4> boundary_kind_names = {"wall", "inflow", "outlet", "periodic"};
inline constexpr std::array<std::string_view, 2> wall_slip_names = {"no-slip", "free-slip"};
// Indexed by 2 * axis + side (flow::Side: low = 0, high = 1).
inline constexpr std::array<std::string_view, 6> boundary_side_names = {"x-low", "x-high", "y-low",
                                                                        "y-high", "z-low", "z-high"};

constexpr std::string_view name(Model model) { return model_names[static_cast<int>(model)]; }
constexpr std::string_view name(Integrator integrator) { return integrator_names[static_cast<int>(integrator)]; }
constexpr std::string_view name(FillPattern fill) { return fill_pattern_names[static_cast<int>(fill)]; }
constexpr std::string_view name(flow::EquationOfState equation) { return equation_of_state_names[static_cast<int>(equation)]; }
constexpr std::string_view name(flow::TimeScheme scheme) { return time_scheme_names[static_cast<int>(scheme)]; }
constexpr std::string_view name(flow::PressureCoupling coupling) { return pressure_coupling_names[static_cast<int>(coupling)]; }
constexpr std::string_view name(TvdLimiter limiter) { return tvd_limiter_names[static_cast<int>(limiter)]; }
constexpr std::string_view name(coupling::DragLaw law) { return drag_law_names[static_cast<int>(law)]; }
constexpr std::string_view name(scalar::TracerIntegrator integrator) { return tracer_integrator_names[static_cast<int>(integrator)]; }
constexpr std::string_view name(flow::LinearSolverKind solver) { return linear_solver_names[static_cast<int>(solver)]; }
constexpr std::string_view name(flow::BoundaryKind kind) { return boundary_kind_names[static_cast<int>(kind)]; }
constexpr std::string_view name(flow::WallSlip slip) { return wall_slip_names[static_cast<int>(slip)]; }
constexpr std::string_view side_name(Axis axis, flow::Side side) {
  return boundary_side_names[2 * static_cast<int>(axis) + static_cast<int>(side)];
}

struct RunConfig {
  double end_time;         // simulated time span [s]
  double time_step;        // DEM time step [s]
  Model model;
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
  double checkpoint_interval;   // [s]; 0 = at the end and on a stop only
  double gas_frame_interval;    // [s]; 0 = no gas frames
  std::string directory;
  friend bool operator==(const OutputConfig&, const OutputConfig&) = default;
};

struct AveragesConfig {
  double start_time;            // [s]; averaging starts after it; 1e4 = never
  friend bool operator==(const AveragesConfig&, const AveragesConfig&) = default;
};

struct BubblesConfig {
  double interval;              // [s] between frames; 0 = off
  double threshold;             // void fraction [-]
  friend bool operator==(const BubblesConfig&, const BubblesConfig&) = default;
};

// The eruption and release-pattern analysis: its thresholds (diagnostics/eruption_settings.hpp) and
// which tracer it follows (empty: the first).
struct EruptionsConfig {
  diagnostics::EruptionSettings settings;
  std::string tracer;
  bool on_the_fly = false;   // analyse at every gas frame of the run (analyse/eruption_monitor.hpp)
  std::int64_t stop_after = 0;   // end the run once the on-the-fly analysis has this many eruptions; 0: never
  friend bool operator==(const EruptionsConfig&, const EruptionsConfig&) = default;
};

// The gas grid and the numerics of the gas solver.
struct FlowConfig {
  Index3 cells;                 // gas cells along x, y, z; z = 1 is the pseudo-2D slab
  double time_step;             // gas time step [s], a whole number of DEM steps
  flow::FlowSettings settings;
  friend bool operator==(const FlowConfig&, const FlowConfig&) = default;
};

// One passive tracer: its name (used in output dataset names), molecular diffusivity, initial mass
// fraction everywhere, and the patches of inflow sides through which it enters.
struct TracerConfig {
  std::string name;
  double diffusivity;                 // [m^2/s]
  double initial_mass_fraction;       // [-]
  std::vector<scalar::TracerInjection> injections;
  friend bool operator==(const TracerConfig&, const TracerConfig&) = default;
};

struct CaseConfig {
  std::string source_path;      // the file (or name) the case was read from
  std::string resolved_text;    // TOML text of every resolved value, stored in the output files
  RunConfig run;
  DomainConfig domain;
  flow::GasProperties gas;
  FlowConfig flow;
  coupling::CouplingSettings coupling;
  // Every side: the [[boundary]] entries of the file over the default set (default_boundaries.hpp).
  flow::BoundarySet boundaries;
  scalar::TracerSettings tracer_settings;   // [tracers]
  std::vector<TracerConfig> tracers;       // [[tracer]] entries, in file order
  ParticlesConfig particles;
  ContactConfig contact;
  NeighbourConfig neighbour;
  OutputConfig output;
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

}  // namespace freeboard::casefile
