// TimeAverages: time-averaged gas and particle fields of a run from a set start time (docs/model.md §20; the
// reference paper's Fig. 5 averages the gas velocity over a bubbling bed).
//
// Every gas step after `start_time` adds a sample weighted by its length dt, so that the means are time
// averages even if the step changed: <q> = sum q dt / sum dt for the void fraction eps and the
// interstitial and superficial gas velocity u and U at cell centres (flow/cell_centred_velocity.hpp).
// The particle velocity is the solids-volume-weighted average of the particles whose centres lie in a
// cell, <v_p> = sum dt sum_i V_i v_i / sum dt sum_i V_i (the mass-weighted mean velocity of the solids
// that passed through the cell), NaN where no particle ever was, deposited by the same function as the
// instantaneous particle velocity of a gas frame (particle_cell_velocity.hpp). The running sums are the state; they
// are saved in checkpoints as they are, so a resumed run averages on bit for bit.
// Deliberately not here: files (io/average_fields.hpp), bubbles and other instantaneous diagnostics.
#pragma once

#include <vector>

#include "core/grid_field.hpp"
#include "dem/particles.hpp"
#include "flow/flow_state.hpp"

namespace freeboard::diagnostics {

// The running sums, as plain numbers: interior cells in x-fastest order, vectors as 3 per cell.
struct TimeAverageSums {
  double start_time = 0.0;    // [s] samples after this time count
  double sampled_time = 0.0;  // sum dt [s]
  long n_samples = 0;
  double first_sample_time = 0.0;             // [s] end time of the first sample
  double last_sample_time = 0.0;              // [s] end time of the last sample
  std::vector<double> void_fraction;          // sum eps dt [s]
  std::vector<double> interstitial_velocity;  // sum u dt [m]
  std::vector<double> superficial_velocity;   // sum U dt [m]
  std::vector<double> particle_momentum;      // sum dt sum V v [m^4]
  std::vector<double> particle_volume;        // sum dt sum V [m^3 s]
};

// The means of the sums (NaN where there is nothing to average).
struct TimeAverageFields {
  std::vector<double> void_fraction, interstitial_velocity, superficial_velocity, particle_velocity;
};

class TimeAverages {
 public:
  TimeAverages(const StaggeredGrid& grid, double start_time);

  // Adds the state at `time` [s], the end of a gas step of `time_step` [s], if time > start_time.
  void add_sample(double time, double time_step, const flow::FlowState& gas, const dem::Particles& particles);

  bool has_samples() const { return m_sums.n_samples > 0; }
  const TimeAverageSums& sums() const { return m_sums; }
  // Replaces the sums by checkpointed ones; throws IoError when their sizes do not fit the grid.
  void restore(TimeAverageSums sums);
  TimeAverageFields means() const;
  const StaggeredGrid& grid() const { return m_grid; }

 private:
  StaggeredGrid m_grid;
  TimeAverageSums m_sums;
};

}  // namespace freeboard::diagnostics
