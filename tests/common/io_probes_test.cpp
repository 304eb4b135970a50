#include "common/io/probes.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "common/io/atomic_file.hpp"

namespace mpsfsi {
namespace {

namespace fs = std::filesystem;

// Each test gets fresh scratch directories, removed when it ends.
class Probes : public ::testing::Test {
 protected:
  fs::path scratch(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("mpsfsi_io_probes_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    dirs_.push_back(d);
    return d;
  }
  void TearDown() override {
    for (const auto& d : dirs_) fs::remove_all(d);
  }

 private:
  std::vector<fs::path> dirs_;
};

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

constexpr double kL0 = 0.1;  // lattice spacing

// A 21 x 21 square lattice (spacing kL0, origin 0) with fields "xcoord" (= x),
// "velocity" (= (x, -2 y)), "region" (1 for x < 0.5, else 0), "force" (= (1, -2)).
void lattice(ParticleStore& s) {
  s.resize(21 * 21);
  auto pos = s.position();
  auto xc = s.add_field<double>("xcoord");
  auto vel = s.add_field<Vec2>("velocity");
  auto reg = s.add_field<std::int32_t>("region");
  auto f = s.add_field<Vec2>("force");
  for (int b = 0; b < 21; ++b)
    for (int a = 0; a < 21; ++a) {
      const std::size_t i = static_cast<std::size_t>(b * 21 + a);
      pos[i] = {a * kL0, b * kL0};
      xc[i] = pos[i].x;
      vel[i] = {pos[i].x, -2.0 * pos[i].y};
      reg[i] = pos[i].x < 0.45 ? 1 : 0;
      f[i] = {1.0, -2.0};
    }
}

SceneSpec scene_with(std::vector<ProbeSpec> probes) {
  SceneSpec sc;
  sc.spacing = kL0;
  RegionSpec r0, r1;
  r0.name = "tank";
  r1.name = "block";
  sc.regions = {r0, r1};
  sc.probes = std::move(probes);
  return sc;
}

ProbeSpec point(const std::string& name, const std::string& field, Vec2 at, double radius = 0.0) {
  ProbeSpec p;
  p.name = name;
  p.type = ProbeType::point;
  p.field = field;
  p.at = at;
  p.radius = radius;
  return p;
}

TEST_F(Probes, PointAverageOfALinearFieldIsExactAtSymmetricPoints) {
  ParticleStore s;
  lattice(s);
  ProbeSet ps(scene_with({point("cell", "xcoord", {1.05, 1.05}), point("site", "velocity", {10 * kL0, 7 * kL0})}),
              scratch("sym"));
  ps.sample(0.0, s);
  // A cell centre: the particles in range sit symmetrically about it, so the
  // weighted average of x is 1.05 up to round-off (1e-12: a dozen terms of O(1)).
  EXPECT_NEAR(ps.last_value("cell"), 1.05, 1e-12);
  // Exactly at a particle (same expression as its position): distance 0,
  // infinite weight, so the value is exactly that particle's own.
  EXPECT_EQ(ps.last_value("site", 0), 10 * kL0);
  EXPECT_EQ(ps.last_value("site", 1), -2.0 * (7 * kL0));
  EXPECT_THROW(ps.last_value("cell", 1), std::out_of_range);  // scalar field has no y
}

TEST_F(Probes, PointAverageUsesTheMpsWeightAndSkipsDummies) {
  ParticleStore s(3);
  auto pos = s.position();
  auto kind = s.kind();
  auto v = s.add_field<double>("p");
  pos[0] = {0.0, 0.0}; v[0] = 1.0;
  pos[1] = {0.3, 0.0}; v[1] = 2.0;
  pos[2] = {0.1, 0.05}; v[2] = 1000.0; kind[2] = Kind::dummy;  // close, but a dummy: ignored
  const fs::path d = scratch("weight");
  ProbeSet ps(scene_with({point("p", "p", {0.1, 0.0}, 0.5)}), d);
  ps.sample(0.25, s);
  // Eq. (6) with re = 0.5: w(0.1) = 4, w(0.2) = 1.5; (4*1 + 1.5*2)/5.5 = 14/11.
  EXPECT_NEAR(ps.last_value("p"), 14.0 / 11.0, 1e-15);  // a few roundings of O(1) numbers
  ps.flush();
  const auto l = lines(d / "probes" / "p.csv");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], "time,p,count");
  EXPECT_EQ(l[1].substr(0, 5), "0.25,");
  EXPECT_EQ(l[1].substr(l[1].size() - 2), ",2");  // two particles in range, the dummy not counted
}

TEST_F(Probes, NoParticleInRangeGivesAnEmptyValueNotNaN) {
  ParticleStore s;
  lattice(s);
  const fs::path d = scratch("empty");
  ProbeSet ps(scene_with({point("far", "velocity", {50.0, 50.0})}), d);
  ps.sample(0.0, s);
  EXPECT_TRUE(std::isnan(ps.last_value("far")));
  ps.flush();
  const auto l = lines(d / "probes" / "far.csv");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], "time,velocity_x,velocity_y,count");
  EXPECT_EQ(l[1], "0,,,0");
}

