#include "flow/momentum_equation.hpp"

#include <algorithm>
#include <cmath>

#include "flow/boundary_fill.hpp"

namespace freeboard::flow {

namespace {

constexpr Side side_of(int direction) { return direction < 0 ? Side::low : Side::high; }

// Storage offsets of one momentum control volume (the CV of face I normal to a) in every field it
// reads: the stencil walks by strides instead of rebuilding index triples (the assembly is the
// solver's hottest loop after the pressure factorisation).
struct ControlVolume {
  long face[3];     // offset of index I in the face layout of each axis
  long cell;        // offset of cell I (above the face) in the cell layout
  long cell_below;  // offset of cell I - e_a
};

struct Strides {
  long face[3][3];  // face[d][b]: stride along b in the face layout of axis d
  long cell[3];
};

// The explicit stress eps mu (du_b/dx_a - delta_ab (2/3) div u) on the CV face in `direction` along b
// [Pa]; `void_fraction_at_face` is eps on that CV face.
double explicit_stress(const MomentumContext& context, const Strides& strides, const ControlVolume& cv, int a, int b,
                       int direction, double void_fraction_at_face) {
  const FaceVector& velocity = context.state.velocity;
  const double viscosity = context.gas.viscosity;
  if (b == a) {
    // At the centre of the cell above (direction +1) or below (-1); its lower faces share index I or I - e_a.
    const long shift = direction > 0 ? 0 : 1;
    double divergence = 0.0;
    for (int d = 0; d < 3; ++d) {
      const long lower = cv.face[d] - shift * strides.face[d][a];
      const std::vector<double>& u = velocity.component[d].values;
      divergence += (u[lower + strides.face[d][d]] - u[lower]) / context.grid.spacing[d];
    }
    const std::vector<double>& u = velocity.component[a].values;
    const long lower = cv.face[a] - shift * strides.face[a][a];
    const double normal_gradient = (u[lower + strides.face[a][a]] - u[lower]) / context.grid.spacing[a];
    return void_fraction_at_face * viscosity * (normal_gradient - 2.0 / 3.0 * divergence);
  }
  // At the edge: u_b on the faces normal to b of the cells above and below, on the side of `direction`.
  const std::vector<double>& u = velocity.component[b].values;
  const long upper_cell_face = cv.face[b] + (direction > 0 ? strides.face[b][b] : 0);
  const long lower_cell_face = upper_cell_face - strides.face[b][a];
  return void_fraction_at_face * viscosity * (u[upper_cell_face] - u[lower_cell_face]) / context.grid.spacing[a];
}

// What every row of one component reads: the context, the component's axis, the strides and the
// fields at the latest iterate.
struct ComponentStencil {
  const MomentumContext& context;
  Axis axis;
  int a;
  Strides strides;
  const FieldLayout& layout;                 // of the faces normal to a
  const std::vector<double>& velocity;       // u_a on those faces [m/s]
  const std::vector<double>& void_fraction;  // eps at cell centres
  double volume;                             // of one control volume [m^3]
};

// The coefficients of one row as they accumulate: a_P [kg/s], b [N] and sum a_nb u_nb [N].
struct RowTerms {
  double diagonal = 0.0;
  double source = 0.0;
  double neighbour_product = 0.0;  // at the latest iterate, for the residual
};

// The two body forces of a row [N], which also scale its residual.
struct BodyForces {
  double pressure;
  double gravity;
};

// The flux and void fraction on one face of a control volume.
struct ControlVolumeFace {
  double flux;           // outward mass flux [kg/s]
  double void_fraction;  // eps on that face
};

// A face beside the control volume along b: its storage offset, its row (negative for a fixed or
// ghost face) and its coordinate along b.
struct Neighbour {
  long offset;
  int row;
  int coordinate;
};

Strides strides_of(const FlowState& state) {
  Strides strides;
  for (Axis d : all_axes)
    for (Axis b : all_axes) strides.face[index(d)][index(b)] = state.velocity[d].layout.stride(b);
  for (Axis b : all_axes) strides.cell[index(b)] = state.pressure.layout.stride(b);
  return strides;
}

ControlVolume control_volume_at(const ComponentStencil& stencil, const Index3& face) {
  const FlowState& state = stencil.context.state;
  ControlVolume cv;
  for (Axis d : all_axes) cv.face[index(d)] = state.velocity[d].layout.offset(face);
  cv.cell = state.pressure.layout.offset(face);
  cv.cell_below = cv.cell - stencil.strides.cell[stencil.a];
  return cv;
}

// Transient term, pressure gradient, gravity and interphase exchange; the first terms of the row.
BodyForces add_transient_and_body_forces(const ComponentStencil& stencil, const ControlVolume& cv, RowTerms& terms) {
  const MomentumContext& context = stencil.context;
  const FlowState& state = context.state;
  const StaggeredGrid& grid = context.grid;
  const Axis axis = stencil.axis;
  const double volume = stencil.volume;
  const long here = cv.face[stencil.a];
  const double face_void_fraction = state.face_void_fraction[axis].values[here];
  const double face_density = 0.5 * (state.density.values[cv.cell_below] + state.density.values[cv.cell]);
  auto face_average = [&](const CellField& field) {
    return 0.5 * (field.values[cv.cell_below] + field.values[cv.cell]);
  };

  terms.diagonal = context.derivative.current * face_average(state.void_density) * volume / context.time_step;
  terms.source = (context.derivative.previous * face_average(state.previous_void_density) *
                      state.previous_velocity[axis].values[here] -
                  context.derivative.before_previous * face_average(state.before_previous_void_density) *
                      state.before_previous_velocity[axis].values[here]) *
                 volume / context.time_step;
  const BodyForces forces{-face_void_fraction *
                              (state.pressure.values[cv.cell] - state.pressure.values[cv.cell_below]) *
                              grid.face_area(axis),
                          face_void_fraction * face_density * context.gravity[stencil.a] * volume};
  terms.source += forces.pressure + forces.gravity;
  terms.diagonal += context.interphase.implicit_coefficient[axis].values[here] * volume;
  terms.source += context.interphase.explicit_source[axis].values[here] * volume;
  return forces;
}

// The CV face in `direction` along b: the outward mass flux is the average of the two continuity-cell
// fluxes it cuts.
ControlVolumeFace control_volume_face(const ComponentStencil& stencil, const ControlVolume& cv, int b, int direction) {
  const FlowState& state = stencil.context.state;
  const int a = stencil.a;
  const std::vector<double>& void_fraction = stencil.void_fraction;
  if (b == a) {
    const std::vector<double>& f = state.mass_flux[stencil.axis].values;
    const long here = cv.face[a];
    return {direction * 0.5 * (f[here] + f[here + direction * stencil.strides.face[a][a]]),
            void_fraction[direction > 0 ? cv.cell : cv.cell_below]};
  }
  const std::vector<double>& f = state.mass_flux.component[b].values;
  const long upper = cv.face[b] + (direction > 0 ? stencil.strides.face[b][b] : 0);
  const long beside = direction * stencil.strides.cell[b];
  return {direction * 0.5 * (f[upper] + f[upper - stencil.strides.face[b][a]]),
          0.25 * (void_fraction[cv.cell_below] + void_fraction[cv.cell] + void_fraction[cv.cell_below + beside] +
                  void_fraction[cv.cell + beside])};
}

// Deferred correction towards the bounded face value, from the latest iterate.
void add_deferred_correction(const ComponentStencil& stencil, const Index3& face, long here, const Neighbour& neighbour,
                             int b, int direction, double flux, RowTerms& terms) {
  const MomentumContext& context = stencil.context;
  const std::vector<double>& velocity = stencil.velocity;
  const long step = stencil.strides.face[stencil.a][b];
  const bool outward = flux > 0.0;
  const long upwind = outward ? here : neighbour.offset;
  const long downwind = outward ? neighbour.offset : here;
  int far_coordinate = outward ? face[b] - direction : neighbour.coordinate + direction;
  // Beyond the single ghost layer a periodic axis continues through its image; elsewhere the
  // far-upwind point is outside the domain and the face stays first-order upwind.
  const int last = stencil.layout.interior()[b];
  if (context.boundaries.is_periodic(all_axes[b]) && (far_coordinate < -1 || far_coordinate > last))
    far_coordinate += far_coordinate < 0 ? context.grid.n_cells[b] : -context.grid.n_cells[b];
  if (far_coordinate >= -1 && far_coordinate <= last)
    terms.source -=
        flux * tvd_face_correction(context.settings.convection, velocity[here + (far_coordinate - face[b]) * step],
                                   velocity[upwind], velocity[downwind]);
}

// Upwind convection and diffusion to a neighbour that is an unknown (a matrix link) or a fixed
// boundary face along a (a known value in the source), and the deferred correction.
void add_neighbour_link(const ComponentStencil& stencil, const Index3& face, int row, long here,
                        const Neighbour& neighbour, int b, int direction, const ControlVolumeFace& cv_face,
                        double diffusion, RowTerms& terms, LinearSystem& system, MomentumCoefficients& coefficients) {
  const double flux = cv_face.flux;
  const double link = diffusion + std::max(-flux, 0.0);
  terms.diagonal += diffusion + std::max(flux, 0.0);
  if (neighbour.row >= 0) {
    system.entries.emplace_back(row, neighbour.row, -link);
    coefficients.neighbour_sum[row] += link;
    terms.neighbour_product += link * stencil.velocity[neighbour.offset];
  } else {
    terms.source += link * stencil.velocity[neighbour.offset];
  }
  add_deferred_correction(stencil, face, here, neighbour, b, direction, flux, terms);
}

// A ghost neighbour: beyond an outlet face along a (zero gradient), or across a side wall, inflow or
// outlet (the same closure the ghost fill uses).
void add_ghost_neighbour(const ComponentStencil& stencil, int b, int direction, double flux, double diffusion, double u,
                         RowTerms& terms) {
  const TangentialClosure closure =
      b == stencil.a ? TangentialClosure{}
                     : tangential_closure(stencil.context.boundaries, stencil.axis, all_axes[b], side_of(direction));
  if (closure.is_dirichlet) {
    terms.diagonal += 2.0 * diffusion;
    terms.source += 2.0 * diffusion * closure.value - flux * closure.value;
  } else if (flux > 0.0) {
    terms.diagonal += flux;
  } else {
    terms.source -= flux * u;  // inflow through a zero-gradient side carries the lagged value
  }
}

// The row of the face `face`: its terms, its links and its share of the residual.
void assemble_row(const ComponentStencil& stencil, const UnknownNumbering& numbering, int row, LinearSystem& system,
                  MomentumCoefficients& coefficients, MomentumResidual& residual) {
  const MomentumContext& context = stencil.context;
  const StaggeredGrid& grid = context.grid;
  const int a = stencil.a;
  const Index3 face = numbering.index_of_row(row);
  const ControlVolume cv = control_volume_at(stencil, face);
  const long here = cv.face[a];
  const double u = stencil.velocity[here];

  // 1. Transient term, pressure gradient, gravity and interphase exchange.
  RowTerms terms;
  const BodyForces forces = add_transient_and_body_forces(stencil, cv, terms);

  // 2. Convection, diffusion and the explicit stress through the six faces of the control volume.
  for (int b = 0; b < 3; ++b) {
    const double area = stencil.volume / grid.spacing[b];
    const long step = stencil.strides.face[a][b];
    for (int direction : {-1, 1}) {
      const ControlVolumeFace cv_face = control_volume_face(stencil, cv, b, direction);
      const double diffusion = context.gas.viscosity * area / grid.spacing[b] * cv_face.void_fraction;
      terms.source +=
          direction * area * explicit_stress(context, stencil.strides, cv, a, b, direction, cv_face.void_fraction);

      const long neighbour_offset = here + direction * step;
      const Neighbour neighbour{neighbour_offset, numbering.row_at_offset(neighbour_offset), face[b] + direction};
      const bool is_fixed_boundary_face =
          b == a && neighbour.row < 0 && (neighbour.coordinate == 0 || neighbour.coordinate == grid.n_cells[a]);
      if (neighbour.row >= 0 || is_fixed_boundary_face)
        add_neighbour_link(stencil, face, row, here, neighbour, b, direction, cv_face, diffusion, terms, system,
                           coefficients);
      else add_ghost_neighbour(stencil, b, direction, cv_face.flux, diffusion, u, terms);
    }
  }

  // 3. The residual of the unrelaxed row, then under-relaxation (Patankar 1980):
  //    a_P / alpha u = sum a_nb u_nb + b + (1 - alpha) / alpha a_P u*.
  residual.absolute += std::fabs(terms.source - terms.diagonal * u + terms.neighbour_product);
  residual.scale += std::fabs(terms.diagonal * u) + std::fabs(forces.pressure) + std::fabs(forces.gravity);
  const double relaxed = terms.diagonal / context.settings.velocity_relaxation;
  system.entries.emplace_back(row, row, relaxed);
  system.right_hand_side[row] = terms.source + (relaxed - terms.diagonal) * u;
  coefficients.relaxed_diagonal[row] = relaxed;
}

}  // namespace

MomentumResidual assemble_momentum(const MomentumContext& context, Axis axis, const UnknownNumbering& numbering,
                                   LinearSystem& system, MomentumCoefficients& coefficients) {
  const FlowState& state = context.state;
  const ComponentStencil stencil{context,
                                 axis,
                                 index(axis),
                                 strides_of(state),
                                 state.velocity[axis].layout,
                                 state.velocity[axis].values,
                                 state.void_fraction.values,
                                 context.grid.cell_volume()};
  const int n_rows = numbering.n_rows();
  system.reset(n_rows);
  coefficients.relaxed_diagonal.assign(n_rows, 0.0);
  coefficients.neighbour_sum.assign(n_rows, 0.0);
  MomentumResidual residual;
  for (int row = 0; row < n_rows; ++row) assemble_row(stencil, numbering, row, system, coefficients, residual);
  return residual;
}

}  // namespace freeboard::flow
