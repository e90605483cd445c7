// Drag laws against the test vectors of docs/model.md §16 (Beetstra's F from the exact constants) and the
// case values and cross-check of docs/model.md §16 (beta at eps = 0.4 and |u - v| = 1.7 m/s: Beetstra
// 3552, Ergun 3390, Di Felice ~3253 kg/(m^3 s)).
#include <cmath>
#include <numbers>

#include "coupling/drag_law.hpp"
#include "support/approx.hpp"

using namespace freeboard::coupling;
using freeboard::testing::approx;

namespace {
constexpr double diameter = 1.2e-3, density = 1.1445, viscosity = 1.8e-5;
}

TEST_CASE("Beetstra's normalised drag matches the tabulated test vectors", "[coupling][unit]") {
  const double void_fractions[4] = {0.40, 0.60, 0.80, 0.95};
  const double reynolds[6] = {0.1, 1.0, 10.0, 50.0, 100.0, 500.0};
  const double table[4][6] = {{37.84598, 37.86540, 41.19451, 64.77091, 89.78942, 264.23077},
                              {11.81295, 11.84324, 13.46426, 21.78652, 30.74155, 92.27959},
                              {4.19599, 4.24901, 5.18716, 8.91585, 12.94777, 40.31571},
                              {1.76490, 1.83506, 2.46408, 4.60704, 6.88190, 21.96902}};
  for (int e = 0; e < 4; ++e)
    for (int r = 0; r < 6; ++r) {
      INFO("eps = " << void_fractions[e] << ", Re = " << reynolds[r]);
      // The table is rounded to five decimals: half a unit of the last one.
      CHECK(beetstra_normalised_drag(1.0 - void_fractions[e], reynolds[r]) == approx(table[e][r], 5e-6, 0.0));
    }
}

TEST_CASE("beta and K of each law at the reference bed's conditions", "[coupling][unit]") {
  // docs/model.md §16 case values (four figures given).
  CHECK(interphase_coefficient(DragLaw::beetstra, 0.4, 1.7, diameter, density, viscosity) == approx(3551.6, 0.0, 1e-4));
  CHECK(interphase_coefficient(DragLaw::beetstra, 0.6, 3.0, diameter, density, viscosity) == approx(1998.4, 0.0, 1e-4));
  CHECK(interphase_coefficient(DragLaw::beetstra, 0.9, 5.0, diameter, density, viscosity) == approx(408.6, 0.0, 2e-4));
  CHECK(particle_drag_coefficient(DragLaw::beetstra, 0.4, 1.7, diameter, density, viscosity) ==
        approx(5.356e-6, 0.0, 2e-4));
  // docs/model.md §16 cross-check: Gidaspow is Ergun at eps = 0.4; Di Felice "about 3253".
  CHECK(interphase_coefficient(DragLaw::gidaspow, 0.4, 1.7, diameter, density, viscosity) == approx(3390.0, 0.0, 1e-3));
  CHECK(interphase_coefficient(DragLaw::di_felice, 0.4, 1.7, diameter, density, viscosity) ==
        approx(3253.0, 0.0, 5e-3));
}

TEST_CASE("every law tends to Stokes drag for a lone sphere at low Reynolds number", "[coupling][unit]") {
  // eps -> 1, Re -> 0: K -> 3 pi mu d. Beetstra's F(0, Re -> 0) = 1; Wen-Yu adds 0.15 Re^0.687; Di
  // Felice's (0.63 + 4.8/sqrt(Re))^2 Re / 24 -> 0.96 (its C_d is not exactly 24/Re).
  const double stokes = 3.0 * std::numbers::pi * viscosity * diameter;
  const double tiny_slip = 1e-9;
  CHECK(particle_drag_coefficient(DragLaw::beetstra, 1.0, tiny_slip, diameter, density, viscosity) ==
        approx(stokes, 0.0, 1e-6));
  CHECK(particle_drag_coefficient(DragLaw::gidaspow, 1.0, tiny_slip, diameter, density, viscosity) ==
        approx(stokes, 0.0, 1e-4));
  CHECK(particle_drag_coefficient(DragLaw::di_felice, 1.0, tiny_slip, diameter, density, viscosity) ==
        approx(stokes * 4.8 * 4.8 / 24.0, 0.0, 1e-3));
  // At zero slip the coefficient stays finite (the Stokes limit), for a particle at rest in still gas.
  for (DragLaw law : {DragLaw::beetstra, DragLaw::gidaspow, DragLaw::di_felice})
    CHECK(std::isfinite(particle_drag_coefficient(law, 0.5, 0.0, diameter, density, viscosity)));
}

TEST_CASE("Beetstra's drag in a bidisperse cell: the polydisperse correction evaluated by hand", "[coupling][unit]") {
  // phi_1 = 0.3 of 1.2 mm and phi_2 = 0.2 of 0.6 mm: <d> = 0.5 / (0.3/1.2 + 0.2/0.6) mm = 0.857143 mm,
  // y = 1.4 and 0.7; at |u - v| = 1 m/s, rho = 1.2 kg/m^3, mu = 1.8e-5 Pa s: Re_<d> = 28.5714,
  // F(0.5, 28.5714) = 29.32980, K_i = 3 pi mu d_i eps F y_i = 4.179575e-6 and 1.044894e-6 kg/s
  // (evaluated outside the code, in double precision).
  const double mean = 0.5 / (0.3 / 1.2e-3 + 0.2 / 0.6e-3);
  CHECK(mean == approx(8.571428571e-4, 0.0, 1e-9));
  CHECK(beetstra_normalised_drag(0.5, 28.571428571) == approx(29.329804, 0.0, 1e-7));
  const double large = mixture_particle_drag_coefficient(DragLaw::beetstra, 0.5, 1.0, 1.2e-3, mean, 1.2, viscosity);
  const double small = mixture_particle_drag_coefficient(DragLaw::beetstra, 0.5, 1.0, 0.6e-3, mean, 1.2, viscosity);
  // Round-off only: the hand values carry seven digits.
  CHECK(large == approx(4.1795746e-6, 0.0, 1e-7));
  CHECK(small == approx(1.0448937e-6, 0.0, 1e-7));
  // The mixture's beta, sum n_i K_i, is that of a bed of its Sauter mean diameter: 18 mu eps phi F / <d>^2.
  const double beta = 0.3 * large / (std::numbers::pi / 6.0 * std::pow(1.2e-3, 3)) +
                      0.2 * small / (std::numbers::pi / 6.0 * std::pow(0.6e-3, 3));
  CHECK(beta == approx(interphase_coefficient(DragLaw::beetstra, 0.5, 1.0, mean, 1.2, viscosity), 0.0, 1e-12));
  CHECK(beta == approx(3233.6109, 0.0, 1e-7));
  // One size: the monodisperse law, bit for bit; the other laws use each particle's own diameter.
  CHECK(mixture_particle_drag_coefficient(DragLaw::beetstra, 0.5, 1.0, 1.2e-3, 1.2e-3, 1.2, viscosity) ==
        particle_drag_coefficient(DragLaw::beetstra, 0.5, 1.0, 1.2e-3, 1.2, viscosity));
  CHECK(mixture_particle_drag_coefficient(DragLaw::gidaspow, 0.5, 1.0, 0.6e-3, mean, 1.2, viscosity) ==
        particle_drag_coefficient(DragLaw::gidaspow, 0.5, 1.0, 0.6e-3, 1.2, viscosity));
}
