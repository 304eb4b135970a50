// The fluid's checks on a run too short for their windows (a user's
// `--set time.end=...` quick look) or with a gauge off the water: each check
// fails and says why, instead of a bare NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/scene/scene_error.hpp"
#include "tests/fluid/case_runner.hpp"

namespace mpsfsi {
namespace {

// The SceneError text of loading and setting up the case with the overrides ("" if none).
std::string setup_error(const std::string& scene, const std::vector<std::string>& sets) {
  try {
    test::CaseRun run(scene, sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// The fluid's checks of the run as it stands.
std::vector<Check> checks_of(test::CaseRun& run) {
  std::vector<Check> cs;
  run.fluid->checks(*run.ctx, cs);
  return cs;
}

const Check& named(const std::vector<Check>& cs, const std::string& name) {
  for (const Check& c : cs)
    if (c.name == name) return c;
  throw std::runtime_error("no check " + name);
}

TEST(HydrostaticCheck, ARunEndingBeforeItsWindowsSaysSo) {
  test::CaseRun run("cases/hydrostatic/scene.yaml");  // average_from 0.5 s, kinetic energy from 1.2 s
  run.steps(5);                                      // to t = 0.01 s
  const std::vector<Check> cs = checks_of(run);
  for (const char* name : {"fluid.hydrostatic.wall_profile_rms", "fluid.hydrostatic.bottom_pressure"}) {
    const Check& c = named(cs, name);
    EXPECT_TRUE(std::isnan(c.measured)) << name;
    EXPECT_FALSE(c.pass) << name;
    EXPECT_NE(c.note.find("no step to average: the run ends at 0.01 s, before average_from 0.5 s"), std::string::npos)
        << c.note;
  }
  const Check& e = named(cs, "fluid.hydrostatic.kinetic_energy_decay");
  EXPECT_TRUE(std::isnan(e.measured));
  EXPECT_FALSE(e.pass);
  EXPECT_NE(e.note.find("(nan J/m, 0 steps)"), std::string::npos) << e.note;
  EXPECT_NE(e.note.find("a window has no steps: the run ends at 0.01 s"), std::string::npos) << e.note;
}

TEST(WaveCheck, AWindowAfterTheRunSaysSo) {
  test::CaseRun run("cases/wave_tank/scene.yaml");  // window 2.6 - 4.0 s
  run.steps(5);
  const std::vector<Check> cs = checks_of(run);
  const Check& w = named(cs, "fluid.wave.height");
  EXPECT_TRUE(std::isnan(w.measured));
  EXPECT_FALSE(w.pass);
  EXPECT_NE(w.note.find("no step in the window: the run ends at 0.01 s, before window_from 2.6 s"), std::string::npos)
      << w.note;
}

// A window the run ends in is not judged on the part it reached (a quick look with a
// smaller time.end could pass), and a negative amplitude is the same stroke 2|A|.
TEST(WaveCheck, AWindowCutShortByTheEndIsNotEvaluated) {
  const std::vector<std::string> from0 = {"physics.0.fluid.checks.wave.window_from=0"};
  test::CaseRun run("cases/wave_tank/scene.yaml", from0);  // window 0 - 4.0 s
  run.steps(5);
  const std::vector<Check> cs = checks_of(run);
  const Check& w = named(cs, "fluid.wave.height");
  EXPECT_TRUE(std::isnan(w.measured));
  EXPECT_FALSE(w.pass);
  EXPECT_NE(w.note.find("not evaluated: the run ends at 0.01 s, before window_to 4 s (the part of the window it "
                        "reached reads "),
            std::string::npos)
      << w.note;
  std::vector<std::string> negative = from0;
  negative.push_back("physics.0.fluid.moving_walls.0.amplitude=-0.01");
  test::CaseRun back("cases/wave_tank/scene.yaml", negative);
  back.steps(1);
  const std::vector<Check> cb = checks_of(back);
  EXPECT_GT(w.reference, 0.0);
  EXPECT_EQ(named(cb, "fluid.wave.height").reference, w.reference);  // it was -H: a check that could never pass
}

// The theory is for the depth the check is given: at setup it must be the tank's still
// water at the gauge, and the gauge must stand over water.
TEST(WaveCheck, DepthAndGaugeAreTheTanks) {
  auto error_of = [](const std::vector<std::string>& sets) { return setup_error("cases/wave_tank/scene.yaml", sets); };
  EXPECT_EQ(error_of({}), "");
  EXPECT_NE(error_of({"physics.0.fluid.checks.wave.depth=0.2"})
                .find("wave.depth: the still water at gauge_x is 0.15 m deep (its surface above the bed surface "
                      "floor_y -0.005 m), not 0.2 m"),
            std::string::npos);
  // deeper water, the check left at 0.15 m
  EXPECT_NE(error_of({"regions.water.max=[2.49,0.24]"}).find("the still water at gauge_x is 0.25 m deep"),
            std::string::npos);
  // x = 2.55 m: inside the domain, beyond the far wall (its first layer at 2.50 m)
  EXPECT_NE(error_of({"physics.0.fluid.checks.wave.gauge_x=2.55"})
                .find("wave.gauge_x: no fluid particle within a spacing of gauge_x at the start"),
            std::string::npos);
}

TEST(DamBreakCheck, ARunEndingBeforeTMaxIsNotEvaluated) {
  // The check is an RMS over T <= t_max = 3; a run to t = 0.1 s (T = 1.4) reaches
  // 3 of the refdata curve's 7 points. It passed or failed on those before.
  test::CaseRun run("cases/dam_break/scene.yaml");
  run.run_to(0.1);
  const std::vector<Check> cs = checks_of(run);
  for (const char* name : {"fluid.dam_break.front_rms", "fluid.dam_break.front_rms_koshizuka_oka_mps"}) {
    const Check& c = named(cs, name);
    EXPECT_TRUE(std::isnan(c.measured)) << name;
    EXPECT_FALSE(c.pass) << name;
    EXPECT_NE(c.note.find("with T <= t_max: the run ends at T = 1.4, so the check is not evaluated (RMS over those"),
              std::string::npos)
        << c.note;
  }
  EXPECT_NE(named(cs, "fluid.dam_break.front_rms").note.find("3 reference points of the 7"), std::string::npos);
}

// The references are for a column L wide and 2L high: the water as built must be it
// (session 22: a changed column, or a refined lattice with wall_x left at the coarse
// one's, was normalised by the check's L all the same).
TEST(DamBreakCheck, TheWaterIsTheReferencesColumn) {
  auto error_of = [](const std::vector<std::string>& sets) { return setup_error("cases/dam_break/scene.yaml", sets); };
  EXPECT_EQ(error_of({}), "");
  EXPECT_NE(error_of({"physics.0.fluid.checks.dam_break.column_width=0.2"})
                .find("dam_break.column_width: the water is 0.1 m wide (from wall_x -0.0025 m) and 0.2 m high, not "
                      "the column L = 0.2 m wide and 2L high"),
            std::string::npos);
  EXPECT_NE(error_of({"regions.water.max=[0.095,0.095]"}).find("0.1 m wide (from wall_x -0.0025 m) and 0.1 m high"),
            std::string::npos);
  // L/40 needs the wall's surface at -l0/2 = -0.00125 m (docs/fluid.md): with the L/20
  // wall_x the column reads 1.25 mm too wide
  const std::vector<std::string> l40 = {"spacing=0.0025", "regions.water.max=[0.0975,0.1975]"};
  EXPECT_NE(error_of(l40).find("the water is 0.1013 m wide"), std::string::npos);
  std::vector<std::string> ok = l40;
  ok.push_back("physics.0.fluid.checks.dam_break.wall_x=-0.00125");
  EXPECT_EQ(error_of(ok), "");
  // The front is sought within 2 l0 above floor_y, the bottom row: a floor_y above it counted
  // splashes as the front, one below it found none (NaN).
  for (const char* y : {"5", "-5", "0.004"})
    EXPECT_NE(error_of({std::string("physics.0.fluid.checks.dam_break.floor_y=") + y})
                  .find("dam_break.floor_y: the water's bottom row is at y = 0 m, not at floor_y"),
              std::string::npos)
        << y;
}

// The profile box and the bottom band must hold wall particles of the region (a box
// off the wall gave NaN at the end of the run, without a reason).
TEST(HydrostaticCheck, ItsBoxesHoldWallParticles) {
  auto error_of = [](const std::vector<std::string>& s) { return setup_error("cases/hydrostatic/scene.yaml", s); };
  EXPECT_EQ(error_of({}), "");
  EXPECT_NE(error_of({"physics.0.fluid.checks.hydrostatic.x_max=-0.02"})
                .find("hydrostatic.x_min: no wall particle of region 'tank' lies in the profile box"),
            std::string::npos);
  // between the inner wall layer (y = -0.01 m) and the bottom fluid row (0.005 m)
  EXPECT_NE(error_of({"physics.0.fluid.checks.hydrostatic.bottom_y_min=-0.009",
                      "physics.0.fluid.checks.hydrostatic.bottom_y_max=-0.006"})
                .find("hydrostatic.bottom_y_min: no wall particle of region 'tank' lies in the bottom band"),
            std::string::npos);
  // The profile is read below the water's surface (0.2 m in the case): a y_min above it
  // left no particle, and the check read NaN with no reason.
  EXPECT_NE(error_of({"physics.0.fluid.checks.hydrostatic.y_min=0.25"})
                .find("hydrostatic.x_min: no wall particle of region 'tank' lies in the profile box (x_min .. x_max, "
                      "y_min <= y < the water's surface 0.205 m)"),
            std::string::npos);
}

TEST(HydrostaticCheck, KineticEnergyIsHalfRhoL0SquaredUSquaredOverTheFluid) {
  // After three steps from rest every fluid particle has some velocity; the
  // record's energy is sum rho l0^2 |u|^2 / 2 over the fluid particles (the
  // wall and dummy particles at rest add nothing), to rounding.
  test::CaseRun run("cases/hydrostatic/scene.yaml");
  run.steps(3);
  auto u = run.particles.field<Vec2>("velocity");
  const auto kind = run.particles.kind();
  double ke = 0.0;
  int fluid = 0;
  for (std::size_t i = 0; i < run.particles.size(); ++i)
    if (kind[i] == Kind::fluid) {
      ke += 0.5 * 1000.0 * 0.01 * 0.01 * norm2(u[i]);  // rho = 1000 kg/m^3, l0 = 0.01 m (the scene)
      ++fluid;
    }
  EXPECT_EQ(fluid, 441);
  ASSERT_GT(ke, 0.0);
  EXPECT_NEAR(run.fluid->records().back().kinetic_energy, ke, 1e-12 * ke);
}

}  // namespace
}  // namespace mpsfsi
