#include "coupling/drag_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/sphere.hpp"

namespace freeboard::coupling {

namespace {

// Below this Reynolds number the inertial corrections are zero to double precision; it keeps the
// negative powers of Re finite for a particle at rest relative to the gas (docs/model.md §16).
constexpr double smallest_reynolds = 1e-12;

// Wen & Yu's drag coefficient of a sphere.
double wen_yu_drag_coefficient(double reynolds) {
  if (reynolds >= 1000.0) return 0.44;
  return 24.0 / reynolds * (1.0 + 0.15 * std::pow(reynolds, 0.687));
}

}  // namespace

double beetstra_normalised_drag(double solid_fraction, double reynolds_number) {
  const double phi = std::max(solid_fraction, 0.0), eps = 1.0 - phi;
  const double re = std::max(reynolds_number, smallest_reynolds);
  const double viscous = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
  const double inertial = 0.413 * re / (24.0 * eps * eps) * (1.0 / eps + 3.0 * phi * eps + 8.4 * std::pow(re, -0.343)) /
                          (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -(1.0 + 4.0 * phi) / 2.0));
  return viscous + inertial;
}

double particle_drag_coefficient(DragLaw law, double void_fraction, double slip_speed, double diameter,
                                 double gas_density, double gas_viscosity) {
  // An interpolated void fraction may exceed one by round-off; sqrt(phi) must not see it.
  const double eps = std::min(void_fraction, 1.0), phi = 1.0 - eps;
  const double reynolds = std::max(eps * gas_density * slip_speed * diameter / gas_viscosity, smallest_reynolds);
  // The slip that goes with the clamped Re, so that K keeps its finite Stokes limit at zero slip.
  const double slip = reynolds * gas_viscosity / (eps * gas_density * diameter);
  switch (law) {
    case DragLaw::beetstra:
      return 3.0 * std::numbers::pi * gas_viscosity * diameter * eps * beetstra_normalised_drag(phi, reynolds);
    case DragLaw::gidaspow: {
      // beta / (1 - eps) of Ergun or Wen-Yu, times V_p.
      const double per_solid =
          eps <= 0.8
              ? 150.0 * phi * gas_viscosity / (eps * diameter * diameter) + 1.75 * gas_density * slip / diameter
              : 0.75 * wen_yu_drag_coefficient(reynolds) * eps * gas_density * slip * std::pow(eps, -2.65) / diameter;
      return per_solid * sphere_volume(0.5 * diameter);
    }
    case DragLaw::di_felice: {
      const double drag_coefficient = std::pow(0.63 + 4.8 / std::sqrt(reynolds), 2);
      const double chi = 3.7 - 0.65 * std::exp(-0.5 * std::pow(1.5 - std::log10(reynolds), 2));
      return 0.125 * drag_coefficient * gas_density * std::numbers::pi * diameter * diameter *
             std::pow(eps, 2.0 - chi) * slip;
    }
  }
  return 0.0;
}

double mixture_particle_drag_coefficient(DragLaw law, double void_fraction, double slip_speed, double diameter,
                                         double sauter_mean_diameter, double gas_density, double gas_viscosity) {
  if (law != DragLaw::beetstra || diameter == sauter_mean_diameter)
    return particle_drag_coefficient(law, void_fraction, slip_speed, diameter, gas_density, gas_viscosity);
  // 3 pi mu <d> eps F(phi, Re_<d>), the law at the mean diameter, times d_i/<d> (Stokes scaling) times y_i.
  const double ratio = diameter / sauter_mean_diameter;
  return particle_drag_coefficient(law, void_fraction, slip_speed, sauter_mean_diameter, gas_density, gas_viscosity) *
         ratio * ratio;
}

double interphase_coefficient(DragLaw law, double void_fraction, double slip_speed, double diameter, double gas_density,
                              double gas_viscosity) {
  return particle_drag_coefficient(law, void_fraction, slip_speed, diameter, gas_density, gas_viscosity) *
         (1.0 - void_fraction) / sphere_volume(0.5 * diameter);
}

}  // namespace freeboard::coupling
