// Bad input to tracer transport is refused before the first step, with a message naming the value.
#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "scalar/tracer_transport.hpp"

using namespace freeboard;
using namespace freeboard::scalar;
using Catch::Matchers::Contains;

// The expression throws ErrorType, and its message matches.
#define CHECK_ERROR(expression, ErrorType, matcher) \
  do {                                              \
    CHECK_THROWS_AS(expression, ErrorType);         \
    CHECK_THROWS_WITH(expression, matcher);         \
  } while (false)

namespace {

const StaggeredGrid grid = StaggeredGrid::box({4, 3, 1}, Vec3{{0.04, 0.03, 0.01}});

}  // namespace

TEST_CASE("scalar: a negative or non-finite diffusivity is a case error naming the tracer", "[scalar][unit]") {
  CHECK_ERROR(TracerTransport(grid, {false, false, false}, {}, {"acetone"}, {-1.1e-5}), CaseError,
              Contains("acetone") && Contains("-1.1e-05"));
  CHECK_THROWS_AS(TracerTransport(grid, {false, false, false}, {}, {"acetone"}, {NAN}), CaseError);
}

TEST_CASE("scalar: names and diffusivities must pair up, names be unique and a limit be in range", "[scalar][unit]") {
  CHECK_ERROR(TracerTransport(grid, {false, false, false}, {}, {"a", "b"}, {1e-5}), CaseError,
              Contains("2 names but 1 diffusivities"));
  CHECK_ERROR(TracerTransport(grid, {false, false, false}, {}, {"a", "a"}, {1e-5, 1e-5}), CaseError,
              Contains("more than once"));
  TracerSettings settings;
  settings.courant_limit = 1.5;
  CHECK_ERROR(TracerTransport(grid, {false, false, false}, settings, {"a"}, {1e-5}), CaseError,
              Contains("courant_limit = 1.5"));
}

TEST_CASE("scalar: initial fields must match the grid and hold mass fractions in [0, 1]", "[scalar][unit]") {
  TracerTransport transport(grid, {false, false, false}, {}, {"acetone"}, {1.1e-5});
  const StaggeredGrid other = StaggeredGrid::box({5, 3, 1}, Vec3{{0.05, 0.03, 0.01}});
  CHECK_ERROR(transport.initialise(CellField(other, 1.2), {CellField(grid, 0.0)}), CaseError,
              Contains("void density field does not match"));
  CHECK_ERROR(transport.initialise(CellField(grid, 1.2), {}), CaseError, Contains("0 initial mass-fraction"));
  CellField fraction(grid, 0.0);
  fraction({2, 1, 0}) = 1.5;
  CHECK_ERROR(transport.initialise(CellField(grid, 1.2), {fraction}), CaseError,
              Contains("1.5") && Contains("(2, 1, 0)"));
  CHECK_ERROR(transport.initialise(CellField(grid, 0.0), {CellField(grid, 0.0)}), CaseError, Contains("must be > 0"));
}

