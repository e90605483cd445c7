// eruption_table: the files of `freeboard analyse eruptions` and of a run with [eruptions] on_the_fly: one row per
// eruption and the class frequencies of the run.
//
//   eruptions.csv         one row per eruption: track, t_e [s], cause, the pre-eruption dome (x_0, y_s(x_0),
//                         w, min delta [m]), d_b [m], u_b [m/s], the track's frames, alpha = u_b/u_i,
//                         tau_1, tau_2 [s], whether
//                         the window was complete, c_th, the time of peak release [s], the features (Q_tot,
//                         R, F_c, F_m, F_s, H, peaks, A, F_pre, the apex velocity at peak release [m/s],
//                         pocket), the cause, where the apex velocity came from (apex_velocity_source:
//                         `dome-particles`, the dome shell's particles, `surface-particles`, the
//                         surface's particles in the shell's columns once the shell has dispersed,
//                         `surface-rate`, dy_s/dt(x_0) for frames without particle velocities, or `none`
//                         without a release) and the class label and name (diagnostics/release_class.hpp)
//   release_classes.csv   one row per class: count, n, fraction and its Wilson 95 % interval, and the
//                         mean alpha of the class's eruptions that have one
//   eruptions.h5          the same table as one dataset per column in /eruptions, the release profiles
//                         q_before, q_after, xi_low, xi_high (eruptions x columns, kg/m^2 and -) and the
//                         class table in /eruptions/classes, with /run provenance
// NaN stands for what is unknown (alpha without u_i or for a track of fewer than 3 frames, the
// features of an eruption without release).
// Every file is written atomically (io/atomic_file.hpp).
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "diagnostics/eruption_event.hpp"
#include "diagnostics/release_frequencies.hpp"
#include "io/column_table.hpp"
#include "io/provenance.hpp"

namespace freeboard::analyse {

struct EruptionReport {
  std::vector<diagnostics::EruptionEvent> events;
  std::vector<double> regimes;  // alpha of each event [-]
  std::vector<diagnostics::ClassFrequency> frequencies;
};

// The report of `events` with u_i [m/s] (0: unknown).
EruptionReport eruption_report(std::vector<diagnostics::EruptionEvent> events,
                               double interstitial_minimum_fluidisation_velocity);

// The two tables: one row per eruption, and one per class (io/column_table.hpp).
io::ColumnTable eruption_table(const EruptionReport& report);
io::ColumnTable class_table(const EruptionReport& report);

// The key=value lines of the class frequencies on stdout (class_P1=, class_P1_fraction=, _lower_95=,
// _upper_95=, ... for every class), then eruptions_with_alpha= and mean_alpha= (over the eruptions
// that have an alpha).
void print_class_lines(const EruptionReport& report);

// eruptions.csv, release_classes.csv and eruptions.h5 into `directory`.
void write_eruption_files(const std::filesystem::path& directory, const EruptionReport& report,
                          const io::RunProvenance& provenance);

}  // namespace freeboard::analyse
