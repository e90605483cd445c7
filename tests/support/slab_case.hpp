// slab_case: the small coupled slab that the run, restart, resume and analysis tests share, as case
// text. A box 33 mm wide, 60 mm high and 9.6 mm thick (the reference bed's thickness) on 10 x 17 x 1
// gas cells of 3.3 x 3.5 mm (about the reference grid's 3.28 x 3.6 mm), beads of the default 1.2 mm
// glass filled from the bottom, and the reference cases' steps: 5 us for the DEM, 1e-4 s for the gas.
// Without [[boundary]] tables the default boundaries hold: the distributor at U_mf with the 9.84 mm
// jet in its middle (x from 11.6 to 21.4 mm), on from t = 0.
#pragma once

#include <string>

namespace freeboard::testing {

struct SlabCase {
  std::string end_time;     // [run] end_time, s, as the case writes it
  int particles = 400;      // [particles] count
  std::string fill_height;  // the top of the fill box, m, as the case writes it
};

// The [run], [domain], [flow] and [particles] tables. A test appends its own tables after them; each
// must start with its header, since a bare key would fall into [particles].
inline std::string slab_case_text(const SlabCase& slab) {
  return "[run]\nend_time = " + slab.end_time +
         "\ntime_step = 5e-6\n"
         "[domain]\nsize = [0.033, 0.06, 0.0096]\n"
         "[flow]\ncells = [10, 17, 1]\ntime_step = 1e-4\n"
         "[particles]\ncount = " +
         std::to_string(slab.particles) + "\nfill_box_max = [0.033, " + slab.fill_height + ", 0.0096]\n";
}

}  // namespace freeboard::testing
