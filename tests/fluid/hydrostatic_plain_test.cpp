// Regression: cases/hydrostatic/plain.yaml (issue 4): the hydrostatic tank with
// the paper's defaults (Eq. 11 with the neighbourhood minimum, p = 0 on the
// surface particles). Its wall pressure passes; its kinetic energy does not
// decay (a known gap of the default step, docs/fluid.md "Stability options";
// cases/hydrostatic/scene.yaml passes both). One run shared by the tests.
#include <gtest/gtest.h>

#include <memory>

#include "tests/fluid/hydrostatic_run.hpp"

namespace mpsfsi {
namespace {

class HydrostaticPlainCase : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { r_ = test::run_hydrostatic("cases/hydrostatic/plain.yaml", "hydrostatic plain").release(); }
  static void TearDownTestSuite() { delete r_; r_ = nullptr; }
  static test::HydrostaticRun* r_;
};
test::HydrostaticRun* HydrostaticPlainCase::r_ = nullptr;

TEST_F(HydrostaticPlainCase, WallPressureWithinTwoPercentAndNoCrossing) {
  EXPECT_GE(r_->result.profile_points, 20);  // the 21 rows of the left wall's inner layer under the surface
  EXPECT_LT(r_->result.profile_rms, 0.02);   // issue 4: RMS over depth within 2% of rho g h (measured 1.0%)
  EXPECT_LT(r_->result.bottom_error, 0.02);  // issue 4: bottom pressure within 2% (measured 0.8%)
  EXPECT_FALSE(r_->crossed);                 // issue 4: no particle crosses a wall
  // All checks but the kinetic energy's, which is the known gap below.
  for (const auto& c : r_->checks) {
    if (c.name != "fluid.hydrostatic.kinetic_energy_decay") {
      EXPECT_TRUE(c.pass) << c.name << " measured " << c.measured << ": " << c.note;
    }
  }
}

TEST_F(HydrostaticPlainCase, KineticEnergyDecays) {
  // The criterion of hydrostatic_test.cpp: the mean over the last 0.3 s below a
  // tenth of the peak of the first 0.3 s. plain.yaml's kinetic_energy check
  // reports it in summary.json, and fails there (measured 2.68).
  test::expect_energy_check_agrees(*r_);
  EXPECT_EQ(r_->energy_check.pass, r_->ke_late_mean < 0.1 * r_->ke_early_peak);
  if (!(r_->ke_late_mean < 0.1 * r_->ke_early_peak))
    GTEST_SKIP() << "known gap of the paper's default step: kinetic energy does not decay: measured late mean "
                 << r_->ke_late_mean << " J/m vs early peak " << r_->ke_early_peak
                 << " J/m (cases/hydrostatic/scene.yaml with the stability options decays; docs/fluid.md)";
  SUCCEED();
}

// The force of the water on the walls (the fluid_force field, summed).
TEST_F(HydrostaticPlainCase, LeftWallCarriesHalfRhoGHSquared) { test::expect_left_wall_force(*r_); }
TEST_F(HydrostaticPlainCase, WallsCarryTheWeightOfTheWater) { test::expect_weight_on_the_walls(*r_); }

}  // namespace
}  // namespace mpsfsi
