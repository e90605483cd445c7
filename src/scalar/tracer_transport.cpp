#include "scalar/tracer_transport.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "scalar/carrier_density.hpp"
#include "scalar/sub_step_plan.hpp"
#include "scalar/tracer_integrator.hpp"
#include "scalar/tracer_rates.hpp"

namespace freeboard::scalar {

namespace {

bool has_cell_layout(const CellField& field, const StaggeredGrid& grid) {
  return field.layout.interior() == grid.n_cells && long(field.values.size()) == field.layout.size();
}

bool has_face_layout(const FaceVector& field, const StaggeredGrid& grid) {
  for (Axis axis : all_axes) {
    const FaceField& component = field[axis];
    if (component.normal != axis || component.layout.interior() != shifted(grid.n_cells, axis, 1) ||
        long(component.values.size()) != component.layout.size())
      return false;
  }
  return true;
}

std::string cell_name(const Index3& cell) {
  std::ostringstream text;
  text << "(" << cell[0] << ", " << cell[1] << ", " << cell[2] << ")";
  return text.str();
}

}  // namespace

TracerTransport::TracerTransport(const StaggeredGrid& grid, std::array<bool, 3> periodic,
                                 const TracerSettings& settings, std::vector<std::string> names,
                                 std::vector<double> diffusivities)
    : m_topology{grid, periodic},
      m_settings(settings),
      m_names(std::move(names)),
      m_diffusivities(std::move(diffusivities)),
      m_carrier_density(grid, 0.0) {
  FREEBOARD_CHECK(!m_names.empty(), CaseError, "tracer: at least one tracer name is needed");
  FREEBOARD_CHECK(m_names.size() == m_diffusivities.size(), CaseError,
                  "tracer: " << m_names.size() << " names but " << m_diffusivities.size() << " diffusivities");
  for (std::size_t tracer = 0; tracer < m_names.size(); ++tracer) {
    const std::string& name = m_names[tracer];
    FREEBOARD_CHECK(!name.empty(), CaseError, "tracer " << tracer << ": the name is empty");
    FREEBOARD_CHECK(std::count(m_names.begin(), m_names.end(), name) == 1, CaseError,
                    "tracer '" << name << "': the name is given more than once");
    const double diffusivity = m_diffusivities[tracer];
    FREEBOARD_CHECK(std::isfinite(diffusivity) && diffusivity >= 0.0, CaseError,
                    "tracer '" << name << "': diffusivity = " << diffusivity << " m^2/s, must be finite and >= 0");
  }
  FREEBOARD_CHECK(settings.courant_limit > 0.0 && settings.courant_limit <= 1.0, CaseError,
                  "tracer: courant_limit = " << settings.courant_limit << ", must be in (0, 1]");
  FREEBOARD_CHECK(settings.diffusion_limit > 0.0 && settings.diffusion_limit <= 1.0, CaseError,
                  "tracer: diffusion_limit = " << settings.diffusion_limit << ", must be in (0, 1]");
  FREEBOARD_CHECK(settings.max_sub_steps >= 1, CaseError,
                  "tracer: max_sub_steps = " << settings.max_sub_steps << ", must be >= 1");
  FREEBOARD_CHECK(settings.imex_relative_tolerance > 0.0 && settings.imex_absolute_tolerance > 0.0, CaseError,
                  "tracer: imex tolerances " << settings.imex_relative_tolerance << ", "
                                             << settings.imex_absolute_tolerance << " must be > 0");
  FREEBOARD_CHECK(settings.krylov_max_dimension >= 1, CaseError,
                  "tracer: krylov_max_dimension = " << settings.krylov_max_dimension << ", must be >= 1");
  m_mass_fraction.assign(m_names.size(), CellField(grid, 0.0));
  m_fixed_sides.assign(m_names.size(), {});
  m_injected.assign(m_names.size(), 0.0);
  m_outflow.assign(m_names.size(), 0.0);
  m_rates = std::make_unique<TracerRates>(m_topology, settings.limiter, m_diffusivities);
  m_integrator = std::make_unique<TracerStepIntegrator>(settings, *m_rates);
}

TracerTransport::~TracerTransport() = default;

int TracerTransport::tracer_index(const std::string& name) const {
  const auto found = std::find(m_names.begin(), m_names.end(), name);
  FREEBOARD_CHECK(found != m_names.end(), CaseError, "tracer '" << name << "' is not one of the transported tracers");
  return int(found - m_names.begin());
}

void TracerTransport::fix_mass_fraction_on_side(int tracer, const FixedMassFractionSide& side) {
  FREEBOARD_CHECK(tracer >= 0 && tracer < n_tracers(), CaseError,
                  "tracer " << tracer << ": no such tracer (there are " << n_tracers() << ")");
  FREEBOARD_CHECK(!m_topology.is_periodic(side.axis), CaseError,
                  "tracer '" << m_names[tracer] << "': a fixed mass fraction on a " << name(side.axis)
                             << " side, but that axis is periodic");
  FREEBOARD_CHECK(side.mass_fraction >= 0.0 && side.mass_fraction <= 1.0, CaseError,
                  "tracer '" << m_names[tracer] << "': fixed mass fraction " << side.mass_fraction << " on the "
                             << (side.is_high_side ? "high " : "low ") << name(side.axis)
                             << " side, must be in [0, 1]");
  std::vector<FixedMassFractionSide>& sides = m_fixed_sides[tracer];
  std::erase_if(sides, [&](const FixedMassFractionSide& held) { return is_same_side(held, side); });
  sides.push_back(side);
  m_rates->set_fixed_sides(tracer, sides);
}

void TracerTransport::initialise(const CellField& void_density, const std::vector<CellField>& initial_mass_fractions) {
  const StaggeredGrid& grid = m_topology.grid;
  FREEBOARD_CHECK(has_cell_layout(void_density, grid), CaseError,
                  "tracer initialise: the void density field does not match the grid");
  FREEBOARD_CHECK(initial_mass_fractions.size() == m_names.size(), CaseError,
                  "tracer initialise: " << initial_mass_fractions.size() << " initial mass-fraction fields for "
                                        << m_names.size() << " tracers");
  for_each_interior(void_density.layout, [&](const Index3& cell) {
    const double value = void_density(cell);
    FREEBOARD_CHECK(std::isfinite(value) && value > 0.0, CaseError,
                    "tracer initialise: void density " << value << " kg/m^3 in cell " << cell_name(cell)
                                                       << ", must be > 0");
  });
  for (int tracer = 0; tracer < n_tracers(); ++tracer) {
    const CellField& field = initial_mass_fractions[tracer];
    FREEBOARD_CHECK(has_cell_layout(field, grid), CaseError,
                    "tracer '" << m_names[tracer] << "': the initial mass-fraction field does not match the grid");
    for_each_interior(field.layout, [&](const Index3& cell) {
      const double value = field(cell);
      FREEBOARD_CHECK(value >= 0.0 && value <= 1.0, CaseError,
                      "tracer '" << m_names[tracer] << "': initial mass fraction " << value << " in cell "
                                 << cell_name(cell) << ", must be in [0, 1]");
    });
  }
  m_carrier_density = void_density;
  m_mass_fraction = initial_mass_fractions;
  std::fill(m_injected.begin(), m_injected.end(), 0.0);
  std::fill(m_outflow.begin(), m_outflow.end(), 0.0);
  m_time = 0.0;
  m_n_steps = 0;
}

void TracerTransport::check_step_inputs(double time_step, const FaceVector& mass_flux,
                                        const CellField& new_void_density,
                                        const std::vector<FaceVector>& inflow_mass_fraction) const {
  const StaggeredGrid& grid = m_topology.grid;
  FREEBOARD_CHECK(std::isfinite(time_step) && time_step > 0.0, SolverError,
                  "tracer step " << m_n_steps + 1 << ": time step " << time_step << " s, must be > 0");
  FREEBOARD_CHECK(has_face_layout(mass_flux, grid), SolverError,
                  "tracer step " << m_n_steps + 1 << ": the mass-flux field does not match the grid");
  FREEBOARD_CHECK(has_cell_layout(new_void_density, grid), SolverError,
                  "tracer step " << m_n_steps + 1 << ": the new void-density field does not match the grid");
  FREEBOARD_CHECK(inflow_mass_fraction.size() == m_names.size(), SolverError,
                  "tracer step " << m_n_steps + 1 << ": " << inflow_mass_fraction.size()
                                 << " inflow mass-fraction fields for " << m_names.size() << " tracers");
  for (int tracer = 0; tracer < n_tracers(); ++tracer)
    FREEBOARD_CHECK(has_face_layout(inflow_mass_fraction[tracer], grid), SolverError,
                    "tracer '" << m_names[tracer] << "': the inflow mass-fraction field does not match the grid");
  for (Axis axis : all_axes) {
    m_topology.for_each_face(axis, [&](const Index3& face) {
      const double flux = mass_flux[axis](face);
      FREEBOARD_CHECK(std::isfinite(flux), SolverError,
                      "tracer step " << m_n_steps + 1 << ": mass flux " << flux << " kg/s on " << name(axis) << " face "
                                     << cell_name(face));
      if (!m_topology.is_boundary_face(axis, face)) return;
      for (int tracer = 0; tracer < n_tracers(); ++tracer) {
        const double inflow = inflow_mass_fraction[tracer][axis](face);
        FREEBOARD_CHECK(inflow >= 0.0 && inflow <= 1.0, SolverError,
                        "tracer '" << m_names[tracer] << "': inflow mass fraction " << inflow << " on " << name(axis)
                                   << " boundary face " << cell_name(face) << ", must be in [0, 1]");
      }
    });
  }
}

TracerStepReport TracerTransport::step(double time_step, const FaceVector& mass_flux, const CellField& new_void_density,
                                       const std::vector<FaceVector>& inflow_mass_fraction) {
  check_step_inputs(time_step, mass_flux, new_void_density, inflow_mass_fraction);
  const StaggeredGrid& grid = m_topology.grid;

  // 1. The carrier density at the end of the step, by the discrete continuity equation of the fluxes.
  const CellField density_rate = carrier_density_rate(m_topology, mass_flux);
  CellField end_density(grid, 0.0);
  carrier_density_at(m_carrier_density, density_rate, time_step, end_density);
  for_each_interior(end_density.layout, [&](const Index3& cell) {
    FREEBOARD_CHECK(end_density(cell) > 0.0, SolverError,
                    "tracer step " << m_n_steps + 1 << ": the mass fluxes empty cell " << cell_name(cell)
                                   << " (carrier density " << m_carrier_density(cell) << " -> " << end_density(cell)
                                   << " kg/m^3 in " << time_step << " s)");
  });

  // 2. Sub-steps under the Courant and diffusion bounds.
  const double largest_diffusivity = *std::max_element(m_diffusivities.begin(), m_diffusivities.end());
  std::vector<FixedMassFractionSide> any_fixed_side;  // each fixed side once, whichever tracer holds it
  for (const std::vector<FixedMassFractionSide>& sides : m_fixed_sides)
    for (const FixedMassFractionSide& side : sides)
      if (std::none_of(any_fixed_side.begin(), any_fixed_side.end(),
                       [&](const FixedMassFractionSide& held) { return is_same_side(held, side); }))
        any_fixed_side.push_back(side);
  const SubStepPlan plan = plan_sub_steps(m_topology, mass_flux, m_carrier_density, end_density, time_step,
                                          largest_diffusivity, any_fixed_side, m_settings);

  // 3. State q = m c and zeroed boundary flows; integrate.
  const TracerStateLayout& layout = m_rates->layout();
  std::vector<double> state(layout.size(), 0.0);
  for (int tracer = 0; tracer < n_tracers(); ++tracer) {
    const CellField& fraction = m_mass_fraction[tracer];
    for_each_interior(fraction.layout, [&](const Index3& cell) {
      state[layout.first_cell(tracer) + m_topology.linear_index(cell)] = m_carrier_density(cell) * fraction(cell);
    });
  }
  m_rates->set_step({&mass_flux, &inflow_mass_fraction, &m_carrier_density, &density_rate});
  const IntegratorStatistics statistics = m_integrator->advance(state, plan.n_sub_steps, plan.sub_step);

  // 4. Commit: c = q / m at the new level, cumulative budget, time.
  m_carrier_density = end_density;
  for (int tracer = 0; tracer < n_tracers(); ++tracer) {
    CellField& fraction = m_mass_fraction[tracer];
    for_each_interior(fraction.layout, [&](const Index3& cell) {
      fraction(cell) = state[layout.first_cell(tracer) + m_topology.linear_index(cell)] / end_density(cell);
    });
    m_injected[tracer] += state[layout.injected_entry(tracer)];
    m_outflow[tracer] += state[layout.outflow_entry(tracer)];
  }
  m_time += time_step;
  ++m_n_steps;

  TracerStepReport report;
  report.n_sub_steps = plan.n_sub_steps;
  report.n_explicit_rhs_evaluations = statistics.n_explicit_rhs_evaluations;
  report.n_implicit_rhs_evaluations = statistics.n_implicit_rhs_evaluations;
  report.n_linear_iterations = statistics.n_linear_iterations;
  report.n_nonlinear_iterations = statistics.n_nonlinear_iterations;
  report.largest_courant_number = plan.largest_courant;
  report.largest_diffusion_number = plan.largest_diffusion_number;
  report.smallest_mass_fraction = statistics.smallest_mass_fraction;
  report.largest_mass_fraction = statistics.largest_mass_fraction;
  for_each_interior(end_density.layout, [&](const Index3& cell) {
    const double gas = new_void_density(cell);
    report.carrier_density_drift = std::max(report.carrier_density_drift, std::fabs(end_density(cell) - gas) / gas);
  });
  return report;
}

TracerBudget TracerTransport::budget(int tracer) const {
  TracerBudget budget;
  const CellField& fraction = m_mass_fraction.at(tracer);
  for_each_interior(fraction.layout,
                    [&](const Index3& cell) { budget.in_domain += m_carrier_density(cell) * fraction(cell); });
  budget.in_domain *= m_topology.grid.cell_volume();
  budget.injected = m_injected[tracer];
  budget.outflow = m_outflow[tracer];
  return budget;
}

TracerCheckpoint TracerTransport::checkpoint() const {
  const long n_cells = m_topology.grid.n_cells_total();
  TracerCheckpoint checkpoint;
  checkpoint.carrier_density.resize(n_cells);
  checkpoint.mass_fraction.assign(m_names.size(), std::vector<double>(n_cells));
  for_each_interior(m_carrier_density.layout, [&](const Index3& cell) {
    const long at = m_topology.linear_index(cell);
    checkpoint.carrier_density[at] = m_carrier_density(cell);
    for (int tracer = 0; tracer < n_tracers(); ++tracer)
      checkpoint.mass_fraction[tracer][at] = m_mass_fraction[tracer](cell);
  });
  checkpoint.injected = m_injected;
  checkpoint.outflow = m_outflow;
  checkpoint.time = m_time;
  checkpoint.n_steps = m_n_steps;
  return checkpoint;
}

void TracerTransport::restore(const TracerCheckpoint& checkpoint) {
  const std::size_t n_cells = m_topology.grid.n_cells_total();
  FREEBOARD_CHECK(checkpoint.carrier_density.size() == n_cells, CaseError,
                  "tracer checkpoint: " << checkpoint.carrier_density.size() << " carrier densities for " << n_cells
                                        << " cells");
  FREEBOARD_CHECK(checkpoint.mass_fraction.size() == m_names.size() && checkpoint.injected.size() == m_names.size() &&
                      checkpoint.outflow.size() == m_names.size(),
                  CaseError, "tracer checkpoint: does not hold " << m_names.size() << " tracers");
  for (const std::vector<double>& fraction : checkpoint.mass_fraction)
    FREEBOARD_CHECK(fraction.size() == n_cells, CaseError,
                    "tracer checkpoint: " << fraction.size() << " mass fractions for " << n_cells << " cells");
  for_each_interior(m_carrier_density.layout, [&](const Index3& cell) {
    const long at = m_topology.linear_index(cell);
    m_carrier_density(cell) = checkpoint.carrier_density[at];
    for (int tracer = 0; tracer < n_tracers(); ++tracer)
      m_mass_fraction[tracer](cell) = checkpoint.mass_fraction[tracer][at];
  });
  m_injected = checkpoint.injected;
  m_outflow = checkpoint.outflow;
  m_time = checkpoint.time;
  m_n_steps = checkpoint.n_steps;
}

}  // namespace freeboard::scalar