TEST_F(Probes, LineProbeSamplesEquallySpacedPoints) {
  ParticleStore s;
  lattice(s);
  ProbeSpec p;
  p.name = "line";
  p.type = ProbeType::line;
  p.field = "xcoord";
  p.from = {0.55, 1.05};
  p.to = {1.55, 1.05};
  p.samples = 3;
  const fs::path d = scratch("line");
  ProbeSet ps(scene_with({p}), d);
  ps.sample(0.0, s);
  // Samples at x = 0.55, 1.05, 1.55 (cell centres: exact by symmetry); mean 1.05.
  EXPECT_NEAR(ps.last_value("line"), 1.05, 1e-12);
  ps.flush();
  const auto l = lines(d / "probes" / "line.csv");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], "time,xcoord_s0,xcoord_s1,xcoord_s2");
  std::stringstream row(l[1]);
  std::string cell;
  std::vector<double> v;
  while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 4u);
  EXPECT_NEAR(v[1], 0.55, 1e-12);  // symmetric cell centre, round-off only
  EXPECT_NEAR(v[2], 1.05, 1e-12);
  EXPECT_NEAR(v[3], 1.55, 1e-12);
}

TEST_F(Probes, ParticleProbeFollowsTheIdThroughReordering) {
  ParticleStore s;
  lattice(s);
  ProbeSpec p;
  p.name = "tip";
  p.type = ProbeType::particle;
  p.field = "velocity";
  p.particle = 30;  // created at (a, b) = (9, 1)
  ProbeSet ps(scene_with({p}), scratch("particle"));
  ps.sample(0.0, s);
  EXPECT_EQ(ps.last_value("tip", 0), 9 * kL0);
  std::vector<std::uint32_t> reverse(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) reverse[i] = static_cast<std::uint32_t>(s.size() - 1 - i);
  s.permute(reverse);
  ASSERT_NE(s.id()[30], 30);  // the particle really moved
  ps.sample(1.0, s);
  EXPECT_EQ(ps.last_value("tip", 0), 9 * kL0);    // same particle, exact copy
  EXPECT_EQ(ps.last_value("tip", 1), -2.0 * kL0);
  EXPECT_EQ(ps.rows("tip"), 2u);
}

TEST_F(Probes, BodyProbeSumsAndAveragesOverTheRegion) {
  ParticleStore s;
  lattice(s);
  ProbeSpec p;
  p.name = "load";
  p.type = ProbeType::body;
  p.field = "force";
  p.region = "block";  // index 1: x < 0.45, i.e. columns a = 0..4: 5 * 21 = 105 particles
  const fs::path d = scratch("body");
  ProbeSet ps(scene_with({p}), d);
  ps.sample(0.0, s);
  EXPECT_EQ(ps.last_value("load", 0), 105.0);   // sum of 105 ones: exact
  EXPECT_EQ(ps.last_value("load", 1), -210.0);  // exact: integers in double
  ps.flush();
  const auto l = lines(d / "probes" / "load.csv");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], "time,sum_x,sum_y,mean_x,mean_y,count");
  EXPECT_EQ(l[1], "0,105,-210,1,-2,105");
}

