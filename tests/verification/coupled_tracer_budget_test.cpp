// The tracer budget of a coupled run closes: the tracer in the domain equals what was there at the
// start plus what came in minus what left through the outlet, to round-off.
//
// A small slab with the default boundaries (distributor at U_mf, the 9.84 mm jet from t = 0) and 400
// particles; a tracer tags the jet gas (c = 1) from the start and a second one starts at 0.5
// everywhere and is washed out by untagged gas. Over 400 gas steps (40 ms, long enough for the jet gas
// to reach the outlet 60 mm up) the budget must close to 1e-12 of the injected mass (the sums run over
// 170 cells and 400 steps of values of order 1e-9 kg: a few hundred round-offs), both tracers must
// have crossed the outlet, and every mass fraction of every sub-step must stay in [0, 1] (to 1e-12:
// the fluxes themselves carry the gas solver's round-off).
#include <omp.h>

#include <catch2/catch.hpp>

#include "run/case_to_dem.hpp"
#include "run/simulation.hpp"
#include "casefile/case_config.hpp"
#include "support/slab_case.hpp"

using namespace freeboard;

TEST_CASE("the tracer budget of a coupled run closes to round-off and stays bounded",
          "[coupling][verification][tracer]") {
  omp_set_num_threads(2);
  const casefile::CaseConfig config = casefile::read_case_text(testing::slab_case_text({"0.04", 400, "0.02"}) + R"(
[[tracer]]
name = "jet"
  [[tracer.injection]]
  from = [0.0116, 0.0, 0.0]
  to = [0.0214, 0.0, 0.0096]
[[tracer]]
name = "washed_out"
initial_mass_fraction = 0.5
)",
                                                               "coupled_tracer_budget_test.toml");
  run::Simulation simulation(config, run::initial_particles(config));
  REQUIRE(simulation.has_tracers());
  const scalar::TracerTransport& tracers = simulation.tracers();
  std::vector<double> initial;
  for (int k = 0; k < tracers.n_tracers(); ++k) initial.push_back(tracers.budget(k).in_domain);
  double smallest = 1.0, largest = 0.0;
  for (int step = 0; step < 400; ++step) {
    const run::LoopStepReport report = simulation.step();
    REQUIRE(report.tracers);
    smallest = std::min(smallest, report.tracers->smallest_mass_fraction);
    largest = std::max(largest, report.tracers->largest_mass_fraction);
  }
  const scalar::TracerBudget jet = tracers.budget(0);
  const scalar::TracerBudget washed_out = tracers.budget(1);
  INFO("jet: in " << jet.in_domain << " injected " << jet.injected << " out " << jet.outflow << " kg; washed out: in "
                  << washed_out.in_domain << " initial " << initial[1] << " out " << washed_out.outflow << " kg");
  CHECK(jet.injected > 0.0);
  CHECK(jet.outflow > 0.0);
  CHECK(washed_out.outflow > 0.1 * initial[1]);
  CHECK(washed_out.injected == 0.0);
  CHECK(std::abs(jet.in_domain - (initial[0] + jet.injected - jet.outflow)) <= 1e-12 * jet.injected);
  CHECK(std::abs(washed_out.in_domain - (initial[1] - washed_out.outflow)) <= 1e-12 * initial[1]);
  CHECK(smallest >= -1e-12);
  CHECK(largest <= 1.0 + 1e-12);
}
