#include "scalar/tracer_rates.hpp"

#include <algorithm>

#include "scalar/carrier_density.hpp"
#include "scalar/tracer_advection.hpp"
#include "scalar/tracer_diffusion.hpp"

namespace freeboard::scalar {

TracerRates::TracerRates(const TracerTopology& topology, TvdLimiter limiter, std::vector<double> diffusivities)
    : m_topology(topology),
      m_limiter(limiter),
      m_diffusivities(std::move(diffusivities)),
      m_fixed_sides(m_diffusivities.size()),
      m_layout{topology.grid.n_cells_total(), int(m_diffusivities.size())},
      m_density(topology.grid, 0.0),
      m_mass_fraction(topology.grid, 0.0),
      m_rate(topology.grid, 0.0) {}

void TracerRates::load_density(double tau) {
  carrier_density_at(*m_inputs.start_density, *m_inputs.density_rate, tau, m_density);
}

void TracerRates::load_mass_fraction(int tracer, const double* state) {
  const double* density = state + m_layout.first_cell(tracer);
  for_each_interior(m_mass_fraction.layout, [&](const Index3& cell) {
    m_mass_fraction(cell) = density[m_topology.linear_index(cell)] / m_density(cell);
  });
  std::fill(m_rate.values.begin(), m_rate.values.end(), 0.0);
}

void TracerRates::store_rate(int tracer, double* rate) const {
  double* out = rate + m_layout.first_cell(tracer);
  for_each_interior(m_rate.layout, [&](const Index3& cell) { out[m_topology.linear_index(cell)] = m_rate(cell); });
}

void TracerRates::advection(double tau, const double* state, double* rate) {
  add_rates(tau, state, rate, true, std::nullopt);
}

void TracerRates::diffusion(double tau, const double* state, double* rate, DiffusionPart part) {
  add_rates(tau, state, rate, false, part);
}

void TracerRates::total(double tau, const double* state, double* rate) {
  add_rates(tau, state, rate, true, DiffusionPart::full);
}

void TracerRates::add_rates(double tau, const double* state, double* rate, bool with_advection,
                            std::optional<DiffusionPart> diffusion) {
  load_density(tau);
  for (int tracer = 0; tracer < m_layout.n_tracers; ++tracer) {
    load_mass_fraction(tracer, state);
    BoundaryFlow boundary;
    if (with_advection) {
      fill_mass_fraction_ghosts(m_topology, *m_inputs.mass_flux, (*m_inputs.inflow_mass_fraction)[tracer],
                                m_mass_fraction);
      boundary = add_advection_rate(m_topology, m_limiter, *m_inputs.mass_flux, m_mass_fraction, m_rate);
    }
    const double diffused_in = diffusion
                                   ? add_diffusion_rate(m_topology, m_diffusivities[tracer], m_density, m_mass_fraction,
                                                        m_fixed_sides[tracer], *diffusion, m_rate)
                                   : 0.0;
    store_rate(tracer, rate);
    // Without advection the diffused mass alone, so that its sign of zero is kept.
    rate[m_layout.injected_entry(tracer)] = with_advection ? boundary.inflow + diffused_in : diffused_in;
    rate[m_layout.outflow_entry(tracer)] = boundary.outflow;
  }
}

void TracerRates::mass_fraction_range(double tau, const double* state, double& smallest, double& largest) {
  load_density(tau);
  for (int tracer = 0; tracer < m_layout.n_tracers; ++tracer) {
    const double* density = state + m_layout.first_cell(tracer);
    for_each_interior(m_density.layout, [&](const Index3& cell) {
      const double value = density[m_topology.linear_index(cell)] / m_density(cell);
      smallest = std::min(smallest, value);
      largest = std::max(largest, value);
    });
  }
}

}  // namespace freeboard::scalar
