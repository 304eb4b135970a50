// User-caused errors in the solid section end in a SceneError with file:line: key.path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/neighbour_search.hpp"
#include "common/phase_timer.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"
#include "solid/register_solid.hpp"
#include "solid/solid_physics.hpp"
#include "tests/solid/solid_case_runner.hpp"

namespace mpsfsi {
namespace {

const char* kBase = R"(name: t
spacing: 0.25
domain: {min: [-1, -2], max: [5, 2]}
time: {end: 1.0, dt: 1.0}
materials:
  beam: {type: elastic, density: 1.0, young: 1.0e7, poisson: 0.3}
regions:
  - {name: beam, kind: solid, material: beam, shape: rectangle, min: [0, -0.5], max: [4, 0.5]}
physics:
  - solid:
)";

// Parses kBase + section, builds and sets up the solid; returns the SceneError text ("" if none).
std::string error_of(const std::string& section) {
  try {
    test::SolidSetup r(parse_scene(std::string(kBase) + section, "t.yaml"));
    r.step(1.0);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SolidSceneErrors, ReBelowOneSpacing) {
  const std::string e = error_of("      re: 0.5\n      boundaries: [{type: fixed, region: beam}]\n");
  EXPECT_NE(e.find("t.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("re"), std::string::npos) << e;
  EXPECT_NE(e.find("re >= 1"), std::string::npos) << e;
}

TEST(SolidSceneErrors, UnknownKeyAndBadEnum) {
  EXPECT_NE(error_of("      sheme: static\n").find("sheme"), std::string::npos);
  EXPECT_NE(error_of("      scheme: implicit\n").find("scheme"), std::string::npos);
}

TEST(SolidSceneErrors, EmptySelectionNamesTheBoundary) {
  const std::string e = error_of("      boundaries: [{type: fixed, box: {min: [10, 10], max: [11, 11]}}]\n");
  EXPECT_NE(e.find("boundaries[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("selects no solid particle"), std::string::npos) << e;
}

TEST(SolidSceneErrors, StaticSolidWithoutSupport) {
  const std::string e = error_of("      boundaries: [{type: point_load, at: [4, 0], force: [0, 1]}]\n");
  EXPECT_NE(e.find("fixed"), std::string::npos) << e;
}

TEST(SolidSceneErrors, FreeRotationIsReportedNotSolved) {
  // One fixed particle leaves the rigid rotation free: a SceneError, not a wrong answer.
  const std::string e = error_of("      boundaries: [{type: fixed, at: [2, 0]}, {type: point_load, at: [4, 0], force: [1, 0]}]\n");
  EXPECT_NE(e.find("singular"), std::string::npos) << e;
}

// A crack that cuts no bond ran the uncracked solid without a word (session 22).
TEST(SolidSceneErrors, CrackThatCutsNoBond) {
  const std::string fixed = "      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}]\n";
  const std::string e = error_of(fixed + "      cracks: [{from: [1, -0.4], to: [1, 0.4]}, {from: [10, 0], to: [11, 0]}]\n");
  EXPECT_NE(e.find("t.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("cracks[1].to: the crack from (10, 0) to (11, 0) cuts no bond of the solid"), std::string::npos)
      << e;
  // An edge crack into the beam between two columns cuts bonds: no error.
  EXPECT_EQ(error_of(fixed + "      cracks: [{from: [1.1, -0.6], to: [1.1, 0.1]}]\n"), "");
}

// A crack that cuts the free end off the support: the matrix is singular (it
// factorised with a pivot ratio of 4.9e-14, just above the old 1e-14 bound, on
// the creep-crack plate cut in two, and gave displacements of 5e12).
TEST(SolidSceneErrors, CrackThatSeparatesAPartIsSingular) {
  const std::string e = error_of(
      "      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}, "
      "{type: point_load, at: [4, 0], force: [0, 100]}]\n"
      "      cracks: [{from: [2.1, -1], to: [2.1, 1]}]\n");
  EXPECT_NE(e.find("singular"), std::string::npos) << e;
  EXPECT_NE(e.find("with cracks, check that none cuts a part of the solid off its supports"), std::string::npos) << e;
}

// A traction over an area (a box drawn over the beam instead of along its end)
// spread the load over interior particles without a word (session 22).
TEST(SolidSceneErrors, TractionOnInteriorParticles) {
  const std::string fixed = "      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}, ";
  const std::string e = error_of(fixed + "{type: traction, box: {min: [3, -0.5], max: [4, 0.5]}, value: [0, 100]}]\n");
  // Inside = all 28 lattice neighbours (up to 2 l0 in x and y, w(re = 3 l0) = 0): on the
  // 5-row beam at l0 = 0.25 the middle row y = 0, and of the box's columns x = 3, 3.25, 3.5.
  EXPECT_NE(e.find("boundaries[1]: a traction acts on the solid's surface, and the box selects 3 particle(s) inside "
                   "the solid, e.g. particle 46 at (3, 0)"),
            std::string::npos)
      << e;
  EXPECT_EQ(error_of(fixed + "{type: traction, box: {min: [4, -0.5], max: [4, 0.5]}, value: [0, 100]}]\n"), "");
}

// The Timoshenko check's beam is the one the scene supports and loads (session 22: a
// changed load or support with the check left as it was compared the run with another
// beam).
TEST(SolidSceneErrors, TimoshenkoCheckIsTheScenesBeam) {
  auto section = [](const char* support_p, const char* resultant) {
    return std::string("      boundaries:\n"
                       "        - {type: prescribed, function: timoshenko, P: ") + support_p +
           ", L: 4, h: 1, box: {min: [0, -0.5], max: [0, 0.5]}}\n"
           "        - {type: traction, box: {min: [4, -0.5], max: [4, 0.5]}, value: [0, 1500], profile: parabolic, "
           "resultant: [0, " + resultant + "]}\n"
           "      checks:\n        timoshenko: {P: 1000, L: 4, h: 1}\n";
  };
  EXPECT_EQ(error_of(section("1000", "1000")), "");
  EXPECT_NE(error_of(section("2000", "1000"))
                .find("timoshenko.P: the check's beam (P 1000, L 4, h 1, origin (0, 0)) is not that of the prescribed "
                      "support boundaries[0] (P 2000"),
            std::string::npos);
  EXPECT_NE(error_of(section("1000", "2000")).find("timoshenko.P: the check's end load P 1000 is not the tractions' "
                                                   "resultant (y: 2000)"),
            std::string::npos);
}

// A beam check's L and h are the solid's (kBase: a 4 x 1 beam).
TEST(SolidSceneErrors, BeamChecksAreTheSolidsBeam) {
  const std::string fixed = "      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}]\n";
  EXPECT_EQ(error_of(fixed + "      checks:\n        timoshenko: {P: 1, L: 4, h: 1}\n"), "");
  EXPECT_NE(error_of(fixed + "      checks:\n        timoshenko: {P: 1, L: 4, h: 2}\n")
                .find("timoshenko.h: the check's beam is 4 long and 2 deep, and the solid's particles span 4 in x and "
                      "1 in y"),
            std::string::npos);
  EXPECT_NE(error_of("      scheme: newmark\n" + fixed +
                     "      checks:\n        frequency: {L: 3, h: 1, at: [3, 0]}\n")
                .find("frequency.L: the check's beam is 3 long"),
            std::string::npos);
}

TEST(SolidSceneErrors, ValidSectionHasNoError) {
  EXPECT_EQ(error_of("      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}]\n"), "");
}

// The driver may reorder the particles (ParticleStore::permute); permuted() remaps the
// solid's particle indices, so the fields land on the same particle ids.
TEST(SolidPermute, FieldsFollowTheParticleIds) {
  SceneSpec s = parse_scene(std::string(kBase) +
                                "      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}},\n"
                                "                   {type: point_load, at: [4, 0.5], force: [0, 100]}]\n",
                            "t.yaml");
  ParticleStore a, b;
  build_particles(s, a);
  build_particles(s, b);
  PhysicsRegistry reg;
  register_solid(reg);
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ca{s, a, ns, timers, {}, 0.0, 0}, cb{s, b, ns, timers, {}, 0.0, 0};
  auto pa = reg.create(s.physics.at(0), s), pb = reg.create(s.physics.at(0), s);
  pa->setup(ca);
  pb->setup(cb);
  std::vector<std::uint32_t> rev(b.size());
  for (std::size_t i = 0; i < rev.size(); ++i) rev[i] = static_cast<std::uint32_t>(rev.size() - 1 - i);
  b.permute(rev);
  pb->permuted(rev);
  pa->step(ca, 1.0);
  pb->step(cb, 1.0);
  const auto ua = a.field<Vec2>("displacement");
  const auto ub = b.field<Vec2>("displacement");
  const auto ida = a.id(), idb = b.id();
  for (std::size_t i = 0; i < b.size(); ++i) {
    const std::size_t j = static_cast<std::size_t>(idb[i]);  // a is unpermuted: index == id
    ASSERT_EQ(ida[j], idb[i]);
    EXPECT_EQ(ub[i].x, ua[j].x);  // identical computation: bitwise equal
    EXPECT_EQ(ub[i].y, ua[j].y);
  }
}

// The coupling contract: a force written to "external_force" acts like the same point load.
TEST(SolidCoupling, ExternalForceActsLikeAPointLoad) {
  const std::string fixed = "      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}";
  SceneSpec s1 = parse_scene(std::string(kBase) + fixed + ", {type: point_load, at: [4, 0.5], force: [0, 100]}]\n", "t.yaml");
  SceneSpec s2 = parse_scene(std::string(kBase) + fixed + "]\n", "t.yaml");
  ParticleStore a, b;
  build_particles(s1, a);
  build_particles(s2, b);
  PhysicsRegistry reg;
  register_solid(reg);
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ca{s1, a, ns, timers, {}, 0.0, 0}, cb{s2, b, ns, timers, {}, 0.0, 0};
  auto pa = reg.create(s1.physics.at(0), s1), pb = reg.create(s2.physics.at(0), s2);
  pa->setup(ca);
  pb->setup(cb);
  auto ext = b.field<Vec2>("external_force");
  const auto pos = b.position();
  for (std::size_t i = 0; i < b.size(); ++i)
    if (std::abs(pos[i].x - 4.0) < 1e-9 && std::abs(pos[i].y - 0.5) < 1e-9) ext[i] = {0.0, 100.0};
  pa->step(ca, 1.0);
  pb->step(cb, 1.0);
  const auto ua = a.field<Vec2>("displacement"), ub = b.field<Vec2>("displacement");
  double umax = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) umax = std::max(umax, std::abs(ua[i].y));
  EXPECT_GT(umax, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(ub[i].x, ua[i].x, 1e-12 * umax);  // same linear system and load: rounding only
    EXPECT_NEAR(ub[i].y, ua[i].y, 1e-12 * umax);
  }
}

TEST(SolidSceneErrors, GhostSurfaceLimitsNameTheFix) {
  // surface: ghost (solid/ghost_surface.hpp) is for static elastic rectangles; each case
  // it does not cover ends in a SceneError with the key and the alternative.
  const std::string fixed = "      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}";
  const std::string e1 = error_of("      surface: ghost\n      scheme: explicit\n" + fixed + "]\n");
  EXPECT_NE(e1.find("t.yaml:"), std::string::npos) << e1;
  EXPECT_NE(e1.find("scheme: static"), std::string::npos) << e1;
  const std::string e2 = error_of("      surface: ghost\n      cracks: [{from: [2, -0.5], to: [2, 0]}]\n" + fixed + "]\n");
  EXPECT_NE(e2.find("crack"), std::string::npos) << e2;
  // A traction whose selection is not one side of the rectangle (two rows by the top
  // right corner; a box with interior particles is refused for every surface model,
  // TractionOnInteriorParticles).
  const std::string e3 = error_of("      surface: ghost\n" + fixed +
                                  ", {type: traction, box: {min: [3.5, 0.25], max: [4, 0.5]}, value: [0, 10]}]\n");
  EXPECT_NE(e3.find("boundaries"), std::string::npos) << e3;
  EXPECT_NE(e3.find("one side"), std::string::npos) << e3;
  // A traction on a fixed side.
  const std::string e4 = error_of("      surface: ghost\n" + fixed +
                                  ", {type: traction, box: {min: [0, -0.5], max: [0, 0.5]}, value: [10, 0]}]\n");
  EXPECT_NE(e4.find("left side"), std::string::npos) << e4;
  // Half a side clamped: no ghost rule for a stretch of fixed particles on a free side.
  const std::string e5 = error_of("      surface: ghost\n" + fixed + ", {type: fixed, box: {min: [2, -0.5], max: [3, -0.5]}}]\n");
  EXPECT_NE(e5.find("bottom side has a stretch of fixed particles"), std::string::npos) << e5;
  // A side fixed in one component only (a roller) is such a stretch too.
  const std::string e6 = error_of("      surface: ghost\n" + fixed +
                                  ", {type: fixed, components: y, box: {min: [0, -0.5], max: [4, -0.5]}}]\n");
  EXPECT_NE(e6.find("stretch of fixed particles"), std::string::npos) << e6;
  // The accepted form runs.
  EXPECT_EQ(error_of("      surface: ghost\n" + fixed +
                     ", {type: traction, box: {min: [4, -0.5], max: [4, 0.5]}, value: [0, 10]}]\n"),
            "");
}

// A point that names a particle (a point load's `at`, a check's point, the beam's tip
// origin + L) must lie within one spacing of the solid: a typo used to pick the nearest
// particle, however far.
TEST(SolidSceneErrors, PointsThatNameAParticleMustLieOnTheSolid) {
  const std::string fixed = "      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}";
  const std::string far_load = error_of(fixed + ", {type: point_load, at: [40, 0], force: [0, 1]}]\n");
  EXPECT_NE(far_load.find("t.yaml:"), std::string::npos) << far_load;
  EXPECT_NE(far_load.find("boundaries[1].at: no solid particle within one spacing (0.25) of (40, 0); the nearest "
                          "is at (4, 0), 36 away"),
            std::string::npos)
      << far_load;
  // Within a spacing: the nearest particle, as before.
  EXPECT_EQ(error_of(fixed + ", {type: point_load, at: [3.9, 0.1], force: [0, 1]}]\n"), "");
  const std::string tip = error_of(fixed + "]\n      checks:\n        timoshenko: {P: 1, L: 40, h: 1}\n");
  EXPECT_NE(tip.find("checks.timoshenko.L: no solid particle within one spacing"), std::string::npos) << tip;
  const std::string probe =
      error_of("      scheme: newmark\n" + fixed + "]\n      checks:\n        frequency: {L: 4, h: 1, at: [4, 2]}\n");
  EXPECT_NE(probe.find("checks.frequency.at: no solid particle within one spacing (0.25) of (4, 2)"),
            std::string::npos)
      << probe;
}

// The creep crack's master curve (`checks.creep_crack.reference`; and the FE reference's
// file, whose bad row is named too): a file that is not there
// or not a curve of t/t_f, and a tolerance without a curve or a curve without a tolerance,
// are the scene's errors, named by key, before anything runs.
TEST(SolidSceneErrors, CreepCrackMasterCurveFileAndTolerance) {
  const auto dir = std::filesystem::temp_directory_path() / "mpsfsi_solid_master_curve";
  std::filesystem::create_directories(dir);
  const auto put = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string good = put("good.csv", "t_over_tf,Phi\n0,0\n0.5,0.4\n1,2\n");
  const std::string late = put("late.csv", "t_over_tf,Phi\n0,0\n1.5,1\n");
  const std::string text = put("text.csv", "t_over_tf,Phi\n0,0\n0.5,x\n");
  const std::string head = "      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}]\n"
                           "      checks:\n        creep_crack: {a: [4, -0.5], b: [4, 0.5]";
  const auto with = [&](const std::string& keys) { return error_of(head + keys + "}\n"); };
  EXPECT_EQ(with(", reference: " + good + ", tolerance: 0.1"), "");
  const std::string missing = with(", reference: " + (dir / "nope.csv").string() + ", tolerance: 0.1");
  EXPECT_NE(missing.find("checks.creep_crack.reference: file '"), std::string::npos) << missing;
  EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
  const std::string bad_row = with(", reference: " + text + ", tolerance: 0.1");
  EXPECT_NE(bad_row.find(text + ":3: expected 2 finite numbers"), std::string::npos) << bad_row;
  const std::string beyond = with(", reference: " + late + ", tolerance: 0.1");
  EXPECT_NE(beyond.find("a master curve's first column is t/t_f, within [0, 1]"), std::string::npos) << beyond;
  const std::string lone_tol = with(", tolerance: 0.1");
  EXPECT_NE(lone_tol.find("checks.creep_crack.tolerance: a tolerance needs a reference curve"), std::string::npos)
      << lone_tol;
  const std::string fe = put("fe.csv", "y,ux,uy\n-0.5,0,0\n0.5,1e-3\n");
  const std::string fe_row =
      error_of("      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}]\n"
               "      checks:\n        fe_reference: {file: " + fe + ", x: 4}\n");
  EXPECT_NE(fe_row.find("checks.fe_reference.file: " + fe + ":3: expected 3 finite numbers"), std::string::npos)
      << fe_row;
  // a and b on one particle: zeta = 0 and Phi = 0/0 in every row of the CSV, before.
  const std::string same = error_of("      boundaries: [{type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}]\n"
                                    "      checks:\n        creep_crack: {a: [4, 0.5], b: [3.95, 0.5]}\n");
  EXPECT_NE(same.find("checks.creep_crack.b: a and b name the same solid particle"), std::string::npos) << same;
  const std::string no_tol = with(", reference: " + good);
  EXPECT_NE(no_tol.find("required key 'tolerance' is missing"), std::string::npos) << no_tol;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mpsfsi
