// TracerCheckpoint: the whole state of tracer transport as plain numbers, for checkpoint files.
//
// Interior cell values in x-fastest order (the order of for_each_interior); restoring it into a
// TracerTransport built with the same grid, settings and tracers continues a run bitwise, because the
// integrator keeps nothing between flow steps (tracer_integrator.hpp). Says nothing about file formats
// (src/io).
#pragma once

#include <vector>

namespace freeboard::scalar {

struct TracerCheckpoint {
  std::vector<double> carrier_density;             // m [kg/m^3], one per interior cell
  std::vector<std::vector<double>> mass_fraction;  // c [-], per tracer, one per interior cell
  std::vector<double> injected;                    // cumulative tracer mass in through the boundary [kg]
  std::vector<double> outflow;                     // cumulative tracer mass out [kg]
  double time = 0.0;                               // [s]
  long n_steps = 0;
};

}  // namespace freeboard::scalar
