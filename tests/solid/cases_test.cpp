// Regression tests of the case scenes in cases/ (issue 3), run through SolidPhysics.
// Where the paper's model misses an issue-3 tolerance the test records the measured
// value as a known gap (docs/solid.md, "Known gaps") and asserts what does hold:
// convergence under refinement.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "common/io/csv_number.hpp"
#include "common/reference_curve.hpp"

#include "solid_case_runner.hpp"

namespace mpsfsi {
namespace {

const std::string kCases = std::string(MPSFSI_SOURCE_DIR) + "/cases/";

void print(const test::CaseRun& r) {
  for (const auto& c : r.checks)
    std::printf("  %-45s measured %.6g reference %.6g error %.4g tol %.4g %s\n", c.name.c_str(), c.measured,
                c.reference, c.error, c.tolerance, c.pass ? "pass" : "FAIL");
  std::printf("  particles %zu, %.3f s\n", r.particles.size(), r.seconds);
}

double check_error(const test::CaseRun& r, const std::string& name) {
  const Check* c = r.check(name);
  EXPECT_NE(c, nullptr) << name;
  return c ? c->error : 1e300;
}

// The cantilever's tip error at spacings 1/4, 1/8, 1/16 (85, 297, 1105 particles) with
// the surface model and traction distribution given.
std::array<double, 3> cantilever_tip_errors(const std::string& surface, const std::string& distribution) {
  std::array<double, 3> e{};
  int q = 0;
  for (const char* s : {"0.25", "0.125", "0.0625"}) {
    auto r = test::run_case(kCases + "cantilever/scene.yaml",
                            {std::string("spacing=") + s, "physics.0.solid.surface=" + surface,
                             "physics.0.solid.boundaries.1.distribution=" + distribution});
    print(*r);
    e[static_cast<std::size_t>(q++)] = check_error(*r, "solid.cantilever_tip_deflection");
  }
  return e;
}

// The FE reference is the loaded edge's displacement: its x must be an edge (session 22:
// x = 20 compared an interior line with it, and x = 50 matched no point and read 1e300).
TEST(Cases, TensilePlateReferenceIsAnEdge) {
  for (const char* x : {"20", "50"}) {
    try {
      test::run_case(kCases + "tensile_plate/scene.yaml", {std::string("physics.0.solid.checks.fe_reference.x=") + x});
      ADD_FAILURE() << "x = " << x << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("fe_reference.x: x = ") + x +
                                           " is not an edge of the solid (its particles span x = 0 to 32)"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Cases, TensilePlateConvergesToFeReference) {
  // The case (surface: ghost) at 289 and 1089 particles (spacing 2 and 1), and the paper's
  // literal model at 289 for comparison (its known gap: 3.41 %).
  auto r1 = test::run_case(kCases + "tensile_plate/scene.yaml");
  auto r2 = test::run_case(kCases + "tensile_plate/scene.yaml", {"spacing=1.0"});
  auto lit = test::run_case(kCases + "tensile_plate/scene.yaml",
                            {"physics.0.solid.surface=literal", "physics.0.solid.boundaries.2.distribution=edge",
                             "physics.0.solid.boundaries.3.distribution=edge"});
  print(*r1);
  print(*r2);
  print(*lit);
  const double e1 = check_error(*r1, "solid.tensile_plate_fe_max_error");
  const double e2 = check_error(*r2, "solid.tensile_plate_fe_max_error");
  const double el = check_error(*lit, "solid.tensile_plate_fe_max_error");
  // Issue 3: within 3 % of max ux at 289 particles (measured 0.169 %) and falling with
  // refinement (0.092 % at 1089; the window 0.75 leaves the measured ratio 0.54 room).
  EXPECT_LT(e1, 0.03);
  EXPECT_LT(e2, 0.75 * e1);
  // The literal model's value, as a regression of the paper's model (3.41 %, within 0.1 %).
  EXPECT_NEAR(el, 0.0341, 0.001);
}

TEST(Cases, CantileverTipIsExactWithGhostSurfaces) {
  // The case (surface: ghost) at 85, 175, 297, 1105 and 4257 particles (spacing 1/4, 1/6,
  // 1/8, 1/16, 1/32; the paper's ladder runs from 85 to 4257). The Timoshenko field is a
  // cubic, which the ghosts and the interior stencil reproduce exactly
  // (GhostSurface.TimoshenkoCantileverIsReproducedExactly): the tip error is rounding,
  // measured 1e-12 at 85 growing to 1.3e-10 at 4257 with the condition of the system.
  // The bound 1e-8 is far below the 1 % and far above rounding.
  std::unique_ptr<test::CaseRun> finest;
  for (const char* s : {"0.25", "0.16666666666666667", "0.125", "0.0625", "0.03125"}) {
    auto r = test::run_case(kCases + "cantilever/scene.yaml", {std::string("spacing=") + s});
    print(*r);
    EXPECT_LT(check_error(*r, "solid.cantilever_tip_deflection"), 1e-8) << "spacing " << s;
    finest = std::move(r);
  }
  // σx and τxy on x = 2, >= 2 l0 from the edges, within the 5 % at the finest
  // resolution. With the ghosts' D and R in the recovery (Eq. 19 over the real bonds), σx
  // (linear in y) is exact too (measured 9e-11) and τxy (quadratic) converges at second
  // order (3.1e-4 / 1.7e-4 / 4.3e-5 / 1.1e-5 at 175 / 297 / 1105 / 4257): the tighter
  // bounds below keep 10x room over those.
  const double sx = check_error(*finest, "solid.cantilever_sigma_xx"), tx = check_error(*finest, "solid.cantilever_tau_xy");
  EXPECT_LT(sx, 0.05);
  EXPECT_LT(tx, 0.05);
  EXPECT_LT(sx, 1e-8);
  EXPECT_LT(tx, 1e-4);
}

TEST(Cases, CantileverTrapezoidConvergesSecondOrder) {
  // surface: trapezoid with distribution: consistent (the cases' model until session 12)
  // at 85, 297 and 1105 particles: measured 23.5 / 7.3 / 1.7 %, ratios 3.2 and 4.3 per
  // halving of l0 (second order; first order would give 2).
  const auto e = cantilever_tip_errors("trapezoid", "consistent");
  EXPECT_GT(e[0] / e[1], 2.8);
  EXPECT_GT(e[1] / e[2], 2.8);
  EXPECT_NEAR(e[0], 0.235, 0.01);  // regression of the option's values
}

TEST(Cases, CantileverLiteralModelConvergesFirstOrder) {
  // The paper's model as printed (surface: literal, distribution: edge) at 85, 297, 1105
  // particles: the surface rows keep full cells and full bonds, so the beam acts about one
  // spacing thicker and the error halves with the spacing (docs/solid.md).
  const auto e = cantilever_tip_errors("literal", "edge");
  // Ratio window [1.7, 2.3]: measured 1.83 and 1.98; a second-order model would give 4.
  EXPECT_GT(e[0] / e[1], 1.7);
  EXPECT_LT(e[0] / e[1], 2.3);
  EXPECT_GT(e[1] / e[2], 1.7);
  EXPECT_LT(e[1] / e[2], 2.3);
  // Regression of the literal model's values (measured 41.8 / 22.9 / 11.5 %): within 1 % of
  // each, a change of the model shows here first.
  EXPECT_NEAR(e[0], 0.418, 0.01);
  EXPECT_NEAR(e[2], 0.115, 0.01);
}

TEST(Cases, ViscoplasticBar) {
  auto r = test::run_case(kCases + "viscoplastic_bar/scene.yaml");
  print(*r);
  const double err = check_error(*r, "solid.viscoplastic_bar_end_displacement");
  // The visco-plastic law itself is tested exactly in viscoplastic_test.cpp.
  const auto& m = r->solid().model();
  double syy = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < m.size(); ++k) {
    const Vec2 x = m.bonds().x0[k];
    if (x.y > 3.0 && x.y < 7.0 && x.x > 0.7 && x.x < 1.8) { syy += m.stress()[k].yy; ++n; }
  }
  syy /= n;
  std::printf("  mean interior sigma_yy %.4f (nominal 30)\n", syy);
  // With surface: trapezoid the lattice width is the bar's 2.5 mm, so the interior stress is
  // the nominal 30 N/mm^2 (global equilibrium; 0.5 % for the stress recovery and end effects).
  EXPECT_NEAR(syy, 30.0, 0.15);
  EXPECT_LT(err, 0.01);  // issue 3: within 1 % at every output time (measured 0.66 %)
}

// The creep_bar reference is the bar material's law (session 22: the check read its
// own yield_stress, and a value that differed from the material's compared the run
// with another bar). Below the yield stress the bar does not creep: the reference is
// the elastic l s/E, which the run meets.
TEST(Cases, ViscoplasticBarReferenceIsTheMaterialsLaw) {
  const std::string scene = kCases + "viscoplastic_bar/scene.yaml";
  try {
    test::run_case(scene, {"physics.0.solid.checks.creep_bar.yield_stress=100"});
    FAIL() << "a yield_stress other than the material's was accepted";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("creep_bar.yield_stress: the check's yield stress 100 is not that of the bar's material 'bar' "
                     "(20)"),
              std::string::npos)
        << m;
  }
  // The bar's length and load are the check's too.
  for (const auto& [set, says] : std::vector<std::pair<std::string, std::string>>{
           {"physics.0.solid.checks.creep_bar.length=12",
            "creep_bar.length: the check's bar is 12 long, and the solid's particles span 10 along y"},
           {"physics.0.solid.checks.creep_bar.stress=40",
            "creep_bar.stress: no uniform traction of the boundaries pulls the bar with 40 along y"}}) {
    try {
      test::run_case(scene, {set});
      ADD_FAILURE() << set << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
  auto same = test::run_case(scene, {"physics.0.solid.checks.creep_bar.yield_stress=20"});  // equal: accepted
  EXPECT_LT(check_error(*same, "solid.viscoplastic_bar_end_displacement"), 0.01);
  // sigma_Y above the load: elastic only, u = l s/E = 0.03 mm at every time (measured error
  // 0.38 %, the elastic solve's; a reference that still crept with sigma_Y = 20 would be
  // off by l gamma (30 - 20) t = 0.1 mm, three times u, after a day).
  auto elastic = test::run_case(scene, {"materials.bar.yield_stress=1e9"});
  EXPECT_LT(check_error(*elastic, "solid.viscoplastic_bar_end_displacement"), 0.01);
}

}  // namespace
}  // namespace mpsfsi

namespace mpsfsi {
namespace {

// Φ(t/t_f) of Eq. (35), 0.25 (ζ - ζ0)/ζ0, from the run's opening series (re-derived here
// from the paper, not from the module's own helper).
Curve phi_of(test::CaseRun& r) {
  Curve c;
  const auto& s = r.solid().probe_series();
  const double tf = *r.solid().fracture_time(), z0 = s.front().second;
  for (const auto& [t, z] : s) {
    c.x.push_back(t / tf);
    c.y.push_back(0.25 * (z - z0) / z0);
  }
  return c;
}

double mean_rate(const Curve& c, double from, double to) { return (c.at(to) - c.at(from)) / (to - from); }

TEST(Cases, CreepCrackFailsAtFiniteTime) {
  auto r = test::run_case(kCases + "creep_crack/scene.yaml");
  print(*r);
  const auto tf = r->solid().fracture_time();
  const auto& s = r->solid().probe_series();
  ASSERT_GE(s.size(), 3u);
  std::printf("  t_f = %g h, zeta0 = %g, zeta(last) = %g, broken bonds %zu of %zu\n", tf ? *tf : -1.0, s.front().second,
              s.back().second, r->solid().model().bonds().bond_count() - r->solid().model().bonds().alive_count(),
              r->solid().model().bonds().bond_count());
  ASSERT_TRUE(tf.has_value()) << "no fracture within the run";
  // and the run says so (summary.json's events): the fields after t_f hold the last state
  const auto events = r->solid().events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].find("solid: fracture at t_f = " + csv_number(*tf) + " s: the bonds over fracture.max_strain"),
            0u)
      << events[0];
  // Deformation grows under constant load: the opening increases monotonically until t_f.
  for (std::size_t k = 1; k < s.size(); ++k) EXPECT_GE(s[k].second, s[k - 1].second - 1e-12 * std::abs(s[k].second));
  EXPECT_GT(s.back().second, 1.5 * s.front().second);  // creep more than half the elastic opening

