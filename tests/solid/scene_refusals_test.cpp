// Settings the solid used to ignore, or answer with NaN, wrong numbers or endless
// sub-cycling (the solid bug hunt, /work/hunt_solid): each is a SceneError at its key,
// a BlowUp (exit 3), or a check that says it is not evaluated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "common/neighbour_search.hpp"
#include "common/phase_timer.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"
#include "solid/register_solid.hpp"
#include "solid/solid_physics.hpp"
#include "tests/solid/solid_case_runner.hpp"

namespace mpsfsi {
namespace {

// A 4 x 1 beam, 17 x 5 particles (l0 = 0.25), clamped at x = 0 unless the section says otherwise.
std::string beam(const std::string& materials_extra = "") {
  return "name: t\nspacing: 0.25\ndomain: {min: [-2, -2], max: [6, 2]}\ntime: {end: 1.0, dt: 1.0}\n"
         "materials:\n  beam: {type: elastic, density: 1.0, young: 1.0e7, poisson: 0.3}\n" +
         materials_extra +
         "regions:\n  - {name: beam, kind: solid, material: beam, shape: rectangle, min: [0, -0.5], max: [4, 0.5]}\n"
         "  - {name: blk, kind: wall, shape: rectangle, min: [-1, -1.5], max: [4, -1.0]}\n"
         "physics:\n  - solid:\n";
}
const std::string kClamp = "        - {type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}}\n";

struct Outcome {
  std::string scene_error, blowup;  // empty: none
  std::vector<std::string> warnings;  // Physics::warnings() after setup
  std::vector<Check> checks;
  double umax = 0.0;                // max |u| after the last step
  bool finite = true;
};

// Parses, sets up and runs `steps` steps of dt (default: time.dt) through SolidPhysics.
Outcome run(const std::string& text, int steps = 1, double dt = 0.0) {
  Outcome o;
  try {
    test::SolidSetup r(parse_scene(text, "t.yaml"));
    o.warnings = r.physics->warnings();
    if (dt == 0.0) dt = r.scene.time.dt;
    for (int k = 0; k < steps; ++k) r.step(dt);
    r.physics->checks(r.ctx, o.checks);
    for (const Vec2& u : r.solid().model().displacement()) {
      o.finite = o.finite && std::isfinite(u.x) && std::isfinite(u.y);
      o.umax = std::max(o.umax, norm(u));
    }
  } catch (const SceneError& e) {
    o.scene_error = e.what();
  } catch (const BlowUp& e) {
    o.blowup = e.what();
  }
  return o;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// 1a. The explicit sub-step ignored the damping -c v: at c dt > 2 every field was NaN.
TEST(SolidRefusals, ExplicitStepIncludesTheDamping) {
  const std::string load = "        - {type: point_load, at: [4, 0], force: [0, 100]}\n";
  const std::string head = beam() + "      scheme: explicit\n";
  // The undamped stable step 2/omega (Gershgorin), from the model.
  test::SolidSetup r(parse_scene(head + "      boundaries:\n" + kClamp + load, "t.yaml"));
  SolidModel& m = r.solid().model();
  const double dt0 = m.critical_dt(), w = 2.0 / dt0;
  // The limit of the scheme (solid_model.cpp): dt <= (2/w)(sqrt(1 + z^2) - z), z = c/(2w).
  for (const double c : {0.1 * w, w, 3.0 * w, 1e3 * w}) {
    m.set_damping(c);
    const double z = c / (2.0 * w);
    EXPECT_NEAR(m.critical_dt(), 2.0 / w * (std::sqrt(1.0 + z * z) - z), 1e-12 * dt0) << c;  // rounding only
  }
  // c = 3 w: the old step 0.9 (2/w) had c dt = 5.4 > 2 and diverged (NaN); the new one is
  // stable, and the damped beam stays within twice its static tip deflection (3.4e-4 here;
  // bound 1e-2 leaves room for the transient).
  char damping[64];
  std::snprintf(damping, sizeof damping, "      damping: %.17g\n", 3.0 * w);
  const Outcome o = run(head + damping + "      boundaries:\n" + kClamp + load, 5, 2000.0 * dt0);
  EXPECT_EQ(o.scene_error + o.blowup, "");
  EXPECT_TRUE(o.finite);
  EXPECT_LT(o.umax, 1e-2) << o.umax;
}

// 1b. A non-finite displacement stops the run (BlowUp, exit 3) naming the particle and the cause.
TEST(SolidRefusals, NonFiniteDisplacementIsABlowUp) {
  const Outcome o = run(beam() + "      boundaries:\n" + kClamp +
                        "        - {type: point_load, at: [4, 0], force: [1e308, 1e308]}\n");
  EXPECT_TRUE(has(o.blowup, "has a non-finite displacement")) << o.blowup << o.scene_error;
  EXPECT_TRUE(has(o.blowup, "step 0, t = 0 s: solid: particle ")) << o.blowup;
  EXPECT_TRUE(has(o.blowup, "largest load 1e+308 at boundaries[1]")) << o.blowup;
}

// 2a-2d. Settings of one scheme or surface given to another were ignored.
TEST(SolidRefusals, SettingsTheSchemeDoesNotUse) {
  const std::string fixed = "      boundaries:\n" + kClamp;
  const std::string vp = "  soft: {type: viscoplastic, density: 1, young: 1.0e4, poisson: 0, yield_stress: 1, "
                         "fluidity: 0.001}\n";
  std::string text = beam(vp) + "      scheme: explicit\n" + fixed;
  text.replace(text.find("material: beam"), 14, "material: soft");
  EXPECT_TRUE(has(run(text).scene_error, "physics[0].solid.scheme: the visco-plastic material 'soft' flows only "
                                         "under scheme: static"));
  // fluidity 0 (within the scene format's [0, inf)): a material that never flows, accepted.
  std::string never = beam("  soft: {type: viscoplastic, density: 1, young: 1.0e4, poisson: 0, yield_stress: 1, "
                           "fluidity: 0}\n") + fixed;
  never.replace(never.find("material: beam"), 14, "material: soft");
  EXPECT_EQ(run(never).scene_error, "");
  EXPECT_TRUE(has(run(beam() + "      scheme: newmark\n      fracture: {max_strain: 0.01}\n" + fixed).scene_error,
                  "solid.scheme: fracture is evaluated only by scheme: static"));
  // Keys of a scheme or surface the solid does not run: validated, unused and warned about
  // (an error would stop a --set of the scheme alone in a scene that gives them).
  const auto warned = [&](const std::string& text, const std::string& what) {
    const Outcome o = run(text);
    EXPECT_EQ(o.scene_error, "");
    ASSERT_EQ(o.warnings.size(), 1u) << what;
    EXPECT_TRUE(has(o.warnings[0], what)) << o.warnings[0];
  };
  for (const char* key : {"damping: 1", "cfl: 0.5", "initial: static", "newmark: {beta: 0.25}"}) {
    const std::string name = std::string(key).substr(0, std::string(key).find(':'));
    warned(beam() + "      " + key + "\n" + fixed,
           "physics[0].solid." + name + " (t.yaml:12) is not used: it applies only with scheme: ");
  }
  warned(beam() + "      scheme: newmark\n      cfl: 0.5\n" + fixed, "cfl (t.yaml:13) is not used: it applies only "
                                                                       "with scheme: explicit");
  warned(beam() + "      surface: ghost\n      zero_dr_at_fixed: true\n" + fixed,
         "zero_dr_at_fixed (t.yaml:13) is not used: it applies only with surface: literal or trapezoid");
  EXPECT_TRUE(run(beam() + fixed).warnings.empty());
  EXPECT_TRUE(has(run(beam() + "      damping: -1\n" + fixed).scene_error, "damping"));  // still validated
}

// Two bodies drawn apart but within r_e = 3 l0 were glued by their bonds without a word.
TEST(SolidRefusals, RegionsBondedAcrossAGapAreWarnedAbout) {
  const auto with = [&](const std::string& xmin) {
    std::string t = beam() + "      boundaries:\n" + kClamp;
    t.replace(t.find("physics:"), 8, "  - {name: tip, kind: solid, material: beam, shape: rectangle, min: [" + xmin +
                                          ", -0.5], max: [5, 0.5]}\nphysics:");
    return run(t);
  };
  const Outcome gap = with("4.5");  // one empty column (x = 4.25) between the bodies
  EXPECT_EQ(gap.scene_error, "");
  ASSERT_EQ(gap.warnings.size(), 1u);
  EXPECT_TRUE(has(gap.warnings[0], "solid: regions 'beam' and 'tip' are 2 spacings apart and still bonded ("))
      << gap.warnings[0];
  EXPECT_TRUE(has(gap.warnings[0], "bonds reach r_e = 3 spacings), so they deform as one body")) << gap.warnings[0];
  EXPECT_TRUE(with("4.25").warnings.empty());  // touching (adjacent columns): one body by design
}

// 2e. until: a load acts up to `until` (static runs too), 0 only with initial: static; bounded.
TEST(SolidRefusals, UntilIsBoundedAndReleasesTheLoad) {
  const std::string head = beam() + "      boundaries:\n" + kClamp;
  EXPECT_TRUE(has(run(head + "        - {type: point_load, at: [4, 0], force: [0, 100], until: -3}\n").scene_error,
                  "boundaries[1].until"));
  EXPECT_TRUE(has(run(head + "        - {type: point_load, at: [4, 0], force: [0, 100], until: 0}\n").scene_error,
                  "until: 0 releases the load at t = 0, before any step"));
  EXPECT_TRUE(has(run(beam() + "      boundaries:\n        - {type: fixed, box: {min: [0, -0.5], max: [0, 0.5]}, "
                               "until: 1}\n").scene_error,
                  "a fixed support holds for the whole run: remove until"));
  // Static: the load is there in the step that ends before `until`, and gone in the one after.
  const std::string rel = head + "        - {type: point_load, at: [4, 0], force: [0, 100], until: 1.5}\n";
  const Outcome one = run(rel, 1), two = run(rel, 2);
  EXPECT_GT(one.umax, 1e-5) << one.scene_error;  // tip deflection 3.4e-4 under the load
  EXPECT_EQ(two.umax, 0.0) << two.scene_error;   // no load: u = 0 exactly (a zero right-hand side)
}

// 3a-3c. Supports and loads that overrode or vanished into one another.
TEST(SolidRefusals, SupportsAndLoadsOnOneParticle) {
  const std::string head = beam() + "      boundaries:\n" + kClamp;
  const std::string two = run(head + "        - {type: fixed, at: [0, 0.5], value: [0.1, 0]}\n").scene_error;
  EXPECT_TRUE(has(two, "boundaries[1]: this support and boundaries[0] both fix ux of particle")) << two;
  EXPECT_TRUE(has(two, "at (0, 0.5), to 0.1 and 0")) << two;
  // The same value twice (a shared corner) is no conflict; x of one and y of another neither.
  EXPECT_EQ(run(head + "        - {type: fixed, box: {min: [0, 0.5], max: [4, 0.5]}, components: y}\n").scene_error,
            "");
  const std::string lost = run(head + "        - {type: point_load, at: [0, 0], force: [0, 100]}\n").scene_error;
  EXPECT_TRUE(has(lost, "boundaries[1]: the load acts on particle")) << lost;
  EXPECT_TRUE(has(lost, "which boundaries[0] fixes in y, the loaded component")) << lost;
  // A traction on the clamped edge vanishes whole; one whose edge holds a support keeps
  // the other particles' shares (the support takes its own, as creep_crack's stop does).
  const std::string edge = run(head + "        - {type: traction, box: {min: [0, -0.5], max: [0, 0.5]}, "
                                      "value: [-10, 0]}\n").scene_error;
  EXPECT_TRUE(has(edge, "every particle of the traction acts on particle")) << edge;
  const std::string stop = "        - {type: fixed, components: y, at: [4, 0]}\n"
                           "        - {type: traction, box: {min: [4, -0.5], max: [4, 0.5]}, value: [0, 10]}\n";
  EXPECT_EQ(run(head + stop).scene_error, "");
  // A load across a component that is free is kept (a roller in y, pulled in x).
  EXPECT_EQ(run(head + "        - {type: fixed, components: y, at: [4, 0]}\n"
                       "        - {type: point_load, at: [4, 0], force: [100, 0]}\n").scene_error,
            "");
  const auto traction = [&](const std::string& value, const std::string& resultant) {
    return run(head + "        - {type: traction, box: {min: [4, -0.5], max: [4, 0.5]}, value: " + value +
               ", resultant: " + resultant + "}\n").scene_error;
  };
  EXPECT_EQ(traction("[0, 10]", "[0, 5]"), "");
  EXPECT_TRUE(has(traction("[0, 10]", "[3, 5]"), "differ in which components are 0 (x)"));
  EXPECT_TRUE(has(traction("[1, 10]", "[0, 5]"), "differ in which components are 0 (x)"));
  EXPECT_TRUE(has(traction("[0, 10]", "[0, -5]"), "point opposite ways in y"));
  EXPECT_TRUE(has(traction("[1, 10]", "[1, 5]"), "are not parallel"));
}

// 3d. surface: ghost with a point load on a surface particle gave a wrong, non-converging answer.
TEST(SolidRefusals, GhostPointLoadOnTheSurface) {
  const std::string head = beam() + "      surface: ghost\n      boundaries:\n" + kClamp;
  const std::string e = run(head + "        - {type: point_load, at: [4, 0], force: [0, 100]}\n").scene_error;
  EXPECT_TRUE(has(e, "boundaries[1]: surface: ghost: a point load on the surface particle at (4, 0) of the right "
                     "side")) << e;
  EXPECT_EQ(run(head + "        - {type: point_load, at: [2, 0], force: [0, 100]}\n").scene_error, "");
}

// 4. A crack along a row of particle centres cut only the bonds that jump over the row.
TEST(SolidRefusals, CrackThroughParticleCentres) {
  const std::string head = beam() + "      boundaries:\n" + kClamp;
  const std::string e = run(head + "      cracks: [{from: [1, 0], to: [3, 0]}]\n").scene_error;
  EXPECT_TRUE(has(e, "cracks[0].to: the crack from (1, 0) to (3, 0) passes through the centre of particle")) << e;
  EXPECT_TRUE(has(e, "move it by half a spacing, 0.125")) << e;
  EXPECT_EQ(run(head + "      cracks: [{from: [1, 0.125], to: [3, 0.125]}]\n").scene_error, "");
}

// 5. The creep-bar reference is u = l[s/E + gamma (s - sY) t]: H = 0, uniaxial stress, tension.
TEST(SolidRefusals, CreepBarReferenceItCovers) {
  const auto bar = [](const std::string& hardening, const std::string& plane, const std::string& stress) {
    std::string t = beam("  soft: {type: viscoplastic, density: 1, young: 1.0e4, poisson: 0.3, yield_stress: 1, "
                         "fluidity: 0.001, hardening: " + hardening + "}\n") +
                    "      plane: " + plane + "\n      boundaries:\n" + kClamp +
                    "        - {type: traction, box: {min: [4, -0.5], max: [4, 0.5]}, value: [" + stress + ", 0]}\n"
                    "      checks:\n        creep_bar: {length: 4, stress: " + stress + ", at: [4, 0], "
                    "component: x}\n";
    t.replace(t.find("material: beam"), 14, "material: soft");
    return run(t, 1, 0.1).scene_error;
  };
  EXPECT_EQ(bar("0", "stress", "2"), "");
  EXPECT_TRUE(has(bar("5", "stress", "2"), "checks.creep_bar: the reference u(t) = l[s/E + gamma (s - sY) t] is "
                                           "that of a material without hardening"));
  EXPECT_TRUE(has(bar("0", "strain", "2"), "checks.creep_bar: the reference u(t) = l[s/E + gamma (s - sY) t] is "
                                           "that of a bar in uniaxial stress"));
  EXPECT_TRUE(has(bar("0", "stress", "-2"), "checks.creep_bar.stress: the reference"));
}

// 6. One step that needs more than kMaxSolidSubsteps sub-steps is refused at time.dt.
TEST(SolidRefusals, TooManySubstepsPerStep) {
  std::string vp = beam("  soft: {type: viscoplastic, density: 1, young: 1.0e4, poisson: 0, yield_stress: 1, "
                        "fluidity: 0.001}\n") + "      boundaries:\n" + kClamp;
  vp.replace(vp.find("material: beam"), 14, "material: soft");
  const std::string t1 = "time: {end: 1.0, dt: 1.0}";
  vp.replace(vp.find(t1), t1.size(), "time: {end: 1.0e7, dt: 1.0e7}");  // dt E gamma = 1e8
  const std::string e = run(vp).scene_error;
  EXPECT_TRUE(has(e, "t.yaml:4: time.dt: one step of 1e+07 s needs 1e+08 visco-plastic (dt E gamma <= 1) sub-steps of "
                     "0.1 s, more than the 100000 allowed; lower time.dt to 1e+04 s or less")) << e;
  std::string ex = beam() + "      scheme: explicit\n      boundaries:\n" + kClamp;
  ex.replace(ex.find(t1), t1.size(), "time: {end: 10, dt: 10}");
  EXPECT_TRUE(has(run(ex).scene_error, "time.dt: one step of 10 s needs"));
}

// 7. The checks' own settings: a frequency of a static solid, a stress section off the beam,
// an FE reference without ux or off the edge, and a note that names the file.
TEST(SolidRefusals, ChecksThatCannotBeEvaluated) {
  const std::string head = beam() + "      boundaries:\n" + kClamp;
  EXPECT_TRUE(has(run(head + "      checks:\n        frequency: {L: 4, h: 1, at: [4, 0]}\n").scene_error,
                  "checks.frequency: a static solve has no dynamics"));
  EXPECT_TRUE(has(run(head + "      checks:\n        timoshenko: {P: 1, L: 4, h: 1, stress_x: 6}\n").scene_error,
                  "checks.timoshenko.stress_x: stress_x = 6 (from the origin, x = 6) is outside the beam"));
  const auto dir = std::filesystem::temp_directory_path() / "mpsfsi_solid_refusals";
  std::filesystem::create_directories(dir);
  const auto put = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string zero = put("zero.csv", "y,ux,uy\n-0.5,0,0\n0.5,0,1e-3\n");
  const std::string off = put("off.csv", "y,ux,uy\n-0.5,1e-3,0\n3,1e-3,0\n");
  const std::string good = put("mine.csv", "y,ux,uy\n-0.5,1e-3,0\n0.5,1e-3,0\n");
  const auto fe = [&](const std::string& f) {
    return run(head + "      checks:\n        fe_reference: {file: " + f + ", x: 4, origin: [4, 0]}\n");
  };
  EXPECT_TRUE(has(fe(zero).scene_error, "checks.fe_reference.file: '" + zero + "' has ux = 0 in every row"));
  EXPECT_TRUE(has(fe(off).scene_error, "checks.fe_reference.file: '" + off + "' has a row at y = 3, off the edge"));
  const Outcome g = fe(good);
  ASSERT_EQ(g.scene_error, "");
  ASSERT_EQ(g.checks.size(), 1u);
  EXPECT_TRUE(has(g.checks[0].note, "(2 reference points of 2; mine.csv)")) << g.checks[0].note;
  std::filesystem::remove_all(dir);
}

// 8. A support that names a wall region says so (it said "check the coordinates").
TEST(SolidRefusals, SupportOnAWallRegion) {
  const std::string e = run(beam() + "      boundaries:\n        - {type: fixed, region: blk}\n").scene_error;
  EXPECT_TRUE(has(e, "boundaries[0]: the region blk is a wall region, not a solid one")) << e;
}

}  // namespace
}  // namespace mpsfsi
