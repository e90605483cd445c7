// Drag laws: the gas-particle momentum exchange coefficient of one particle, as pure functions.
//
// Each law gives the per-particle coefficient K = V_p beta / (1 - eps) [kg/s] of the reference paper's
// particle equation (eq. 1), m dv/dt = ... + K (u - v), with eps the local void fraction, |u - v| the
// interstitial slip and Re = eps rho |u - v| d / mu the Reynolds number of the superficial slip
// (docs/model.md §16). beta = K (1 - eps) / V_p is the coefficient of the gas equation (eq. 4, model A).
//   Beetstra, van der Hoef & Kuipers (2007), AIChE J. 53, 489, eq. 16 (docs/model.md §16):
//     K = 3 pi mu d eps F(phi, Re), phi = 1 - eps, with F the normalised drag below; the default.
//   Gidaspow (1994, Multiphase Flow and Fluidization): Ergun (1952) for eps <= 0.8,
//     beta = 150 phi^2 mu / (eps d^2) + 1.75 phi rho |u - v| / d, and Wen & Yu (1966) above,
//     beta = (3/4) C_d eps phi rho |u - v| eps^-2.65 / d, C_d = 24/Re (1 + 0.15 Re^0.687) (0.44 above Re 1000).
//   Di Felice (1994), Int. J. Multiphase Flow 20, 153, in CFDEM's model-A form (docs/model.md §16):
//     K = (1/8) C_d rho pi d^2 eps^(2 - chi) |u - v|, C_d = (0.63 + 4.8 / sqrt(Re))^2,
//     chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2).
// Mixtures (docs/model.md §16): Beetstra's polydisperse correction, in the model-A form that goes with
// the separate -V_p grad p of the particle equation, K_i = 3 pi mu d_i eps F(phi, Re_<d>) y_i with
// y_i = d_i / <d>, <d> the local Sauter mean diameter and Re_<d> = eps rho |u - v_i| <d> / mu. The two
// other laws take each particle's own diameter.
#pragma once

namespace freeboard::coupling {

enum class DragLaw { beetstra, gidaspow, di_felice };

// Beetstra's F(phi, Re): the drag force over the Stokes drag 3 pi mu d U of the superficial slip U.
double beetstra_normalised_drag(double solid_fraction, double reynolds_number);

// K = V_p beta / (1 - eps) [kg/s] for a particle of `diameter` [m] at void fraction `void_fraction`,
// interstitial slip speed `slip_speed` [m/s], gas density [kg/m^3] and viscosity [Pa s].
double particle_drag_coefficient(DragLaw law, double void_fraction, double slip_speed, double diameter,
                                 double gas_density, double gas_viscosity);

// K [kg/s] of a particle of `diameter` [m] in a mixture whose local Sauter mean diameter is
// `sauter_mean_diameter` [m]; the other arguments as above. Equals particle_drag_coefficient when the
// two diameters are equal.
double mixture_particle_drag_coefficient(DragLaw law, double void_fraction, double slip_speed, double diameter,
                                         double sauter_mean_diameter, double gas_density, double gas_viscosity);

// beta [kg/(m^3 s)] of the gas equation, from the same arguments.
double interphase_coefficient(DragLaw law, double void_fraction, double slip_speed, double diameter, double gas_density,
                              double gas_viscosity);

}  // namespace freeboard::coupling