// A wave gauge: the highest fluid particle within one spacing of x, + l0/2.
TEST_F(Probes, GaugeIsTheHighestFluidParticleNearXPlusHalfASpacing) {
  ParticleStore s;
  lattice(s);
  auto kind = s.kind();
  std::fill(kind.begin(), kind.end(), Kind::fluid);
  // Columns a = 10 and 11 (x = 1.0, 1.1) are within 0.1 of x = 1.03; their
  // top particles (10, 20), (11, 20), (11, 19) are walls, which do not count.
  for (const auto& [a, b] : {std::pair{10, 20}, std::pair{11, 20}, std::pair{11, 19}})
    kind[static_cast<std::size_t>(b * 21 + a)] = Kind::wall;
  ProbeSpec g;
  g.name = "g";
  g.type = ProbeType::gauge;
  g.x = 1.03;
  ProbeSpec none = g;
  none.name = "dry";
  none.x = 5.0;  // no particle within 0.1
  const fs::path d = scratch("gauge");
  ProbeSet ps(scene_with({g, none}), d);
  ps.sample(0.0, s);
  EXPECT_DOUBLE_EQ(ps.last_value("g"), 19 * kL0 + 0.5 * kL0);  // row 19 of column 10
  EXPECT_TRUE(std::isnan(ps.last_value("dry")));
  ps.flush();
  const auto l = lines(d / "probes" / "g.csv");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], "time,elevation,count");
  EXPECT_EQ(l[1].substr(l[1].rfind(',')), ",39");  // 20 + 19 fluid particles in the two columns
  EXPECT_EQ(lines(d / "probes" / "dry.csv")[1], "0,,0");
}

TEST_F(Probes, EveryThinsTheSamplesAndForceAddsTheLast) {
  ParticleStore s;
  lattice(s);
  ProbeSpec p = point("p", "xcoord", {1.05, 1.05});
  p.every = 0.1;
  ProbeSpec q = point("q", "xcoord", {1.05, 1.05});  // every = 0: each call
  ProbeSet ps(scene_with({p, q}), scratch("every"));
  double t = 0.0;
  for (int k = 0; k <= 53; ++k) {  // t accumulates round-off, as in a time loop
    ps.sample(t, s);
    if (k < 53) t += 0.01;
  }
  // Rows at t = 0, 0.1, ..., 0.5: six, despite round-off in t.
  EXPECT_EQ(ps.rows("p"), 6u);
  EXPECT_EQ(ps.rows("q"), 54u);
  ps.sample(t, s, true);  // final time 0.53: p gets a row, q already has one at t
  EXPECT_EQ(ps.rows("p"), 7u);
  EXPECT_EQ(ps.rows("q"), 54u);
}

// An `every` far below the step (1e-20 s) counted the schedule up one interval at a time,
// 1e17 of them a step: it now samples at every step, and an `every` of 1e-7 s (several
// thousand intervals a step) keeps its exact schedule.
TEST_F(Probes, AnEveryFarBelowTheStepSamplesEachStep) {
  ParticleStore s;
  lattice(s);
  ProbeSpec p = point("p", "xcoord", {1.05, 1.05});
  p.every = 1e-20;
  ProbeSpec q = point("q", "xcoord", {1.05, 1.05});
  q.every = 1e-7;
  ProbeSet ps(scene_with({p, q}), scratch("tiny_every"));
  for (int k = 0; k <= 20; ++k) ps.sample(0.001 * k, s);
  EXPECT_EQ(ps.rows("p"), 21u);
  EXPECT_EQ(ps.rows("q"), 21u);
}

