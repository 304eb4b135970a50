// Unit tests of the trapezoid surface correction (solid/surface_correction.hpp) and the
// consistent traction distribution (solid/consistent_traction.hpp): known volume
// fractions and bond weights on a lattice block, and patch tests (a uniform stress is
// an exact discrete equilibrium).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "solid/consistent_traction.hpp"
#include "solid/loads.hpp"
#include "solid/spring_model.hpp"
#include "solid/surface_correction.hpp"
#include "solid_case_runner.hpp"
#include "solid_test_util.hpp"

namespace mpsfsi {
namespace {

constexpr int kNx = 21, kNy = 11;

std::size_t at(int a, int b) { return static_cast<std::size_t>(b * kNx + a); }

// Internal force per unit volume (Eq. 17) of the uniform strain eps.
std::vector<Vec2> uniform_residual(const Bonds& b, const Lame& l, double exx, double eyy) {
  std::vector<Vec2> u(b.size()), F(b.size());
  std::vector<double> D(b.size()), R(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) u[k] = Vec2{exx * b.x0[k].x, eyy * b.x0[k].y};
  std::vector<Lame> lame(b.size(), l);
  divergence_rotation(b, u, D, R);
  internal_force(b, lame, u, D, R, {}, F);
  return F;
}

TEST(TrapezoidSurface, VolumeFractionsAndEdgeBondWeights) {
  const double l0 = 0.5;
  const auto p = test::lattice(kNx, kNy, l0);
  Bonds lit = test::lattice_bonds(p, l0, 3.0);
  Bonds b = test::lattice_bonds(p, l0, 3.0);
  const auto phi = apply_trapezoid_surface(b);
  // Exact fractions of the lattice cells: 1/4 at the corners, 1/2 on the edges, 1 inside.
  EXPECT_EQ(phi[at(0, 0)], 0.25);
  EXPECT_EQ(phi[at(kNx - 1, kNy - 1)], 0.25);
  EXPECT_EQ(phi[at(10, 0)], 0.5);
  EXPECT_EQ(phi[at(0, 5)], 0.5);
  EXPECT_EQ(phi[at(10, 1)], 1.0);
  EXPECT_EQ(phi[at(10, 5)], 1.0);
  // A bottom-edge particle away from the corners: its bonds along the edge (r = l0, 2 l0 on
  // each side, w = 2 and 1/2 at re = 3 l0) have half weight, so n_i drops by (2 + 1/2).
  // Closed-form weights; rounding only.
  EXPECT_NEAR(lit.n[at(10, 0)] - b.n[at(10, 0)], 2.5, 1e-12);
  // Inside, nothing changes.
  EXPECT_NEAR(b.n[at(10, 5)], lit.n[at(10, 5)], 1e-12);
  EXPECT_NEAR(b.n[at(10, 5)], b.n0, 1e-12 * b.n0);
  // Bonds stay symmetric: w_ij = w_ji.
  for (std::size_t e = 0; e < b.bond_count(); ++e) EXPECT_EQ(b.w[e], b.w[b.mate[e]]);
}

TEST(TrapezoidSurface, UniformStrainLeavesFreeEdgesInEquilibrium) {
  // ν = 0, uniaxial strain along x: the top and bottom edges are traction free (σ·n = 0),
  // so every particle of those edges must be in equilibrium: F = 0 up to rounding.
  const double l0 = 1.0;
  const auto p = test::lattice(kNx, kNy, l0);
  Bonds b = test::lattice_bonds(p, l0, 3.0);
  apply_trapezoid_surface(b);
  const Lame l = lame_constants(1.0, 0.0, Plane::stress);
  const auto F = uniform_residual(b, l, 1.0, 0.0);
  for (int a = 4; a < kNx - 4; ++a)
    for (int r = 0; r < kNy; ++r) {
      EXPECT_NEAR(F[at(a, r)].x, 0.0, 1e-12) << a << "," << r;  // σ = 1: rounding only
      EXPECT_NEAR(F[at(a, r)].y, 0.0, 1e-12) << a << "," << r;
    }
}

TEST(TrapezoidSurface, ReducesTheFreeEdgePatchResidualAtNu03) {
  // ν = 0.3: D at an edge (Eq. 15 over a truncated neighbourhood) is not the exact trace, so
  // the literal model leaves a self-equilibrated residual at a free edge. Measured (σ = 1,
  // l0 = 1): max |F_y| 0.0507 literal, 0.0090 trapezoid. The test holds the ratio below 1/3.
  const double l0 = 1.0;
  const auto p = test::lattice(kNx, kNy, l0);
  Bonds lit = test::lattice_bonds(p, l0, 3.0);
  Bonds b = test::lattice_bonds(p, l0, 3.0);
  apply_trapezoid_surface(b);
  const Lame l = lame_constants(1.0, 0.3, Plane::stress);
  const auto Fl = uniform_residual(lit, l, 1.0, -0.3);
  const auto Ft = uniform_residual(b, l, 1.0, -0.3);
  double ml = 0.0, mt = 0.0;
  for (int r = 0; r < kNy; ++r) {
    ml = std::max(ml, std::abs(Fl[at(10, r)].y));
    mt = std::max(mt, std::abs(Ft[at(10, r)].y));
  }
  EXPECT_GT(ml, 0.04);
  EXPECT_LT(mt, ml / 3.0);
}

TEST(ConsistentTraction, SharesAreTheUniformStateForces) {
  const double l0 = 1.0;
  const auto p = test::lattice(kNx, kNy, l0);
  Bonds b = test::lattice_bonds(p, l0, 3.0);
  apply_trapezoid_surface(b);
  const std::vector<Lame> lame(b.size(), lame_constants(1.0, 0.3, Plane::stress));
  std::vector<std::size_t> edge;
  for (int r = 0; r < kNy; ++r) edge.push_back(at(kNx - 1, r));  // the right edge, n = +x
  const TractionSpread sp = consistent_traction_shares(b, lame, edge);
  ASSERT_TRUE(sp.straight);
  EXPECT_EQ(sp.n.x, 1.0);
  EXPECT_EQ(sp.s.y, 1.0);
  std::vector<double> col(edge.size(), 0.0);
  double total_n = 0.0, total_s = 0.0, mid_edge_row = 0.0;
  for (const auto& sh : sp.shares) {
    col[sh.edge] += dot(sh.wn, sp.n);
    total_n += dot(sh.wn, sp.n);
    total_s += dot(sh.ws, sp.s);
    if (sh.edge == 5 && sh.j == edge[5]) mid_edge_row = dot(sh.wn, sp.n);
  }
  // Mid-edge: the column carries exactly its tributary width l0 of a unit stress (rounding
  // only). The whole edge carries the body's width (kNy − 1) l0 under the trapezoid rule, up
  // to the free-edge patch residual of ν = 0.3 that reaches the corner columns (measured
  // +0.02 %; exact at ν = 0, see UniformTensionIsReproducedExactly). The unit shear state is
  // not traction free on the top and bottom edges, so its corner columns differ more
  // (measured −1.6 %).
  EXPECT_NEAR(col[5], l0, 1e-12);
  EXPECT_NEAR(total_n, (kNy - 1) * l0, 1e-3 * (kNy - 1) * l0);
  EXPECT_NEAR(total_s, (kNy - 1) * l0, 0.03 * (kNy - 1) * l0);
  // The edge row carries most, not all, of the load: 86.4 % at re = 3 l0, ν = 0.3 (measured
  // lattice sum, docs/solid.md); a band, since the value is the lattice's, not a target.
  EXPECT_GT(mid_edge_row, 0.8 * l0);
  EXPECT_LT(mid_edge_row, 0.9 * l0);
}

TEST(ConsistentTraction, UniformTensionIsReproducedExactly) {
  // Patch test of the loaded edges: a 10 x 5 block at l0 = 0.5 (21 x 11 particles), ν = 0,
  // σ_xx = 100 on both x-edges with distribution: consistent and surface: trapezoid, the
  // centre fixed and one more point fixed in y. The exact solution is the uniform strain
  // u = (σ/E)(x − 5), v = 0. Literal edge loading misses it near the loaded edges.
  const std::string yaml = R"(name: patch
spacing: 0.5
domain: {min: [-1, -1], max: [11, 6]}
time: {end: 1.0, dt: 1.0}
materials:
  m: {type: elastic, density: 1.0, young: 1.0e4, poisson: 0.0}
regions:
  - {name: block, kind: solid, material: m, shape: rectangle, min: [0, 0], max: [10, 5]}
physics:
  - solid:
      surface: trapezoid
      boundaries:
        - {type: fixed, at: [5, 2.5]}
        - {type: fixed, components: y, at: [10, 2.5]}
        - {type: traction, box: {min: [0, 0], max: [0, 5]}, value: [-100, 0], distribution: DIST}
        - {type: traction, box: {min: [10, 0], max: [10, 5]}, value: [100, 0], distribution: DIST}
)";
  const auto dir = std::filesystem::temp_directory_path() / "mpsfsi_surface_test";
  std::filesystem::create_directories(dir);
  auto run = [&](const std::string& dist) {
    std::string text = yaml;
    for (std::size_t pos; (pos = text.find("DIST")) != std::string::npos;) text.replace(pos, 4, dist);
    const auto file = dir / ("patch_" + dist + ".yaml");
    std::ofstream(file) << text;
    auto r = test::run_case(file.string());
    const auto& bd = r->solid().model().bonds();
    const auto u = r->solid().model().displacement();
    double err = 0.0;
    for (std::size_t k = 0; k < bd.size(); ++k) {
      const Vec2 ex{1e-2 * (bd.x0[k].x - 5.0), 0.0};
      err = std::max(err, norm(u[k] - ex));
    }
    return err / 0.05;  // relative to the end displacement σ/E · 5 = 0.05
  };
  const double consistent = run("consistent"), edge = run("edge");
  EXPECT_LT(consistent, 1e-9);  // exact up to the solver's rounding
  EXPECT_GT(edge, 1e-3);        // edge loading: measured 1.6e-2 (the effect the option removes)
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mpsfsi
