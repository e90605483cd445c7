// The [gas] and [flow] sections: defaults equal to the flow module's own, each per-key rule and the
// cross-field rules that tie the gas grid and step to the domain and the DEM step.
#include <catch2/catch.hpp>

#include "case_error_message.hpp"
#include "casefile/case_config.hpp"

using Catch::Matchers::Contains;
using freeboard::testing::case_error_message;
using namespace freeboard::casefile;

TEST_CASE("the gas and flow defaults are those of the flow module", "[unit][casefile]") {
  const CaseConfig config = read_case_text("", "empty.toml");
  // The schema repeats the member defaults of the flow structs; equality keeps the two in step.
  CHECK(config.gas == freeboard::flow::GasProperties{});
  CHECK(config.flow.settings == freeboard::flow::FlowSettings{});
  CHECK(config.flow.cells == freeboard::Index3{61, 148, 1});
  // 40 DEM steps of 2.5e-6 s.
  CHECK(config.flow.time_step == 1e-4);
  // Spelled out as well, so that a change of a flow default shows here as a change of the case file.
  CHECK(config.gas.equation_of_state == freeboard::flow::EquationOfState::ideal_gas);
  CHECK(config.gas.temperature == 298.15);
  CHECK(config.gas.molar_mass == 0.028);
  CHECK(config.gas.viscosity == 1.8e-5);
  CHECK(config.gas.density == 1.1445);
  CHECK(config.flow.settings.convection == freeboard::TvdLimiter::van_leer);
  CHECK(config.flow.settings.max_outer_iterations == 200);
  CHECK(config.flow.settings.cfl_limit == 1.0);
}

TEST_CASE("gas and flow choices map to the flow enums", "[unit][casefile]") {
  const CaseConfig config = read_case_text(
      "[gas]\nequation_of_state = \"incompressible\"\ndensity = 1.2\n"
      "[flow]\ntime_scheme = \"bdf2\"\ncoupling = \"simplec\"\nconvection = \"upwind\"\nlinear_solver = "
      "\"iterative\"\n",
      "case.toml");
  CHECK(config.gas.equation_of_state == freeboard::flow::EquationOfState::incompressible);
  // The incompressible gas has the given density at any pressure; the value is a decimal literal, read exactly.
  CHECK(config.gas.density_at(2e5) == 1.2);
  CHECK(config.flow.settings.time_scheme == freeboard::flow::TimeScheme::bdf2);
  CHECK(config.flow.settings.coupling == freeboard::flow::PressureCoupling::simplec);
  CHECK(config.flow.settings.convection == freeboard::TvdLimiter::upwind);
  CHECK(config.flow.settings.linear_solver == freeboard::flow::LinearSolverKind::iterative);
}

TEST_CASE("gas properties outside their ranges are rejected", "[unit][casefile]") {
  CHECK(case_error_message("[gas]\ntemperature = 0\n") == "case.toml:2: [gas] temperature = 0: must be in (0, 5000]");
  CHECK(case_error_message("[gas]\ntemperature = 6000.0\n") ==
        "case.toml:2: [gas] temperature = 6000.0: must be in (0, 5000]");
  CHECK(case_error_message("[gas]\nmolar_mass = 28\n") == "case.toml:2: [gas] molar_mass = 28: must be in (0, 1]");
  CHECK(case_error_message("[gas]\nviscosity = -1.8e-5\n") ==
        "case.toml:2: [gas] viscosity = -1.8e-05: must be in (0, 1]");
  CHECK(case_error_message("[gas]\ndensity = 0.0\n") == "case.toml:2: [gas] density = 0.0: must be in (0, 1e+05]");
  CHECK(case_error_message("[gas]\nequation_of_state = \"ideal\"\n") ==
        "case.toml:2: [gas] equation_of_state = \"ideal\": must be one of 'ideal-gas', 'incompressible'");
  CHECK(case_error_message("[gas]\nviscosty = 1e-5\n") ==
        "case.toml:2: [gas] viscosty: unknown key; did you mean 'viscosity'?");
}

