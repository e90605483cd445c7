// The default gas boundaries (see default_boundaries.hpp).
#include "casefile/default_boundaries.hpp"

#include <algorithm>

namespace freeboard::casefile {

namespace {

constexpr double distributor_superficial_velocity = 0.665;  // [m/s], U_mf (docs/model.md §23)
constexpr double orifice_superficial_velocity = 3.64;       // [m/s], the jet of the reference bed
constexpr double orifice_width = 9.84e-3;                   // [m], along x, centred on the bed
constexpr double outlet_pressure = 101325.0;                // [Pa], atmospheric

}  // namespace

flow::BoundarySet default_boundaries(const Vec3& domain_size) {
  const int x = index(Axis::x);
  const int z = index(Axis::z);
  flow::BoundarySet boundaries;

  flow::BoundaryCondition& distributor = boundaries.at(Axis::y, flow::Side::low);
  distributor.kind = flow::BoundaryKind::inflow;
  flow::InflowSegment whole_plate;
  whole_plate.to[x] = domain_size[x];
  whole_plate.to[z] = domain_size[z];
  whole_plate.superficial_velocity = distributor_superficial_velocity;
  flow::InflowSegment orifice = whole_plate;
  orifice.from[x] = std::max(0.0, (domain_size[x] - orifice_width) / 2.0);
  orifice.to[x] = std::min(domain_size[x], (domain_size[x] + orifice_width) / 2.0);
  orifice.superficial_velocity = orifice_superficial_velocity;
  distributor.segments = {whole_plate, orifice};

  flow::BoundaryCondition& outlet = boundaries.at(Axis::y, flow::Side::high);
  outlet.kind = flow::BoundaryKind::outlet;
  outlet.pressure = outlet_pressure;

  for (const flow::Side side : {flow::Side::low, flow::Side::high}) {
    boundaries.at(Axis::x, side).kind = flow::BoundaryKind::wall;
    boundaries.at(Axis::x, side).slip = flow::WallSlip::no_slip;
    boundaries.at(Axis::z, side).kind = flow::BoundaryKind::wall;
    boundaries.at(Axis::z, side).slip = flow::WallSlip::free_slip;
  }
  return boundaries;
}

}  // namespace freeboard::casefile