TEST_F(Probes, RestoredStateContinuesWithTheSameBytes) {
  ParticleStore s;
  lattice(s);
  ProbeSpec p = point("p", "velocity", {1.05, 1.05});
  p.every = 0.1;
  ProbeSpec b;
  b.name = "load";
  b.type = ProbeType::body;
  b.field = "force";
  b.region = "block";
  const SceneSpec sc = scene_with({p, b});
  const fs::path whole = scratch("whole"), split = scratch("split");
  ProbeSet uninterrupted(sc, whole);
  std::vector<ProbeState> saved;
  {
    ProbeSet first(sc, split);
    for (int k = 0; k <= 25; ++k) {
      uninterrupted.sample(0.01 * k, s);
      first.sample(0.01 * k, s);
    }
    saved = first.state();
  }
  ProbeSet second(sc, split);  // as after a restart
  second.restore(saved);
  for (int k = 26; k <= 40; ++k) {
    uninterrupted.sample(0.01 * k, s);
    second.sample(0.01 * k, s);
  }
  uninterrupted.flush();
  second.flush();
  for (const char* name : {"p.csv", "load.csv"}) {
    std::ifstream a(whole / "probes" / name), c(split / "probes" / name);
    std::stringstream sa, sc2;
    sa << a.rdbuf();
    sc2 << c.rdbuf();
    EXPECT_EQ(sa.str(), sc2.str()) << name;  // byte-identical: same rows at the same times
  }
  EXPECT_EQ(second.rows("p"), 5u);  // t = 0, 0.1, 0.2, 0.3, 0.4
  EXPECT_EQ(second.last_value("load", 1), -210.0);  // restored last row, then resampled: exact sum
  ProbeState stranger;
  stranger.name = "nope";
  EXPECT_THROW(second.restore({stranger}), std::invalid_argument);
}

TEST_F(Probes, MissingFieldNamesProbeFieldAndTheFieldsThatExist) {
  ParticleStore s(4);
  ProbeSpec p = point("gauge", "pressure", {0.0, 0.0});
  p.loc = {"dam.yaml", 42, 3};
  ProbeSet ps(scene_with({p}), scratch("missing"));
  try {
    ps.sample(0.0, s);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("probe 'gauge' (dam.yaml:42)"), std::string::npos) << m;
    EXPECT_NE(m.find("'pressure'"), std::string::npos) << m;
    EXPECT_NE(m.find("position, kind, id"), std::string::npos) << m;
  }
}

TEST_F(Probes, SceneMistakesThrowSceneError) {
  ProbeSpec body;
  body.name = "b";
  body.type = ProbeType::body;
  body.field = "force";
  body.region = "nowhere";
  const fs::path d = scratch("scene");  // never written: construction fails first
  EXPECT_THROW(ProbeSet(scene_with({body}), d), SceneError);
  EXPECT_THROW(ProbeSet(scene_with({point("a", "x", {}), point("a", "y", {})}), d), SceneError);
}

TEST_F(Probes, FlushWithoutSamplesWritesNothingAndBadOutThrowsIoError) {
  ParticleStore s;
  lattice(s);
  const fs::path d = scratch("flush");
  ProbeSet ps(scene_with({point("p", "xcoord", {1.05, 1.05})}), d / "file_not_dir");
  ps.flush();  // nothing sampled: no file, no directory
  EXPECT_FALSE(fs::exists(d / "file_not_dir"));
  write_file_atomic(d / "file_not_dir", "x");
  ps.sample(0.0, s);
  EXPECT_THROW(ps.flush(), IoError);
}

TEST_F(Probes, EvaluateChecksUsesTheLastValues) {
  ParticleStore s;
  lattice(s);
  SceneSpec sc = scene_with({point("cell", "xcoord", {1.05, 1.05})});
  auto check = [](const std::string& name, const std::string& probe, double ref, double tol, bool rel) {
    CheckSpec c;
    c.name = name;
    c.probe = probe;
    c.reference = ref;
    c.tolerance = tol;
    c.relative = rel;
    return c;
  };
  sc.checks = {check("x_at_cell", "cell", 1.05, 1e-9, true), check("x_wrong", "cell", 2.0, 0.01, false),
               check("no_probe", "nope", 1.0, 0.1, true)};
  ProbeSet ps(sc, scratch("checks"));
  ps.sample(0.0, s);
  const auto checks = evaluate_checks(sc, ps);
  ASSERT_EQ(checks.size(), 3u);
  EXPECT_TRUE(checks[0].pass);
  EXPECT_NEAR(checks[0].measured, 1.05, 1e-12);  // same symmetric average as above
  EXPECT_FALSE(checks[1].pass);
  EXPECT_NEAR(checks[1].error, 0.95, 1e-12);     // absolute error |1.05 - 2|
  EXPECT_FALSE(checks[2].pass);
  EXPECT_TRUE(std::isnan(checks[2].measured));
  EXPECT_NE(checks[2].note.find("'nope'"), std::string::npos);
}

}  // namespace
}  // namespace mpsfsi
