// A run restored from a checkpoint continues bitwise: nothing carries over inside SUNDIALS between flow
// steps (the integrator is reinitialised every step).
#include <catch2/catch.hpp>
#include <memory>

#include "scalar/tracer_transport.hpp"
#include "support/scalar_builders.hpp"

using namespace freeboard;
using namespace freeboard::scalar;
using namespace freeboard::testing;

TEST_CASE("scalar: restoring a checkpoint into a new TracerTransport continues bitwise", "[scalar][unit]") {
  const StaggeredGrid grid = StaggeredGrid::box({8, 6, 1}, Vec3{{0.08, 0.06, 0.01}});
  for (TracerIntegrator integrator : {TracerIntegrator::ssp_rk3, TracerIntegrator::heun, TracerIntegrator::imex}) {
    TracerSettings settings;
    settings.integrator = integrator;
    const auto make = [&] {
      return std::make_unique<TracerTransport>(grid, std::array<bool, 3>{false, false, false}, settings,
                                               std::vector<std::string>{"a", "b"}, std::vector<double>{1.1e-5, 3.0e-4});
    };
    const auto run_step = [&](TracerTransport& transport, int step, CellField& void_density) {
      const FaceVector flux = breathing_mass_flux(grid, 0.2 * 1.2 * grid.cell_volume() / 1e-3, 0.4 * step);
      void_density = continuity_update(grid, void_density, flux, 1e-3);
      transport.step(1e-3, flux, void_density, {FaceVector(grid, 1.0), FaceVector(grid, 0.5)});
    };
    auto original = make();
    CellField void_density(grid, 1.2);
    original->initialise(void_density, {cell_field(grid, [](const Vec3& x) { return x[0] < 0.04 ? 0.8 : 0.1; }),
                                        CellField(grid, 0.3)});
    for (int step = 0; step < 4; ++step) run_step(*original, step, void_density);
    const TracerCheckpoint saved = original->checkpoint();
    CellField restored_void_density = void_density;
    auto restored = make();
    restored->restore(saved);
    for (int step = 4; step < 8; ++step) {
      run_step(*original, step, void_density);
      run_step(*restored, step, restored_void_density);
    }
    const TracerCheckpoint a = original->checkpoint();
    const TracerCheckpoint b = restored->checkpoint();
    // Bitwise: the same operations on the same numbers.
    CHECK(a.carrier_density == b.carrier_density);
    CHECK(a.mass_fraction == b.mass_fraction);
    CHECK(a.injected == b.injected);
    CHECK(a.outflow == b.outflow);
    CHECK(a.time == b.time);
    CHECK(b.n_steps == 8);
  }
}
