// Regression: cases/hydrostatic (issue 4). Water column at rest in a tank, with
// gc_minimum, hyperviscosity and the extrapolated surface pressure (the scene's
// comment); one run of the case is shared by the tests of this suite. Measured:
// wall profile 1.15% RMS, bottom 0.55%, late kinetic energy 0.85% of the peak.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "tests/fluid/hydrostatic_run.hpp"

namespace mpsfsi {
namespace {

class HydrostaticCase : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { r_ = test::run_hydrostatic("cases/hydrostatic/scene.yaml", "hydrostatic").release(); }
  static void TearDownTestSuite() { delete r_; r_ = nullptr; }
  static test::HydrostaticRun* r_;
};
test::HydrostaticRun* HydrostaticCase::r_ = nullptr;

// One test for the pressure checks (ctest runs every test in its own process,
// and each process runs the case once).
TEST_F(HydrostaticCase, WallPressureWithinTwoPercentAndNoCrossing) {
  EXPECT_GE(r_->result.profile_points, 20);  // the 21 rows of the left wall's inner layer under the surface
  EXPECT_LT(r_->result.profile_rms, 0.02);   // issue 4: RMS over depth within 2% of rho g h
  EXPECT_LT(r_->result.bottom_error, 0.02);  // issue 4: bottom pressure within 2% of rho g h
  EXPECT_FALSE(r_->crossed);                 // issue 4: no particle crosses a wall
  for (const auto& c : r_->checks) EXPECT_TRUE(c.pass) << c.name << " measured " << c.measured << ": " << c.note;
}

TEST_F(HydrostaticCase, KineticEnergyDecays) {
  // Issue 4: after settling the kinetic energy must decay. Criterion: the mean
  // over the last 0.3 s below a tenth of the peak of the first 0.3 s (the
  // settling of the initial lattice). Measured: 0.85% of it (scene.yaml's
  // gc_minimum + hyperviscosity; the paper's defaults in plain.yaml do not decay).
  EXPECT_LT(r_->ke_late_mean, 0.1 * r_->ke_early_peak);
  // summary.json carries the same criterion (the scene's kinetic_energy check)
  test::expect_energy_check_agrees(*r_);
  EXPECT_TRUE(r_->energy_check.pass) << r_->energy_check.note;
}

// The force of the water on the walls (the fluid_force field, summed).
TEST_F(HydrostaticCase, LeftWallCarriesHalfRhoGHSquared) { test::expect_left_wall_force(*r_); }
TEST_F(HydrostaticCase, WallsCarryTheWeightOfTheWater) { test::expect_weight_on_the_walls(*r_); }

}  // namespace
}  // namespace mpsfsi
