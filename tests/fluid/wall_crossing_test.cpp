// fluid/wall_crossing: the wall bands of a scene, the segment test, and the
// check that stops a run whose fluid particle passed through a wall.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "common/scene/scene_spec.hpp"
#include "fluid/mps_fluid.hpp"
#include "fluid/register_fluid.hpp"
#include "fluid/wall_crossing.hpp"
#include "tests/fluid/case_runner.hpp"

namespace mpsfsi {
namespace {

// Bands are built from a few additions of spacings of 0.01 m: a few ulps.
constexpr double kGeomTol = 1e-12;

// A tank like cases/hydrostatic at l0 = 0.01: box [0, 0.2] x [0, 0.3], walls
// left, right and bottom with `layers` wall and `dummies` dummy rows.
std::string tank(int layers, int dummies, const std::string& water_velocity = "[0, 0]",
                 const std::string& dt = "0.001") {
  return "name: t\nspacing: 0.01\ndomain: {min: [-1, -1], max: [1, 1]}\nbody_force: [0, -9.81]\n"
         "time: {end: 0.01, dt: " + dt + "}\n"
         "materials: {water: {type: fluid, density: 1000, viscosity: 1.0e-6}}\n"
         "regions:\n"
         "  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0.05, 0.05], max: [0.09, 0.09],"
         " velocity: " + water_velocity + "}\n"
         "  - {name: tank, kind: wall, shape: wall, min: [0, 0], max: [0.2, 0.3], sides: [left, right, bottom],"
         " layers: " + std::to_string(layers) + ", dummy_layers: " + std::to_string(dummies) + "}\n"
         "physics:\n  - fluid: {solver: cg_ic, source: classic, relaxation: 0.2}\n";
}

TEST(WallCrossing, FirstLayerDepthOnAndOffTheLattice) {
  const double h = 0.01;
  // Edge on the lattice: the first row is one spacing beyond it.
  EXPECT_NEAR(first_layer_depth(0.0, 0.0, h, -1), h, kGeomTol);
  EXPECT_NEAR(first_layer_depth(0.2, 0.0, h, +1), h, kGeomTol);
  // Left edge at x = 0.003: the first lattice column left of it is x = 0, 0.003 deep.
  EXPECT_NEAR(first_layer_depth(0.003, 0.0, h, -1), 0.003, kGeomTol);
  // Right edge at x = 0.097: the first column right of it is x = 0.1, 0.003 deep.
  EXPECT_NEAR(first_layer_depth(0.097, 0.0, h, +1), 0.003, kGeomTol);
  // A shifted lattice (origin 0.005) and an edge at 0: the first row is at -0.005.
  EXPECT_NEAR(first_layer_depth(0.0, 0.005, h, -1), 0.005, kGeomTol);
}

TEST(WallCrossing, BandsOfATankByHand) {
  const SceneSpec s = parse_scene(tank(2, 2), "t.yaml");
  const auto b = wall_bands(s);
  ASSERT_EQ(b.size(), 3u);  // left, right, bottom
  // 4 rows at depths 0.01 .. 0.04 m: band from 0.015 to 0.045 m deep; along
  // the side through the bottom corners (down to -0.045) and up to the open top 0.3.
  EXPECT_EQ(b[0].side, WallSide::left);
  EXPECT_EQ(b[0].region, 1);
  EXPECT_NEAR(b[0].lo.x, -0.045, kGeomTol);
  EXPECT_NEAR(b[0].hi.x, -0.015, kGeomTol);
  EXPECT_NEAR(b[0].lo.y, -0.045, kGeomTol);
  EXPECT_NEAR(b[0].hi.y, 0.3, kGeomTol);
  EXPECT_EQ(b[1].side, WallSide::right);
  EXPECT_NEAR(b[1].lo.x, 0.215, kGeomTol);
  EXPECT_NEAR(b[1].hi.x, 0.245, kGeomTol);
  EXPECT_EQ(b[2].side, WallSide::bottom);
  EXPECT_NEAR(b[2].lo.x, -0.045, kGeomTol);
  EXPECT_NEAR(b[2].hi.x, 0.245, kGeomTol);
  EXPECT_NEAR(b[2].lo.y, -0.045, kGeomTol);
  EXPECT_NEAR(b[2].hi.y, -0.015, kGeomTol);
  // One layer, no dummies: the band is the line half a spacing behind the row.
  const auto thin = wall_bands(parse_scene(tank(1, 0), "t.yaml"));
  ASSERT_EQ(thin.size(), 3u);
  EXPECT_NEAR(thin[2].lo.y, -0.015, kGeomTol);
  EXPECT_NEAR(thin[2].hi.y, -0.015, kGeomTol);
}

TEST(WallCrossing, SegmentMeetsBox) {
  const Vec2 lo{0, 0}, hi{1, 1};
  EXPECT_TRUE(segment_meets_box({-1, 0.5}, {2, 0.5}, lo, hi));      // jumps across
  EXPECT_FALSE(segment_meets_box({-1, 0.5}, {-0.5, 0.5}, lo, hi));  // stops short
  EXPECT_TRUE(segment_meets_box({0.5, 0.5}, {0.5, 0.5}, lo, hi));   // at rest inside
  EXPECT_TRUE(segment_meets_box({-1, 0.5}, {0.5, 0.5}, lo, hi));    // ends inside
  EXPECT_FALSE(segment_meets_box({-1, 2}, {2, 2}, lo, hi));         // parallel, above
  EXPECT_TRUE(segment_meets_box({-1, -1}, {2, 2}, lo, hi));         // diagonal through
  EXPECT_FALSE(segment_meets_box({-1, 0.5}, {0.5, 3}, lo, hi));     // passes above the corner (y = 2.17 at x = 0)
  EXPECT_TRUE(segment_meets_box({0.5, 1.5}, {1.5, 0.5}, lo, hi));   // touches the corner (1, 1): closed box
  EXPECT_TRUE(segment_meets_box({-1, 0.5}, {1, 0.5}, {0, 0}, {0, 1}));  // a box of zero width
  EXPECT_FALSE(segment_meets_box({-1, 2}, {1, 2}, {0, 0}, {0, 1}));
}

struct Built {
  SceneSpec spec;
  ParticleStore ps;
  std::vector<WallBand> bands;
  std::size_t fluid = 0;  // index of the first fluid particle
  explicit Built(const std::string& text) : spec(parse_scene(text, "t.yaml")) {
    build_particles(spec, ps);
    bands = wall_bands(spec);
    while (ps.kind()[fluid] != Kind::fluid) ++fluid;
  }
  std::optional<WallCrossing> find(const std::vector<Vec2>& shift = {}) const {
    return find_wall_crossing(bands, shift, ps.kind(), ps.position(), ps.field<Vec2>("velocity"), dt);
  }
  // Particle i ends at `to` after moving from `from` in one step of dt.
  void move(std::size_t i, Vec2 from, Vec2 to) {
    ps.position()[i] = to;
    ps.field<Vec2>("velocity")[i] = (to - from) / dt;
  }
  double dt = 0.001;
};

TEST(WallCrossing, AtRestNothingCrossesThoughWallParticlesLieInTheBands) {
  Built b(tank(2, 2));
  EXPECT_FALSE(b.find().has_value());
}

TEST(WallCrossing, FindsParticlesThatEndInOrJumpOverAWall) {
  Built b(tank(2, 2));
  const std::size_t i = b.fluid;
  // 0.2 spacing past the first row (y = -0.01): close, not through.
  b.move(i, {0.1, 0.0}, {0.1, -0.012});
  EXPECT_FALSE(b.find().has_value());
  // Ends 2 spacings deep, between the wall rows.
  b.move(i, {0.1, 0.0}, {0.1, -0.02});
  auto c = b.find();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->index, i);
  EXPECT_EQ(b.bands[c->band].side, WallSide::bottom);
  EXPECT_NEAR(c->from.y, 0.0, 1e-12);  // from = to - dt u: exact up to rounding of 0.02/0.001
  // Jumps over all four rows and ends outside the tank.
  b.move(i, {0.1, 0.0}, {0.1, -0.08});
  ASSERT_TRUE(b.find().has_value());
  // Through the right wall, from outside in (a splash coming back).
  b.move(i, {0.3, 0.1}, {0.15, 0.1});
  c = b.find();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(b.bands[c->band].side, WallSide::right);
}

TEST(WallCrossing, RectangleBlocksOfKindWallAreChecked) {
  // The tank plus a solid block of kind wall (a breakwater) x in [0.12, 0.15], y in [0, 0.06]
  // and a one-row dummy strip at y = 0.2: the block's band is its particle box shrunk by
  // half a spacing, [0.125, 0.145] x [0.005, 0.055]; the strip's band is its centre line.
  std::string text = tank(2, 2);
  text.replace(text.find("physics:"), 8,
               "  - {name: breakwater, kind: wall, shape: rectangle, min: [0.12, 0.0], max: [0.15, 0.06]}\n"
               "  - {name: strip, kind: dummy, shape: rectangle, min: [0.1, 0.2], max: [0.18, 0.2]}\nphysics:");
  Built b(text);
  ASSERT_EQ(b.bands.size(), 5u);  // 3 tank sides, the block, the strip
  const WallBand& blk = b.bands[3];
  EXPECT_TRUE(blk.block);
  EXPECT_EQ(blk.region, 2);
  EXPECT_NEAR(blk.lo.x, 0.125, kGeomTol);  // a few additions of 0.01: ulps
  EXPECT_NEAR(blk.hi.x, 0.145, kGeomTol);
  EXPECT_NEAR(blk.lo.y, 0.005, kGeomTol);
  EXPECT_NEAR(blk.hi.y, 0.055, kGeomTol);
  EXPECT_NEAR(b.bands[4].lo.y, 0.2, kGeomTol);
  EXPECT_NEAR(b.bands[4].hi.y, 0.2, kGeomTol);
  EXPECT_FALSE(b.find().has_value());  // at rest, the block's own particles are not fluid
  const std::size_t i = b.fluid;
  b.move(i, {0.10, 0.03}, {0.117, 0.03});  // up to 0.3 spacing short of the block's outer row
  EXPECT_FALSE(b.find().has_value());
  b.move(i, {0.10, 0.03}, {0.127, 0.03});  // 0.7 spacing past it: inside the band
  auto c = b.find();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->band, 3u);
  b.move(i, {0.14, 0.21}, {0.14, 0.19});  // through the one-row strip
  c = b.find();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->band, 4u);
}