TEST_CASE("scalar: step inputs of the wrong size or value are solver errors naming the field", "[scalar][unit]") {
  TracerTransport transport(grid, {false, false, false}, {}, {"acetone"}, {1.1e-5});
  transport.initialise(CellField(grid, 1.2), {CellField(grid, 0.0)});
  const StaggeredGrid other = StaggeredGrid::box({5, 3, 1}, Vec3{{0.05, 0.03, 0.01}});
  const FaceVector no_flux(grid, 0.0);
  const std::vector<FaceVector> inflow{FaceVector(grid, 0.0)};
  CHECK_ERROR(transport.step(1e-3, FaceVector(other, 0.0), CellField(grid, 1.2), inflow), SolverError,
              Contains("mass-flux field does not match"));
  CHECK_ERROR(transport.step(1e-3, no_flux, CellField(other, 1.2), inflow), SolverError,
              Contains("new void-density field does not match"));
  CHECK_ERROR(transport.step(1e-3, no_flux, CellField(grid, 1.2), {}), SolverError,
              Contains("0 inflow mass-fraction fields for 1 tracers"));
  CHECK_ERROR(transport.step(-1e-3, no_flux, CellField(grid, 1.2), inflow), SolverError, Contains("-0.001"));
  FaceVector bad_flux(grid, 0.0);
  bad_flux[Axis::y]({1, 2, 0}) = NAN;
  CHECK_ERROR(transport.step(1e-3, bad_flux, CellField(grid, 1.2), inflow), SolverError, Contains("y face (1, 2, 0)"));
  // A flux that drains a cell below zero carrier mass cannot come from a converged gas step.
  FaceVector draining(grid, 0.0);
  draining[Axis::x]({1, 0, 0}) = -1.0;
  CHECK_ERROR(transport.step(1.0, draining, CellField(grid, 1.2), inflow), SolverError,
              Contains("empty cell (1, 0, 0)"));
  // Nothing was committed by the failed steps.
  CHECK(transport.n_steps() == 0);
}

TEST_CASE("scalar: a fixed mass fraction needs a non-periodic side, a value in [0, 1] and a known tracer",
          "[scalar][unit]") {
  TracerTransport transport(grid, {true, false, false}, {}, {"acetone"}, {1.1e-5});
  CHECK_ERROR(transport.fix_mass_fraction_on_side(0, {Axis::x, true, 1.0}), CaseError,
              Contains("acetone") && Contains("periodic"));
  CHECK_ERROR(transport.fix_mass_fraction_on_side(0, {Axis::y, false, 1.2}), CaseError,
              Contains("1.2") && Contains("low y side"));
  CHECK_ERROR(transport.fix_mass_fraction_on_side(1, {Axis::y, false, 0.5}), CaseError, Contains("no such tracer"));
  CHECK_NOTHROW(transport.fix_mass_fraction_on_side(0, {Axis::y, true, 0.5}));
}

TEST_CASE("scalar: a fixed side diffuses tracer in, counted as injected, and bounds the sub-step", "[scalar][unit]") {
  // Still gas, c = 0 inside, c_w = 1 on the high y side: one forward step brings in exactly the half-cell
  // flux 2 m D A / dy per face over the step (to the integrator's accuracy while c stays near 0).
  const double diffusivity = 1e-5, density = 1.2, time_step = 1e-3;
  TracerTransport transport(grid, {false, false, false}, {}, {"acetone"}, {diffusivity});
  transport.fix_mass_fraction_on_side(0, {Axis::y, true, 1.0});
  transport.initialise(CellField(grid, density), {CellField(grid, 0.0)});
  const TracerStepReport report =
      transport.step(time_step, FaceVector(grid, 0.0), CellField(grid, density), {FaceVector(grid, 0.0)});
  const double spacing = grid.spacing_along(Axis::y);
  const double half_cell_flow = 4 * 2.0 * density * diffusivity * grid.face_area(Axis::y) / spacing;  // 4 faces
  const TracerBudget budget = transport.budget(0);
  // c next to the side reaches 2 D dt / dy^2 = 2e-4 in the step, so the flow falls short by about half
  // that fraction; a full-cell gradient would be off by a factor 2.
  CHECK(budget.injected == Approx(half_cell_flow * time_step).epsilon(3e-4));
  CHECK(budget.in_domain == Approx(budget.injected).epsilon(1e-13));
  // The explicit bound counts the half-cell face: in a cell on the side, two x faces, one y face and the
  // fixed face, h D (2 / dx^2 + 1 / dy^2 + 2 / dy^2).
  const double x_spacing = grid.spacing_along(Axis::x);
  const double expected =
      time_step / report.n_sub_steps * diffusivity * (2.0 / (x_spacing * x_spacing) + 3.0 / (spacing * spacing));
  CHECK(report.largest_diffusion_number == Approx(expected).epsilon(1e-12));
}