TEST_CASE("flow settings outside their ranges are rejected", "[unit][casefile]") {
  CHECK(case_error_message("[flow]\nvelocity_relaxation = 0\n") ==
        "case.toml:2: [flow] velocity_relaxation = 0: must be in (0, 1]");
  CHECK(case_error_message("[flow]\npressure_relaxation = 1.2\n") ==
        "case.toml:2: [flow] pressure_relaxation = 1.2: must be in (0, 1]");
  // Tolerances are open at both ends: 1 would accept any residual.
  CHECK(case_error_message("[flow]\nmass_tolerance = 1\n") ==
        "case.toml:2: [flow] mass_tolerance = 1: must be in (0, 1)");
  CHECK(case_error_message("[flow]\nmomentum_tolerance = 0\n") ==
        "case.toml:2: [flow] momentum_tolerance = 0: must be in (0, 1)");
  CHECK(case_error_message("[flow]\nlinear_tolerance = 1.0\n") ==
        "case.toml:2: [flow] linear_tolerance = 1.0: must be in (0, 1)");
  CHECK(case_error_message("[flow]\nmax_outer_iterations = 0\n") ==
        "case.toml:2: [flow] max_outer_iterations = 0: must be in [1, 100000]");
  CHECK(case_error_message("[flow]\nmax_outer_iterations = 50.0\n") ==
        "case.toml:2: [flow] max_outer_iterations = 50.0: expected an integer, got a real number");
  CHECK(case_error_message("[flow]\ncfl_limit = 101\n") == "case.toml:2: [flow] cfl_limit = 101: must be in (0, 100]");
  CHECK(case_error_message("[flow]\ntime_step = 2.0\n") == "case.toml:2: [flow] time_step = 2.0: must be in (0, 1]");
  CHECK(case_error_message("[flow]\nconvection = \"van-leers\"\n") ==
        "case.toml:2: [flow] convection = \"van-leers\": must be one of 'upwind', 'van-leer', 'barton'; did you mean "
        "'van-leer'?");
  CHECK(case_error_message("[flow]\ntime_scheme = \"bdf3\"\n") ==
        "case.toml:2: [flow] time_scheme = \"bdf3\": must be one of 'backward-euler', 'bdf2'; did you mean 'bdf2'?");
  CHECK(case_error_message("[flow]\ncoupling = \"piso\"\n") ==
        "case.toml:2: [flow] coupling = \"piso\": must be one of 'simple', 'simplec'");
  CHECK(case_error_message("[flow]\nlinear_solver = \"cg\"\n") ==
        "case.toml:2: [flow] linear_solver = \"cg\": must be one of 'automatic', 'direct', 'iterative'");
}

TEST_CASE("flow cells are an array of 3 integers", "[unit][casefile]") {
  CHECK(case_error_message("[flow]\ncells = [61, 148.0, 1]\n") ==
        "case.toml:2: [flow] cells = [61, 148.0, 1]: expected an array of 3 integers, y is a real number");
  CHECK(case_error_message("[flow]\ncells = [61, 148]\n") ==
        "case.toml:2: [flow] cells = [61, 148]: expected an array of 3 integers, got 2 elements");
  CHECK(case_error_message("[flow]\ncells = 61\n") ==
        "case.toml:2: [flow] cells = 61: expected an array of 3 integers, got an integer");
  CHECK(case_error_message("[flow]\ncells = [0, 148, 5000]\n") ==
        "case.toml:2: [flow] cells = [0, 148, 5000]: each component must be in [1, 4096] (x = 0, z = 5000 are not)");
  CHECK(read_case_text("[flow]\ncells = [30, 70, 3]\n", "case.toml").flow.cells == freeboard::Index3{30, 70, 3});
}

TEST_CASE("the gas grid needs two cells across and up the bed; one through the slab is allowed", "[unit][casefile]") {
  CHECK(
      case_error_message("[flow]\ncells = [1, 148, 1]\n") ==
      "case.toml:2: [flow] cells = [1, 148, 1]: the gas grid needs at least 2 cells along x and along y (one along z, "
      "the pseudo-2D slab, is allowed); x has 1");
  CHECK_THAT(case_error_message("[flow]\ncells = [1, 1, 1]\n"), Contains("; x and y have 1"));
  CHECK(case_error_message("[flow]\ncells = [2, 2, 1]\n") == "(no error)");
}

TEST_CASE("the gas time step must be a whole number of DEM steps", "[unit][casefile]") {
  CHECK(case_error_message("[run]\ntime_step = 3e-6\n") ==
        "case.toml:2: [flow] time_step = 1e-04: must be a whole multiple of run.time_step = 3e-06 s (the DEM step), "
        "within 1e-9 relative; it is 33.3333 DEM steps");
  CHECK(case_error_message("[flow]\ntime_step = 1e-6\n") ==
        "case.toml:2: [flow] time_step = 1e-06: must be a whole multiple of run.time_step = 2.5e-06 s (the DEM step), "
        "within 1e-9 relative; it is 0.4 DEM steps");
  // 9.9e-5 / 1.1e-6 is 90 only to within rounding; the relative tolerance accepts it.
  CHECK(case_error_message("[run]\ntime_step = 1.1e-6\n[flow]\ntime_step = 9.9e-5\n") == "(no error)");
  // One DEM step per gas step is a whole multiple too.
  CHECK(case_error_message("[flow]\ntime_step = 2.5e-6\n") == "(no error)");
}

TEST_CASE("the [coupling] section: defaults from the coupling module, choices and ranges", "[unit][casefile]") {
  const CaseConfig config = read_case_text("", "case.toml");
  CHECK(config.coupling == freeboard::coupling::CouplingSettings{});
  const CaseConfig chosen =
      read_case_text("[coupling]\ndrag_law = \"di-felice\"\nminimum_void_fraction = 0.3\n", "case.toml");
  CHECK(chosen.coupling.drag_law == freeboard::coupling::DragLaw::di_felice);
  CHECK(chosen.coupling.minimum_void_fraction == 0.3);
  CHECK(case_error_message("[coupling]\ndrag_law = \"stokes\"\n") ==
        "case.toml:2: [coupling] drag_law = \"stokes\": must be one of 'beetstra', 'gidaspow', 'di-felice'");
  CHECK(case_error_message("[coupling]\nminimum_void_fraction = 1.5\n") ==
        "case.toml:2: [coupling] minimum_void_fraction = 1.5: must be in (0, 1)");
}
