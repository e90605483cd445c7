// A settled slab bed of 20,000 of the paper's particles: packing and overlap.
//
// Particles are placed on a jittered lattice in the reference bed's slab (200.1 mm wide, 9.6 mm thick)
// and fall under gravity after a random stir; a light viscous damping (settle_bed) removes the kinetic
// energy faster than the restitution alone would. Randomly packed monodisperse spheres have a bulk solid fraction of
// 0.55-0.64 (random loose to random close packing); the thin slab's wall layering lowers it somewhat
// but must stay in that range. The largest overlap must stay below 1 % of d: the static overlap under
// a 30 mm bed is about 0.1 % of d (docs/model.md §7), so 1 % fails if the contact force were wrong.
#include <catch2/catch.hpp>

#include "core/random.hpp"
#include "dem/bed_measures.hpp"
#include "dem/dem_solver.hpp"
#include "dem/filling.hpp"
#include "dem/settling.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;

TEST_CASE("a settled slab bed of 20,000 particles packs between 0.55 and 0.64", "[verification][dem][bed]") {
  const double d = testing::paper_diameter;
  const Vec3 size{{0.2001, 0.06, 0.0096}};
  const dem::FillRegion region{Vec3{}, size};
  const std::int64_t count = 20000;
  dem::DemSettings settings = testing::paper_settings(size, true);
  dem::Particles particles =
      testing::paper_particles(dem::fill_positions(region, count, d, 0.05, dem::FillPattern::lattice, 7));
  // A random stir breaks the lattice's symmetry, so the columns collapse at once instead of slowly.
  SplitMix64 random(3);
  for (auto& v : particles.velocity)
    for (int a = 0; a < 3; ++a) v[a] = random.uniform(-0.2, 0.2);
  dem::DemSolver solver(settings, std::move(particles));
  const dem::SettleReport report = dem::settle_bed(solver, 0.06, 0.15, 5e-3, 20.0);
  INFO("settled after " << report.settle_time << " s, kinetic energy per particle "
                        << report.kinetic_energy_per_particle);
  CHECK(report.has_settled);

  const dem::BedMeasures bed = dem::measure_bed(solver.particles(), size, 5.0 * d);
  INFO("bed height " << bed.bed_height << " m, solid fraction " << bed.solid_fraction);
  CHECK(bed.solid_fraction > 0.55);
  CHECK(bed.solid_fraction < 0.64);
  CHECK(solver.contact_statistics().largest_overlap < 0.01 * d);
}