TEST(WallCrossing, PassingOverTheOpenTopOrBesideTheTankIsNoCrossing) {
  Built b(tank(2, 2));
  const std::size_t i = b.fluid;
  b.move(i, {0.05, 0.32}, {-0.06, 0.31});  // over the left wall's top end (y = 0.3)
  EXPECT_FALSE(b.find().has_value());
  b.move(i, {-0.06, 0.2}, {-0.06, 0.1});   // falling outside, beyond the left wall's back (-0.045)
  EXPECT_FALSE(b.find().has_value());
}

TEST(WallCrossing, LowestIndexIsReportedAndNonFiniteParticlesAreLeftToTheNanCheck) {
  Built b(tank(2, 2));
  const std::size_t i = b.fluid, j = b.fluid + 3;
  b.move(j, {0.1, 0.0}, {0.1, -0.03});
  b.move(i + 1, {0.1, 0.0}, {0.1, -0.03});
  b.ps.position()[i] = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  const auto c = b.find();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->index, i + 1);
}

TEST(WallCrossing, MovingWallBandFollowsTheWall) {
  Built b(tank(2, 2));
  const std::size_t i = b.fluid;
  // The left wall moved 0.02 m to the right: its band is x in [-0.025, 0.005].
  const std::vector<Vec2> shift{{0, 0}, {0.02, 0}};
  b.move(i, {0.03, 0.1}, {0.0, 0.1});
  EXPECT_FALSE(b.find().has_value());       // in front of the wall at rest
  EXPECT_TRUE(b.find(shift).has_value());   // 0.5 spacing past the moved wall's first row (x = 0.01)
  b.move(i, {0.03, 0.1}, {0.012, 0.1});
  EXPECT_FALSE(b.find(shift).has_value());  // 0.2 spacing past it
}


