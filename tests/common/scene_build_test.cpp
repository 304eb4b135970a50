// build_particles: exact particle counts per shape (counted by hand in the
// comments), fields, and the domain / overlap / too-small checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <utility>

#include "common/scene/scene_spec.hpp"

namespace mpsfsi {
namespace {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// A scene at spacing 0.1 with one fluid and one elastic material and the given regions.
std::string scene_with(const std::string& regions, const std::string& extra = "") {
  return "spacing: 0.1\n"
         "domain: {min: [-1, -1], max: [2, 2]}\n"
         "time: {end: 1, dt: 0.01}\n"
         "materials:\n"
         "  water: {type: fluid}\n"
         "  steel: {type: elastic, young: 2.0e11, poisson: 0.3}\n" +
         extra + "regions:\n" + regions;
}

std::size_t count_built(const std::string& regions, const std::string& extra = "") {
  const SceneSpec s = parse_scene(scene_with(regions, extra), "b.yaml");
  ParticleStore store;
  build_particles(s, store);
  return store.size();
}

TEST(SceneBuild, RectangleCountAndFields) {
  // [0,1] x [0,0.5] at 0.1, boundary included: 11 columns * 6 rows = 66.
  const SceneSpec s = parse_scene(
      scene_with("  - {name: block, kind: fluid, material: water, shape: rectangle, min: [0, 0], "
                 "max: [1, 0.5], velocity: [1, 2]}\n"),
      "b.yaml");
  ParticleStore store;
  build_particles(s, store);
  ASSERT_EQ(store.size(), 66u);
  EXPECT_EQ(store.count(Kind::fluid), 66u);
  const auto pos = store.position();
  const auto vel = store.field<Vec2>("velocity");
  const auto reg = store.field<std::int32_t>("region");
  const auto mat = store.field<std::int32_t>("material");
  // Positions are origin + (a, b) * 0.1 computed as a * 0.1: compare with the
  // same product (exact), row by row from the lower left.
  EXPECT_EQ(pos[0].x, 0.0);
  EXPECT_EQ(pos[0].y, 0.0);
  EXPECT_EQ(pos[12].x, 1.0 * 0.1);
  EXPECT_EQ(pos[12].y, 1.0 * 0.1);
  EXPECT_EQ(pos[65].x, 10.0 * 0.1);
  EXPECT_EQ(pos[65].y, 5.0 * 0.1);
  for (std::size_t i = 0; i < store.size(); ++i) {
    EXPECT_EQ(vel[i].x, 1.0);
    EXPECT_EQ(vel[i].y, 2.0);
    EXPECT_EQ(reg[i], 0);
    EXPECT_EQ(mat[i], 0);
  }
}

TEST(SceneBuild, RectangleOffLattice) {
  // x in [0.05, 0.95] holds x = 0.1..0.9 (9 columns), y in [0, 0.5] 6 rows: 54.
  EXPECT_EQ(count_built("  - {kind: fluid, material: water, shape: rectangle, min: [0.05, 0], "
                        "max: [0.95, 0.5]}\n"),
            54u);
  // lattice_origin shifts x to 0.05 + 0.1 a: in [0, 1] that is 0.05..0.95, 10 columns * 6 = 60.
  EXPECT_EQ(count_built("  - {kind: fluid, material: water, shape: rectangle, min: [0, 0], "
                        "max: [1, 0.5]}\n",
                        "lattice_origin: [0.05, 0]\n"),
            60u);
}

TEST(SceneBuild, TankWithWallAndDummyLayers) {
  // Inner box [0,1] x [0,0.5], sides left, right, bottom, 1 wall + 2 dummy layers at 0.1.
  // Wall ring (distance 1): left column x=-0.1, y=-0.1..0.5 -> 7; right 7; bottom row
  // y=-0.1, x=0..1 -> 11; total 25. Dummy ring 2: 8 + 8 + 13 = 29; ring 3: 9 + 9 + 15 = 33;
  // dummies 62. Check: the outer box (17 x 9 = 153) minus the inner box (11 x 6 = 66) = 87 = 25 + 62.
  const SceneSpec s = parse_scene(
      scene_with("  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], "
                 "max: [1, 0.5]}\n"
                 "  - {name: tank, shape: wall, min: [0, 0], max: [1, 0.5]}\n"),
      "b.yaml");
  ParticleStore store;
  build_particles(s, store);
  EXPECT_EQ(store.count(Kind::fluid), 66u);
  EXPECT_EQ(store.count(Kind::wall), 25u);
  EXPECT_EQ(store.count(Kind::dummy), 62u);
  // No duplicates: every position occurs once (lattice indices are integers).
  std::set<std::pair<long, long>> seen;
  for (const Vec2& p : store.position())
    seen.insert({std::lround(p.x / 0.1), std::lround(p.y / 0.1)});
  EXPECT_EQ(seen.size(), store.size());
  // The corner (-0.3, -0.3) is filled (union of rings), and is a dummy.
  const auto pos = store.position();
  const auto kind = store.kind();
  bool corner = false;
  for (std::size_t i = 0; i < store.size(); ++i)
    if (std::lround(pos[i].x / 0.1) == -3 && std::lround(pos[i].y / 0.1) == -3)
      corner = kind[i] == Kind::dummy;
  EXPECT_TRUE(corner);
}

TEST(SceneBuild, ClosedBoxWithTwoWallLayers) {
  // Inner box [0,0.5]^2 (6 x 6 points), all four sides, 2 wall layers, no dummies:
  // outer box 10 x 10 = 100 minus 36 = 64 walls.
  EXPECT_EQ(count_built("  - {shape: wall, min: [0, 0], max: [0.5, 0.5], sides: [left, right, "
                        "bottom, top], layers: 2, dummy_layers: 0}\n"),
            64u);
}

TEST(SceneBuild, DiskAndPolygon) {
  // Disk radius 0.25 about a lattice point: a^2 + b^2 <= 6.25 -> a = 0: 5, a = +-1: 5 each,
  // a = +-2: 3 each -> 21.
  EXPECT_EQ(count_built("  - {kind: solid, material: steel, shape: disk, center: [0.5, 0.5], "
                        "radius: 0.25}\n"),
            21u);
  // Triangle (0,0), (1,0), (0,1): a, b >= 0 with a + b <= 10 -> 11 * 12 / 2 = 66 (the
  // hypotenuse points are on the boundary and included).
  EXPECT_EQ(count_built("  - {kind: solid, material: steel, shape: polygon, points: [[0, 0], "
                        "[1, 0], [0, 1]]}\n"),
            66u);
  // The same triangle clockwise gives the same set.
  EXPECT_EQ(count_built("  - {kind: solid, material: steel, shape: polygon, points: [[0, 1], "
                        "[1, 0], [0, 0]]}\n"),
            66u);
}

TEST(SceneBuild, TouchingRegionsOneSpacingApartAreFine) {
  // Two rectangles 1 spacing apart: 6 + 6 columns of 6 rows.
  EXPECT_EQ(count_built("  - {kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.5, 0.5]}\n"
                        "  - {kind: solid, material: steel, shape: rectangle, min: [0.6, 0], max: [1.1, 0.5]}\n"),
            72u);
}

TEST(SceneBuild, OverlapNamesBothRegions) {
  const std::string m = error_of([] {
    count_built("  - {name: a, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.5, 0.5]}\n"
                "  - {name: b, kind: solid, material: steel, shape: disk, center: [0.5, 0.5], radius: 0.1}\n");
  });
  // Region a is on line 8 and b on line 9 of the generated text; the first
  // particle of b (lowest row first) that hits a is (0.5, 0.4).
  EXPECT_EQ(m, "b.yaml:9: regions[1]: regions 'a' (b.yaml:8) and 'b' (b.yaml:9) overlap at "
               "(0.5, 0.4); move one or shrink it");
}

TEST(SceneBuild, OutsideDomainAndTooSmall) {
  const std::string out = error_of([] {
    count_built("  - {name: big, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [2.5, 1]}\n");
  });
  EXPECT_NE(out.find("b.yaml:8: regions[0]: region 'big' puts a particle at (2.1, 0), outside the "
                     "domain (-1, -1) - (2, 2); enlarge domain.min/domain.max or move the region"),
            std::string::npos)
      << out;
  const std::string wall = error_of([] {
    count_built("  - {name: tank, shape: wall, min: [-0.9, 0], max: [1, 1]}\n");
  });
  EXPECT_NE(wall.find("a wall's layers lie outside its box"), std::string::npos) << wall;
  const std::string small = error_of([] {
    count_built("  - {name: dot, kind: solid, material: steel, shape: disk, center: [0.05, 0.05], "
                "radius: 0.04}\n");
  });
  EXPECT_NE(small.find("region 'dot' contains no lattice point: it is smaller than the spacing"),
            std::string::npos)
      << small;
}

TEST(SceneBuild, HugeOrFarRegionsAreSceneErrorsNotOverflows) {
  // A region 1e34 spacings across (found by the fuzz run: its lattice indices overflowed a
  // long long before the count was checked) and one 1e20 spacings from the lattice origin.
  const std::string huge = error_of([] {
    count_built("  - {name: sea, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [1e33, 1]}\n");
  });
  EXPECT_NE(huge.find("region 'sea' would hold up to"), std::string::npos) << huge;
  const std::string far = error_of([] {
    count_built("  - {name: moon, kind: fluid, material: water, shape: rectangle, min: [1e19, 0], max: [1e19, 0.5]}\n",
                "");
  });
  EXPECT_NE(far.find("region 'moon' lies"), std::string::npos) << far;
  EXPECT_NE(far.find("too far"), std::string::npos) << far;
}

TEST(SceneBuild, ParticleProbeMustExist) {
  const std::string m = error_of([] {
    count_built("  - {kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.1, 0.1]}\n",
                "probes:\n  - {name: p, type: particle, field: position, particle: 4}\n");
  });
  EXPECT_NE(m.find("probes[0].particle: particle 4 does not exist: the scene has 4 particles"),
            std::string::npos)
      << m;
}

TEST(SceneBuild, ManyParticlesAreBuiltWithTheCellGrid) {
  // 401 x 401 = 160801 particles plus a 1-wall 2-dummy tank: the overlap check
  // must not be quadratic (this takes milliseconds; O(N^2) would take minutes).
  const SceneSpec s = parse_scene(
      "spacing: 0.0025\ndomain: {min: [-1, -1], max: [2, 2]}\ntime: {end: 1, dt: 0.01}\n"
      "materials: {w: {type: fluid}}\n"
      "regions:\n  - {kind: fluid, material: w, shape: rectangle, min: [0, 0], max: [1, 1]}\n"
      "  - {shape: wall, min: [0, 0], max: [1, 1]}\n",
      "big.yaml");
  ParticleStore store;
  build_particles(s, store);
  EXPECT_EQ(store.count(Kind::fluid), 160801u);
  // Wall ring 1: left 402 (y = -1..400), right 402, bottom 401 = 1205.
  EXPECT_EQ(store.count(Kind::wall), 1205u);
}

}  // namespace
}  // namespace mpsfsi

