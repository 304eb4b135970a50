// Settings known to blow up are named after a blow-up (fluid/blowup_hint.hpp,
// Physics::blowup_hint): the hints themselves, and one run that shows both
// the blow-up a hint names and that its fix runs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/driver.hpp"
#include "fluid/blowup_hint.hpp"
#include "fluid/register_fluid.hpp"
#include "tests/fluid/case_runner.hpp"

namespace fs = std::filesystem;

namespace mpsfsi {
namespace {

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(KnownUnstableSettings, DivergenceSourceWithThePlainCorrection) {
  FluidConfig c;
  c.source = PpeSource::mixed;  // gradient minimum, hyperviscosity 0: the defaults
  const std::string h = known_unstable_settings(c);
  EXPECT_TRUE(has(h, "fluid.source 'mixed'")) << h;
  EXPECT_TRUE(has(h, "gradient: gc_minimum")) << h;  // the fix, by key
  EXPECT_TRUE(has(h, "hyperviscosity")) << h;
  EXPECT_TRUE(has(h, "\"Divergence sources\"")) << h;  // where the runs are
  c.source = PpeSource::hs;
  {
    const std::string hs = known_unstable_settings(c);
    EXPECT_TRUE(has(hs, "fluid.source 'hs'")) << hs;
    EXPECT_FALSE(has(hs, "dam break")) << hs;  // measured: hs ran the dam break at L/20
  }
  // Either stabilising option alone kept the hydrostatic tank to its end
  // (mixed, 1.5 s; docs/fluid.md): no hint.
  c.source = PpeSource::mixed;
  c.gradient = PressureGradient::gc_minimum;
  EXPECT_EQ(known_unstable_settings(c), "");
  c.gradient = PressureGradient::minimum;
  c.hyperviscosity = 4e-7;
  EXPECT_EQ(known_unstable_settings(c), "");
}

TEST(KnownUnstableSettings, ClassicRelaxationAboveTheLatticeLimit) {
  FluidConfig c;  // classic, relaxation 0.2
  EXPECT_EQ(known_unstable_settings(c), "");
  c.relaxation = 0.79;  // the limit itself is not above it
  EXPECT_EQ(known_unstable_settings(c), "");
  c.relaxation = 1.0;
  const std::string h = known_unstable_settings(c);
  EXPECT_TRUE(has(h, "fluid.relaxation 1 is above 0.79")) << h;
  EXPECT_TRUE(has(h, "use 0.2")) << h;
}

// The limits of the lattice and step, from the config alone: 2 / (dt (2.4/l0^2)^2) =
// 1.736e-6 m^4/s at l0 = 1 cm, dt = 2 ms; 8 neighbours at re_n 1.5 (4 at 1.01).
TEST(SettingsBeyondLimits, HyperviscosityMovingWallAndReN) {
  FluidConfig c;
  EXPECT_EQ(settings_beyond_limits(c, 0.01, 0.002, 12), "");
  c.hyperviscosity = 1.7e-6;
  EXPECT_EQ(settings_beyond_limits(c, 0.01, 0.002, 12), "");
  c.hyperviscosity = 1.8e-6;
  EXPECT_TRUE(has(settings_beyond_limits(c, 0.01, 0.002, 12), "above its explicit stability limit, about 1.73611e-06"));
  c.hyperviscosity = 0.0;
  EXPECT_TRUE(has(settings_beyond_limits(c, 0.01, 0.002, 4), "fluid.re_n 2.1 spacings reaches 4 lattice neighbours"));
  EXPECT_EQ(settings_beyond_limits(c, 0.01, 0.002, 8), "");
}

// What a case's own numbers say after a blow-up: a step that broke the time-step limit,
// a hyperviscosity above its explicit limit, a re_n with too few neighbours (each of
// these blew up with only "reduce time.dt" or "a particle left the domain").
TEST(FluidBlowupHint, NamesTheStepLimitHyperviscosityAndReN) {
  {
    test::CaseRun run("cases/hydrostatic/plain.yaml");
    EXPECT_EQ(run.fluid->blowup_hint(), "");  // the case as shipped
  }
  {
    // viscous limit 0.125 l0^2 / nu = 1.25e-5 s against dt = 2 ms
    test::CaseRun run("cases/hydrostatic/plain.yaml", {"materials.water.viscosity=1"});
    run.steps(1);
    const std::string h = run.fluid->blowup_hint();
    EXPECT_TRUE(has(h, "step 1 (from t = 0 s) broke the time-step limit")) << h;
    EXPECT_TRUE(has(h, "(viscous limit 1.25e-05 s) (1 steps broke a limit): use dt: {mode: adaptive}")) << h;
  }
  {
    // 2 / (dt (2.4 / l0^2)^2) = 2 / (0.002 * 2.4^2 * 1e8) = 1.74e-6 m^4/s at l0 = 1 cm
    test::CaseRun run("cases/hydrostatic/plain.yaml", {"physics.fluid.hyperviscosity=1e-5"});
    const std::string h = run.fluid->blowup_hint();
    EXPECT_TRUE(has(h, "fluid.hyperviscosity 1e-05 m^4/s is above its explicit stability limit, about 1.73611e-06")) << h;
    test::CaseRun ok("cases/hydrostatic/plain.yaml", {"physics.fluid.hyperviscosity=1.7e-6"});
    EXPECT_EQ(ok.fluid->blowup_hint(), "");
  }
  {
    // the piston at 5 m: 5 (2 pi / 1 s + 1 / 1 s) 0.002 s / 0.01 m = 7.28 spacings a step
    test::CaseRun run("cases/wave_tank/scene.yaml", {"physics.fluid.moving_walls.0.amplitude=5"});
    const std::string h = run.fluid->blowup_hint();
    EXPECT_TRUE(has(h, "moving wall 'piston' moves up to 7.28319 spacings a step")) << h;
    test::CaseRun ok("cases/wave_tank/scene.yaml");
    EXPECT_EQ(ok.fluid->blowup_hint(), "");  // 0.0146 spacings a step
  }
  {
    test::CaseRun run("cases/hydrostatic/plain.yaml", {"physics.fluid.re_n=1.01"});
    const std::string h = run.fluid->blowup_hint();
    EXPECT_TRUE(has(h, "fluid.re_n 1.01 spacings reaches 4 lattice neighbours")) << h;
  }
}

// cases/dam_break (L/20) with source: mixed. With the plain correction it
// blows up (measured at t = 0.156 s: a splash leaves the domain at 5.5 m/s)
// and the message carries the hint; with the hint's fix (gc_minimum and
// hyperviscosity 4e-7 m^4/s scaled to l0 = 5 mm: 2.5e-8) it runs to its end.
// If the mixed source ever runs here with the plain correction, the first
// half fails: the hint is then wrong and must go. (Named *Case: two case runs,
// left out of the sanitizer build.)
TEST(DivergenceSourceCase, PlainCorrectionBlowsUpAndTheMessageSaysWhy) {
  const fs::path dir = fs::temp_directory_path() / "mpsfsi_blowup_hint";
  PhysicsRegistry reg;
  register_fluid(reg);
  auto run = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> set{"physics.fluid.source=mixed", "output.every=1"};
    set.insert(set.end(), extra.begin(), extra.end());
    fs::remove_all(dir);
    RunOptions o;
    o.out_dir = dir;
    const RunOutcome r =
        run_scene(load_scene(std::string(MPSFSI_SOURCE_DIR) + "/cases/dam_break/scene.yaml", set), reg, o);
    // The fluid's per-step log, after a blow-up too (it is what explains one).
    EXPECT_TRUE(fs::exists(dir / "fluid_ppe.csv"));
    fs::remove_all(dir);
    return r;
  };
  const RunOutcome plain = run({});
  std::printf("message: %s\n", plain.summary.message.c_str());
  EXPECT_EQ(plain.exit_code, kExitBlowUp);
  EXPECT_TRUE(has(plain.summary.message, "; known to blow up: fluid.source 'mixed'")) << plain.summary.message;
  const RunOutcome fixed = run({"physics.fluid.gradient=gc_minimum", "physics.fluid.hyperviscosity=2.5e-8"});
  EXPECT_EQ(fixed.exit_code, kExitOk) << fixed.summary.message;
  EXPECT_EQ(fixed.summary.status, "finished");
}

}  // namespace
}  // namespace mpsfsi