std::string blowup_message(const RunContext& ctx, double dt) {
  try {
    check_wall_crossing(ctx, dt);
  } catch (const BlowUp& e) {
    return e.what();
  }
  return "";
}

TEST(WallCrossing, CheckNamesStepTimeParticleWallAndCause) {
  test::CaseRun r(test::CaseRun::Text{tank(2, 2)});
  r.ctx->step = 7;
  r.ctx->time = 0.007;
  EXPECT_EQ(blowup_message(*r.ctx, 0.001), "");  // at rest
  std::size_t i = 0;
  while (r.particles.kind()[i] != Kind::fluid) ++i;
  r.particles.position()[i] = {0.1, -0.03};
  r.particles.field<Vec2>("velocity")[i] = {0.0, -40.0};  // from y = 0.01, 4 spacings in a step of 1 ms
  const std::string m = blowup_message(*r.ctx, 0.001);
  for (const std::string& part : std::vector<std::string>{"step 7, t = 0.007 s", "particle id " + std::to_string(r.particles.id()[i]), "region 'water'",
        "crossed the bottom wall of region 'tank' (regions[1], 2 wall + 2 dummy layers)", "to (0.1, -0.03)",
        "40 m/s (4 particle spacings)", "time step too large", "add layers: regions[1].layers"})
    EXPECT_NE(m.find(part), std::string::npos) << "'" << part << "' missing in: " << m;
}

