// GasProperties: the equation of state and viscosity of the gas.
//
// Ideal gas at a fixed temperature, rho = p M / (R T) (docs/model.md §10; air at 298.15 K and 101325 Pa gives
// 1.1445 kg/m^3 with M = 0.028 kg/mol), or an incompressible gas of fixed density. The viscosity is
// constant (Newtonian stress, reference paper eq. 5).
#pragma once

namespace freeboard::flow {

inline constexpr double gas_constant = 8.314462618;  // R [J/(mol K)], CODATA 2018 exact value

enum class EquationOfState { ideal_gas, incompressible };

struct GasProperties {
  EquationOfState equation_of_state = EquationOfState::ideal_gas;
  double temperature = 298.15;  // [K]
  double molar_mass = 0.028;    // M [kg/mol]
  double viscosity = 1.8e-5;    // mu [Pa s]
  double density = 1.1445;      // [kg/m^3], used by the incompressible gas only

  // d rho / d p [s^2/m^2]: M/(RT) for the ideal gas, zero when incompressible.
  double compressibility() const {
    return equation_of_state == EquationOfState::ideal_gas ? molar_mass / (gas_constant * temperature) : 0.0;
  }
  // Density at absolute pressure `pressure` [Pa] -> [kg/m^3].
  double density_at(double pressure) const {
    return equation_of_state == EquationOfState::ideal_gas ? pressure * compressibility() : density;
  }
  friend bool operator==(const GasProperties&, const GasProperties&) = default;
};

}  // namespace freeboard::flow
