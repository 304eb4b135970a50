// MpsFluid as a whole on small scenes with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/scene/scene_spec.hpp"
#include "fluid/mps_fluid.hpp"
#include "fluid/register_fluid.hpp"
#include "tests/fluid/case_runner.hpp"

namespace mpsfsi {
namespace {

std::string scene(const std::string& gravity, const std::string& velocity, const std::string& fluid) {
  return "name: t\nspacing: 0.01\ndomain: {min: [-0.1, -0.1], max: [0.4, 0.4]}\nbody_force: " + gravity +
         "\ntime: {end: 0.01, dt: 0.001}\nmaterials: {water: {type: fluid, density: 1000, viscosity: 1.0e-6}}\n"
         "regions:\n"
         "  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.1, 0.1], velocity: " +
         velocity +
         "}\n"
         "  - {name: tank, kind: wall, shape: wall, min: [0, 0], max: [0.1, 0.2], sides: [left, right, bottom],"
         " layers: 2, dummy_layers: 2}\n"
         "physics:\n  - fluid: " +
         fluid + "\n";
}


TEST(MpsFluid, WaterAtRestWithoutGravityStaysAtRest) {
  // Lattice with n = n0 inside, no body force: sources vanish up to rounding,
  // so pressure, velocity and positions stay (numerically) zero / unchanged.
  test::CaseRun s(test::CaseRun::Text{scene("[0, 0]", "[0, 0]", "{}")});
  auto pos0 = std::vector<Vec2>(s.particles.position().begin(), s.particles.position().end());
  s.steps(5);
  auto u = s.particles.field<Vec2>("velocity");
  auto p = s.particles.field<double>("pressure");
  auto pos = s.particles.position();
  double umax = 0.0, pmax = 0.0, dmax = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    umax = std::max(umax, norm(u[i]));
    pmax = std::max(pmax, std::abs(p[i]));
    dmax = std::max(dmax, norm(pos[i] - pos0[i]));
  }
  // Rounding of lattice sums (~1e-15 relative) amplified by rho/dt^2 = 1e9: p ~ 1e-5 Pa at most.
  EXPECT_LT(pmax, 1e-4);
  EXPECT_LT(umax, 1e-9);   // dt/rho * grad p ~ 1e-6 * 1e-4 / 1e-2
  EXPECT_LT(dmax, 1e-11);  // dt * u
}

TEST(MpsFluid, FastStepIsReportedNotSilentlyTaken) {
  // u = 3 m/s, dt = 1 ms, l0 = 1 cm: Courant number 0.3 > 0.2.
  test::CaseRun s(test::CaseRun::Text{scene("[0, 0]", "[3, 0]", "{}")});
  s.steps(1);
  std::vector<Check> c;
  s.fluid->checks(*s.ctx, c);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0].name, "fluid.dt_limit_violations");
  EXPECT_EQ(c[0].measured, 1.0);  // exactly one step counted
  EXPECT_FALSE(c[0].pass);
  // Adaptive mode proposes the limit instead: 0.2 l0 / 3 m/s.
  test::CaseRun a(test::CaseRun::Text{scene("[0, 0]", "[3, 0]", "{dt: {mode: adaptive}}")});
  EXPECT_NEAR(a.fluid->max_dt(*a.ctx), 0.2 * 0.01 / 3.0, 1e-15);  // rounding only
}

TEST(MpsFluid, UnmeasuredHydrostaticCheckFails) {
  // average_from after the end: nothing is averaged, the check must not pass.
  test::CaseRun s(test::CaseRun::Text{scene("[0, -9.81]", "[0, 0]",
                "{checks: {hydrostatic: {wall_region: tank, average_from: 10, bottom_y_min: -0.015, "
                "bottom_y_max: -0.005}}}")});
  s.steps(2);
  std::vector<Check> c;
  s.fluid->checks(*s.ctx, c);
  int seen = 0;
  for (const auto& k : c)
    if (k.name.rfind("fluid.hydrostatic", 0) == 0) { EXPECT_FALSE(k.pass) << k.name; ++seen; }
  EXPECT_EQ(seen, 2);
}

TEST(MpsFluid, AParticleLeavingTheDomainNamesBothCausesAndTheFixes) {
  // The whole block at 1000 m/s leaves the 0.5 m domain within one 1 ms step.
  // The message names the particle and its speed (999.99 m/s after the step),
  // the physical cause (a splash over an open side: enlarge the domain), the
  // numerical one (a blow-up: a smaller dt), and weight_cap only when it was
  // switched off.
  for (const std::string cap : {"0.5", "0"}) {
    test::CaseRun s(test::CaseRun::Text{scene("[0, 0]", "[0, 1000]", "{weight_cap: " + cap + "}")});
    try {
      s.steps(1);
      ADD_FAILURE() << "no error for a particle out of the domain";
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("left the domain at ("), std::string::npos) << m;
      EXPECT_NE(m.find("with speed 999.99"), std::string::npos) << m;
      EXPECT_NE(m.find("enlarge the scene's domain or raise the walls"), std::string::npos) << m;
      EXPECT_NE(m.find("reduce time.dt"), std::string::npos) << m;
      EXPECT_EQ(m.find("weight_cap") != std::string::npos, cap == "0") << m;
    }
  }
}

}  // namespace
}  // namespace mpsfsi