TEST(WallCrossing, CheckShiftsMovingWallsByTheirDisplacement) {
  test::CaseRun r(test::CaseRun::Text{tank(2, 2)});
  // As MpsFluid keeps them: rest positions in "fluid_wall_origin"; the tank moved by +0.02 in x.
  auto x0 = r.particles.add_field<Vec2>("fluid_wall_origin");
  auto pos = r.particles.position();
  std::copy(pos.begin(), pos.end(), x0.begin());
  const auto region = r.particles.field<std::int32_t>("region");
  for (std::size_t k = 0; k < r.particles.size(); ++k)
    if (region[k] == 1) pos[k].x += 0.02;
  std::size_t i = 0;
  while (r.particles.kind()[i] != Kind::fluid) ++i;
  pos[i] = {0.0, 0.1};  // in front of the tank at rest, 0.5 l0 past the moved left wall's first row
  r.particles.field<Vec2>("velocity")[i] = {-30.0, 0.0};
  EXPECT_NE(blowup_message(*r.ctx, 0.001).find("left wall of region 'tank'"), std::string::npos);
}

TEST(WallCrossing, FluidStepWithFarTooLargeDtThroughAThinFloorStops) {
  // The block falls at 20 m/s onto a floor of one wall and one dummy row; dt =
  // 5 ms moves it 10 spacings per step: through the floor in the first step.
  test::CaseRun r(test::CaseRun::Text{tank(1, 1, "[0, -20]", "0.005")});
  try {
    r.fluid->step(*r.ctx, 0.005);
    FAIL() << "no BlowUp";
  } catch (const BlowUp& e) {
    EXPECT_NE(std::string(e.what()).find("bottom wall of region 'tank'"), std::string::npos) << e.what();
  }
  // The same block at rest takes its steps.
  test::CaseRun calm(test::CaseRun::Text{tank(1, 1)});
  EXPECT_NO_THROW(for (int k = 0; k < 5; ++k) calm.fluid->step(*calm.ctx, 0.001));
}

}  // namespace
}  // namespace mpsfsi
