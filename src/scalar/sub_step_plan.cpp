#include "scalar/sub_step_plan.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "scalar/tracer_diffusion.hpp"

namespace freeboard::scalar {

namespace {

// The largest sum_out |F| / (m V) over the interior cells [1/s].
double largest_outflow_rate(const TracerTopology& topology, const FaceVector& mass_flux, const CellField& start_density,
                            const CellField& end_density) {
  const StaggeredGrid& grid = topology.grid;
  CellField outflow(grid, 0.0);
  for (Axis axis : all_axes) {
    topology.for_each_face(axis, [&](const Index3& face) {
      const double flux = mass_flux[axis](face);
      // The cell the carrier leaves; writing into a ghost at a boundary inflow is harmless.
      const Index3 losing = flux > 0.0 ? topology.wrapped(shifted(face, axis, -1)) : topology.wrapped(face);
      outflow(losing) += std::fabs(flux);
    });
  }
  double largest = 0.0;
  for_each_interior(outflow.layout, [&](const Index3& cell) {
    const double density = std::min(start_density(cell), end_density(cell));
    largest = std::max(largest, outflow(cell) / (density * grid.cell_volume()));
  });
  return largest;
}

}  // namespace

SubStepPlan plan_sub_steps(const TracerTopology& topology, const FaceVector& mass_flux, const CellField& start_density,
                           const CellField& end_density, double time_step, double largest_diffusivity,
                           const std::vector<FixedMassFractionSide>& fixed_sides, const TracerSettings& settings) {
  const double courant_per_second = largest_outflow_rate(topology, mass_flux, start_density, end_density);
  const bool explicit_diffusion = settings.integrator != TracerIntegrator::imex;
  const double diffusion_per_second =
      explicit_diffusion ? largest_diffusivity * largest_diffusion_number_per_diffusivity(topology, start_density,
                                                                                          end_density, fixed_sides)
                         : 0.0;
  // Courant and diffusion numbers are proportional to h, so the bound fixes N directly.
  const double demand =
      time_step * (courant_per_second / settings.courant_limit + diffusion_per_second / settings.diffusion_limit);
  FREEBOARD_CHECK(std::isfinite(demand) && demand <= double(settings.max_sub_steps), SolverError,
                  "tracer transport needs " << demand << " sub-steps in a flow step of " << time_step
                                            << " s (largest outgoing flux / (m V) = " << courant_per_second
                                            << " 1/s), more than max_sub_steps = " << settings.max_sub_steps);
  SubStepPlan plan;
  // A demand that is an integer up to round-off (Courant exactly at the limit) keeps that integer.
  plan.n_sub_steps = std::max(1, int(std::ceil(demand * (1.0 - 1e-12))));
  plan.sub_step = time_step / plan.n_sub_steps;
  plan.largest_courant = courant_per_second * plan.sub_step;
  plan.largest_diffusion_number = diffusion_per_second * plan.sub_step;
  return plan;
}

}  // namespace freeboard::scalar