  // The shape of a creep curve to fracture, which Yokobori's master curve has (paper Fig. 15;
  // its points are not in the refdata, docs/solid.md "Creep crack"): a primary stage whose
  // rate falls, a secondary one, and a tertiary one that accelerates into fracture. Measured
  // mean dPhi/d(t/t_f): 1.10 over [0, 0.1], 0.665 over [0.4, 0.6], 6.57 over the last tenth
  // (t/t_f 0.8875-0.9875). Asserted: primary above secondary by 20 % and tertiary at least
  // 3x secondary, well inside what was measured (1.7x and 10x) but far from a straight line
  // (1x) or a creep without fracture (the last tenth no faster than the middle).
  const Curve phi = phi_of(*r);
  const double end = phi.x.back();
  const double primary = mean_rate(phi, 0.0, 0.1), secondary = mean_rate(phi, 0.4, 0.6),
               tertiary = mean_rate(phi, end - 0.1, end);
  std::printf("  dPhi/d(t/t_f): primary %.3f, secondary %.3f, tertiary %.3f (to t/t_f = %.4f)\n", primary,
              secondary, tertiary, end);
  EXPECT_GT(primary, 1.2 * secondary);
  EXPECT_GT(tertiary, 3.0 * secondary);
}

// A master curve given as `reference` is compared point by point: here the run's own Φ
// raised by 0.05 at t/t_f = 0.1, 0.2, ..., 0.9 (and one point past the run's end, which is
// left out) must read RMS 0.05 from 9 points. A wrong normalisation of t or Φ, or a
// reference read in the wrong column, would not.
TEST(Cases, CreepCrackMasterCurveIsComparedAtItsPoints) {
  auto first = test::run_case(kCases + "creep_crack/scene.yaml");
  ASSERT_TRUE(first->solid().fracture_time().has_value());
  const Curve phi = phi_of(*first);
  const auto dir = std::filesystem::temp_directory_path() / "mpsfsi_master_curve";
  std::filesystem::create_directories(dir);
  const auto file = dir / "master.csv";
  {
    std::ofstream o(file);
    o.precision(17);
    o << "# test reference\nt_over_tf,Phi\n";
    for (int k = 1; k <= 9; ++k) o << 0.1 * k << ',' << phi.at(0.1 * k) + 0.05 << '\n';
    o << 0.999 << ',' << 5.0 << '\n';
  }
  auto r = test::run_case(kCases + "creep_crack/scene.yaml",
                          {"physics.0.solid.checks.creep_crack.reference=" + file.string(),
                           "physics.0.solid.checks.creep_crack.tolerance=0.06"});
  std::filesystem::remove_all(dir);
  const Check* c = r->check("solid.creep_crack_master_curve");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->measured, 0.05, 1e-9);  // rounding of the CSV's 17 digits and of the interpolation
  EXPECT_TRUE(c->pass);
  EXPECT_NE(c->note.find("9 of 10 within the run"), std::string::npos) << c->note;
}

}  // namespace
}  // namespace mpsfsi
