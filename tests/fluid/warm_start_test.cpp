// The warm start of the PPE (warm_start: true, the default): the solve starts
// from each particle's last pressure (fluid/mps_fluid.cpp). The solvers' own
// tests show that a guess is used (PpeSolver.WarmStartFromTheSolutionNeeds...);
// this one shows that the fluid hands the last pressure to them and that it
// pays where the pressure is predictable from step to step (docs/fluid.md,
// "Warm start with the divergence source").
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "tests/fluid/case_runner.hpp"

namespace mpsfsi {
namespace {

// Mean PPE iterations over the first `steps` steps of cases/dam_break (L/20,
// cg_ic to 1e-8) with the mixed source and the options it needs
// ("Divergence sources"), at a fixed dt of 0.25 ms (Courant number below 0.01
// in these steps: the column has just begun to fall).
double mean_iterations(bool warm, int steps) {
  test::CaseRun c("cases/dam_break/scene.yaml",
                  {"physics.fluid.source=mixed", "physics.fluid.gradient=gc_minimum",
                   "physics.fluid.hyperviscosity=2.5e-8", "physics.fluid.dt.mode=fixed", "time.dt=0.00025",
                   std::string("physics.fluid.warm_start=") + (warm ? "true" : "false")});
  c.steps(steps);
  double sum = 0.0;
  std::printf("%s:", warm ? "warm" : "cold");
  for (const auto& r : c.fluid->records()) {
    sum += r.iterations;
    std::printf(" %d", r.iterations);
  }
  std::printf("\n");
  return sum / static_cast<double>(c.fluid->records().size());
}

// Measured: 15.00 iterations per step warm (17 in the first step, which has
// nothing to start from, falling to 14), 17.00 cold in every step (-11.8 %).
// The bound of 0.94 is half the measured cut: it holds against small changes
// of the solver or the case, and fails when the last pressure is not handed to
// the solver (ratio 1).
TEST(WarmStart, CutsTheIterationsOfTheMixedSourceWhileTheFlowIsSmooth) {
  const int steps = 25;
  const double warm = mean_iterations(true, steps), cold = mean_iterations(false, steps);
  std::printf("PPE iterations per step over %d steps: warm %.2f, cold %.2f (ratio %.3f)\n", steps, warm, cold,
              warm / cold);
  EXPECT_LE(warm, 0.94 * cold);
}

}  // namespace
}  // namespace mpsfsi