namespace mpsfsi {
namespace {

// Particles spread over more cells than a cell grid of the spacing allows
// (1000 m / 0.01 m squared = 1e10 cells): the overlap check falls back to
// sorting lattice indices and must find the same pair as the grid would.
TEST(SceneBuild, FarApartRegionsUseTheSortedOverlapCheck) {
  const std::string head =
      "spacing: 0.01\ndomain: {min: [-1, -1], max: [1001, 1001]}\ntime: {end: 1, dt: 0.01}\n"
      "materials: {w: {type: fluid}, s: {type: elastic, young: 1.0e6, poisson: 0.3}}\n"
      "regions:\n"
      "  - {name: near, kind: fluid, material: w, shape: rectangle, min: [0, 0], max: [0.02, 0.02]}\n"
      "  - {name: far, kind: fluid, material: w, shape: rectangle, min: [1000, 1000], max: [1000.02, 1000.02]}\n";
  const SceneSpec ok = parse_scene(head, "far.yaml");
  ParticleStore store;
  build_particles(ok, store);
  EXPECT_EQ(store.size(), 18u);  // two 3 x 3 blocks
  const std::string m = error_of([&] {
    const SceneSpec bad = parse_scene(
        head + "  - {name: ball, kind: solid, material: s, shape: disk, center: [0.03, 0.02], radius: 0.01}\n",
        "far.yaml");
    ParticleStore st;
    build_particles(bad, st);
  });
  // ball's points, lowest row first: (0.03, 0.01) is free, (0.02, 0.02) is the first
  // that hits 'near' (line 6); ball is on line 8.
  EXPECT_EQ(m, "far.yaml:8: regions[2]: regions 'near' (far.yaml:6) and 'ball' (far.yaml:8) "
               "overlap at (0.02, 0.02); move one or shrink it");
}

}  // namespace
}  // namespace mpsfsi
