// The two coupling stages: the void fraction integrates to the particles' volume, and the momentum the
// gas receives is minus what the particles receive, to round-off, for a random bed in a random gas.
#include <cmath>

#include "core/random.hpp"
#include "coupling/interphase_exchange.hpp"
#include "flow/boundary_fill.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using namespace freeboard::coupling;
using freeboard::testing::approx;

namespace {

struct RandomBed {
  StaggeredGrid grid = StaggeredGrid::box({10, 12, 1}, Vec3{{0.033, 0.0432, 0.0096}});
  flow::BoundarySet boundaries;
  dem::Particles particles;
  double particle_volume = 0.0;

  explicit RandomBed(int n) {
    boundaries.at(Axis::y, flow::Side::low).kind = flow::BoundaryKind::inflow;
    boundaries.at(Axis::y, flow::Side::high).kind = flow::BoundaryKind::outlet;
    SplitMix64 random(7);
    for (int i = 0; i < n; ++i) {
      const double radius = 0.6e-3;
      const Vec3 at{{random.uniform(radius, 0.033 - radius), random.uniform(radius, 0.0432 - radius),
                     random.uniform(radius, 0.0096 - radius)}};
      particles.add(dem::ParticleId(i), 0, radius, dem::sphere_mass(radius, 2600.0), at);
      particles.velocity.back() =
          Vec3{{random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3), random.uniform(-0.1, 0.1)}};
      particle_volume += 4.0 / 3.0 * 3.141592653589793 * radius * radius * radius;
    }
  }
};

}  // namespace

TEST_CASE("the void fraction integrates to the particles' volume to round-off", "[coupling][unit]") {
  RandomBed bed(3000);
  InterphaseExchange exchange(bed.grid, bed.boundaries, CouplingSettings{}, Vec3{{0.0, -9.81, 0.0}});
  CellField void_fraction(bed.grid, 1.0);
  exchange.deposit_void_fraction(bed.particles, void_fraction);
  double solid = 0.0, smallest = 1.0;
  for_each_interior(void_fraction.layout, [&](const Index3& cell) {
    solid += (1.0 - void_fraction(cell)) * bed.grid.cell_volume();
    smallest = std::min(smallest, void_fraction(cell));
  });
  REQUIRE(smallest > CouplingSettings{}.minimum_void_fraction);  // the bound is not active here
  // Sum of 3000 particles times 9 weights: round-off of 1e-13 relative.
  CHECK(solid == approx(bed.particle_volume, 0.0, 1e-12));
}

TEST_CASE("the gas receives exactly minus the particles' drag along each axis with gas unknowns", "[coupling][unit]") {
  RandomBed bed(2000);
  InterphaseExchange exchange(bed.grid, bed.boundaries, CouplingSettings{}, Vec3{{0.0, -9.81, 0.0}});
  flow::FlowState gas(bed.grid, 101325.0, 1.1445);
  exchange.deposit_void_fraction(bed.particles, gas.void_fraction);
  fill_cell_ghosts(gas.void_fraction, bed.boundaries, flow::OutletGhost::zero_gradient);
  SplitMix64 random(11);
  for (Axis axis : all_axes)
    for (double& u : gas.velocity[axis].values) u = random.uniform(-2.0, 2.0);
  for (double& p : gas.pressure.values) p = 101325.0 + random.uniform(-50.0, 50.0);
  exchange.gas_to_particles(gas, flow::GasProperties{}, bed.particles);
  flow::InterphaseMomentum interphase(bed.grid);
  exchange.particles_to_gas(bed.particles, interphase);

  for (Axis axis : {Axis::x, Axis::y}) {
    double to_particles = 0.0, to_gas = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < bed.particles.size(); ++i) {
      const double drag = bed.particles.forcing.coefficient[i] *
                          (bed.particles.forcing.velocity[i][index(axis)] - bed.particles.velocity[i][index(axis)]);
      to_particles += drag;
      scale += std::fabs(drag);
    }
    const FaceField& u = gas.velocity[axis];
    for_each_interior(u.layout, [&](const Index3& face) {
      to_gas += bed.grid.cell_volume() *
                (interphase.explicit_source[axis](face) - interphase.implicit_coefficient[axis](face) * u(face));
    });
    INFO("axis " << name(axis));
    // Round-off of sums of 2000 x 9 terms: 1e-13 of the summed magnitude.
    CHECK(to_gas == approx(-to_particles, 1e-13 * scale, 0.0));
    CHECK(scale > 0.0);
  }
}
