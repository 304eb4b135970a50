// Unit tests of the ghost-particle surfaces (solid/ghost_surface.hpp): patch tests
// (a uniform stress or strain is reproduced exactly, since the ghost extension is exact
// for fields quadratic across a side), the split of the load by data, and the
// geometry errors a user can cause.
#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "solid/analytic.hpp"
#include "solid/ghost_surface.hpp"
#include "solid/solid_model.hpp"
#include "solid_test_util.hpp"

namespace mpsfsi {
namespace {

constexpr int kNx = 9, kNy = 7;
constexpr double kL0 = 0.5, kE = 1e7;

std::size_t at(int a, int b) { return static_cast<std::size_t>(b * kNx + a); }

struct Block {
  std::unique_ptr<SolidModel> model;
  std::unique_ptr<GhostSurface> ghost;
};

// A kNx x kNy lattice block (origin 0), one material, re = 3 l0.
Block block(double nu, Plane plane) {
  Block b;
  const auto p = test::lattice(kNx, kNy, kL0);
  Bonds bonds = test::lattice_bonds(p, kL0, 3.0);
  const std::size_t n = bonds.size();
  b.model = std::make_unique<SolidModel>(std::move(bonds), std::vector<Lame>(n, lame_constants(kE, nu, plane)),
                                         std::vector<double>(n, 1.0), std::vector<ViscoPlastic>(n), plane,
                                         std::vector<double>(n, nu));
  b.ghost = std::make_unique<GhostSurface>(b.model->bonds(), b.model->lame());
  return b;
}

// Solves with the ghost matrix and load of `sides`; returns the largest |u - exact|.
double solve_error(Block& b, const GhostSides& sides, const std::function<Vec2(const Vec2&)>& exact) {
  GhostSurface::System sys = b.ghost->assemble(sides);
  b.model->set_matrix(std::move(sys.A));
  b.model->clear_force();
  for (std::size_t d = 0; d < sys.load.size(); ++d) b.model->force()[d] += sys.load[d];
  b.model->prepare_static(LinearSolver::umfpack);
  b.model->solve_static();
  double err = 0.0;
  for (std::size_t k = 0; k < b.model->size(); ++k) {
    const Vec2 d = b.model->displacement()[k] - exact(b.model->bonds().x0[k]);
    err = std::max({err, std::abs(d.x), std::abs(d.y)});
  }
  return err;
}

// Tractions t = σ·n of the uniform stress (sxx, syy, sxy) on the four sides.
GhostSides uniform_stress(double sxx, double syy, double sxy) {
  GhostSides s;
  s[0].traction = [=](const Vec2&) { return Vec2{-sxx, -sxy}; };  // left, n = (-1, 0)
  s[1].traction = [=](const Vec2&) { return Vec2{sxx, sxy}; };    // right
  s[2].traction = [=](const Vec2&) { return Vec2{-sxy, -syy}; };  // bottom, n = (0, -1)
  s[3].traction = [=](const Vec2&) { return Vec2{sxy, syy}; };    // top
  return s;
}

TEST(GhostSurface, UniformTensionIsExactInPlaneStressAndStrain) {
  // σxx = σ on the left and right sides, top and bottom free: u = (σ/E' x, −ν' σ/E' y)
  // about the centre. Plane stress E' = E, ν' = ν; plane strain E' = E/(1−ν²), ν' = ν/(1−ν).
  // The literal model misses this by 8 % of σL/E at the free sides (docs/solid.md); the
  // ghosts reproduce it to rounding (1e-9 of the largest displacement).
  const double nu = 0.3, sigma = 1000.0;
  for (Plane plane : {Plane::stress, Plane::strain}) {
    Block b = block(nu, plane);
    const double ep = plane == Plane::stress ? kE : kE / (1 - nu * nu);
    const double nup = plane == Plane::stress ? nu : nu / (1 - nu);
    const Vec2 c{4 * kL0, 3 * kL0};
    const auto exact = [&](const Vec2& x) { return Vec2{sigma / ep * (x.x - c.x), -nup * sigma / ep * (x.y - c.y)}; };
    // The centre fixed, and u_y of the right-middle particle (rigid rotation).
    b.model->fix(at(4, 3), 0, 0.0);
    b.model->fix(at(4, 3), 1, 0.0);
    b.model->fix(at(8, 3), 1, 0.0);
    GhostSides s = uniform_stress(sigma, 0.0, 0.0);
    s[2].traction = s[3].traction = nullptr;  // free
    const double umax = sigma / ep * 4 * kL0;
    EXPECT_LT(solve_error(b, s, exact), 1e-9 * umax) << (plane == Plane::stress ? "plane stress" : "plane strain");
  }
}

TEST(GhostSurface, UniformShearIsExactIncludingTheCorners) {
  // τ on all four sides: a uniform shear strain γ = τ/μ, u = γ/2 (y − yc, x − xc). The
  // corner ghosts (point reflections with the corner's strain) carry it too.
  const double nu = 0.25, tau = 500.0;
  Block b = block(nu, Plane::stress);
  const double g = tau / (kE / (2 * (1 + nu)));
  const Vec2 c{4 * kL0, 3 * kL0};
  const auto exact = [&](const Vec2& x) { return Vec2{0.5 * g * (x.y - c.y), 0.5 * g * (x.x - c.x)}; };
  b.model->fix(at(4, 3), 0, 0.0);
  b.model->fix(at(4, 3), 1, 0.0);
  b.model->fix(at(8, 3), 1, exact(b.model->bonds().x0[at(8, 3)]).y);
  EXPECT_LT(solve_error(b, uniform_stress(0.0, 0.0, tau), exact), 1e-9 * g * 4 * kL0);
}

TEST(GhostSurface, DirichletSideReproducesALinearField) {
  // ν = 0 and σxx = σ pulling the right side; the left side fixed at u = 0 (ghosts: the
  // cubic through the side and three particles behind it): u = (σ x/E, 0) exactly.
  const double sigma = 2000.0;
  const auto exact = [&](const Vec2& x) { return Vec2{sigma / kE * x.x, 0.0}; };
  Block b = block(0.0, Plane::stress);
  for (int j = 0; j < kNy; ++j) {
    b.model->fix(at(0, j), 0, 0.0);
    b.model->fix(at(0, j), 1, 0.0);
  }
  GhostSides s;
  s[0].kind = GhostSideCondition::Kind::dirichlet;
  s[1].traction = [=](const Vec2&) { return Vec2{sigma, 0.0}; };
  EXPECT_LT(solve_error(b, s, exact), 1e-9 * sigma / kE * 8 * kL0);
}

TEST(GhostSurface, CubicStressFieldIsReproducedExactly) {
  // The Airy stress function x²y² − (x⁴ + y⁴)/6 (biharmonic) gives σxx = 2(x² − y²),
  // σyy = −σxx, τxy = −4xy and, in plane stress, the cubic displacement
  // u = (1+ν)/E (2x³/3 − 2xy², 2y³/3 − 2x²y) (about the block's centre). With these
  // tractions on all four sides, quadratic and linear along each, the ghosts (cubic
  // across the sides and corners) and the interior stencil are exact: the solution is
  // the field to rounding. Without the third-derivative terms the error is 4 % of the
  // largest displacement at this size (prototype, docs/solid.md).
  const double nu = 0.3, s0 = 1e4;
  Block b = block(nu, Plane::stress);
  const Vec2 c{4 * kL0, 3 * kL0};
  const auto exact = [&](const Vec2& p) {
    const double x = p.x - c.x, y = p.y - c.y, f = s0 * (1 + nu) / kE;
    return Vec2{f * (2 * x * x * x / 3 - 2 * x * y * y), f * (2 * y * y * y / 3 - 2 * x * x * y)};
  };
  const auto stress = [&](const Vec2& p) {  // (σxx, σyy, τxy)
    const double x = p.x - c.x, y = p.y - c.y;
    return std::array<double, 3>{s0 * 2 * (x * x - y * y), -s0 * 2 * (x * x - y * y), -s0 * 4 * x * y};
  };
  GhostSides s;
  s[0].traction = [&](const Vec2& p) { const auto t = stress(p); return Vec2{-t[0], -t[2]}; };
  s[1].traction = [&](const Vec2& p) { const auto t = stress(p); return Vec2{t[0], t[2]}; };
  s[2].traction = [&](const Vec2& p) { const auto t = stress(p); return Vec2{-t[2], -t[1]}; };
  s[3].traction = [&](const Vec2& p) { const auto t = stress(p); return Vec2{t[2], t[1]}; };
  b.model->fix(at(4, 3), 0, 0.0);
  b.model->fix(at(4, 3), 1, 0.0);
  b.model->fix(at(8, 3), 1, exact(b.model->bonds().x0[at(8, 3)]).y);
  const double umax = std::abs(exact(Vec2{0.0, 0.0}).x);
  EXPECT_LT(solve_error(b, s, exact), 1e-9 * umax);
}

TEST(GhostSurface, TimoshenkoCantileverIsReproducedExactly) {
  // The paper's cantilever at its coarsest (17 x 5 = 85 particles, L = 4, h = 1): Eq. (31)
  // on the column x = 0 (a Dirichlet side), the parabolic end shear, free top and bottom.
  // The Timoshenko field is a cubic, so the tip deflection is exact to rounding (the
  // literal model: 41.8 % short; surface: trapezoid 23.5 %).
  const double L = 4.0, h = 1.0, l0 = 0.25, nu = 0.3, P = 1000.0;
  const auto p = test::lattice(17, 5, l0, Vec2{0.0, -0.5});
  Bonds bonds = test::lattice_bonds(p, l0, 3.0);
  const std::size_t n = bonds.size();
  SolidModel model(std::move(bonds), std::vector<Lame>(n, lame_constants(kE, nu, Plane::stress)),
                   std::vector<double>(n, 1.0), std::vector<ViscoPlastic>(n), Plane::stress,
                   std::vector<double>(n, nu));
  const TimoshenkoBeam beam{P, L, h, kE, nu, Plane::stress};
  std::size_t tip = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 x = model.bonds().x0[k];
    if (x.x < 1e-9) {
      const Vec2 g = beam.displacement(0.0, x.y);
      model.fix(k, 0, g.x);
      model.fix(k, 1, g.y);
    }
    if (std::abs(x.x - L) < 1e-9 && std::abs(x.y) < 1e-9) tip = k;
  }
  GhostSurface gs(model.bonds(), model.lame());
  GhostSides s;
  s[0].kind = GhostSideCondition::Kind::dirichlet;
  s[1].traction = [&](const Vec2& x) { return Vec2{0.0, beam.tau_xy(x.y)}; };
  GhostSurface::System sys = gs.assemble(s);
  model.set_matrix(std::move(sys.A));
  for (std::size_t d = 0; d < sys.load.size(); ++d) model.force()[d] += sys.load[d];
  model.prepare_static(LinearSolver::umfpack);
  model.solve_static();
  EXPECT_NEAR(model.displacement()[tip].y / beam.tip_deflection(), 1.0, 1e-9);
  double err = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 x = model.bonds().x0[k], e = beam.displacement(x.x, x.y);
    err = std::max(err, norm(model.displacement()[k] - e));
  }
  EXPECT_LT(err, 1e-9 * beam.tip_deflection());
}

TEST(GhostSurface, InteriorRowsAreThoseOfTheLiteralOperator) {
  // A row whose stencil (two bond hops, 4 spacings at re = 3 l0) reaches no ghost is the
  // interior operator of Eq. (17), which the ghost assembly stamps from its first such
  // row: on a 13 x 11 block (15 such particles) those rows equal the literal model's,
  // whose particles there all have full neighbourhoods (n_i = n0), to rounding.
  const int nx = 13, ny = 11;
  const auto p = test::lattice(nx, ny, kL0);
  Bonds bonds = test::lattice_bonds(p, kL0, 3.0);
  const std::vector<Lame> lame(bonds.size(), lame_constants(kE, 0.3, Plane::stress));
  const SparseMatrixD lit = assemble_spring_matrix(bonds, lame, {});
  GhostSurface gs(bonds, lame);
  GhostSides free_sides;
  const SparseMatrixD g = gs.assemble(free_sides).A;
  const Eigen::SparseMatrix<double, Eigen::RowMajor, int> gr = g, lr = lit;
  const double scale = lr.coeffs().cwiseAbs().maxCoeff();
  int rows = 0;
  for (int b = 4; b + 4 < ny; ++b)
    for (int a = 4; a + 4 < nx; ++a)
      for (int c = 0; c < 2; ++c) {
        const int r = 2 * (b * nx + a) + c;
        EXPECT_EQ(gr.row(r).nonZeros(), lr.row(r).nonZeros()) << "row " << r;
        EXPECT_LT((gr.row(r) - lr.row(r)).norm(), 1e-12 * scale) << "row " << r;
        ++rows;
      }
  EXPECT_EQ(rows, 2 * 5 * 3);
}

TEST(GhostSurface, RowsDoNotDependOnTheNumberOfThreads) {
  // The rows are assembled a block of particles per thread (from 1024 particles on) and
  // the blocks appended, and D and R are computed on the team once the ghosts are built:
  // on a 65 x 17 block with a traction side, one thread and two give the same A, load
  // and D and R operators, bit for bit.
  const auto p = test::lattice(65, 17, kL0);
  Bonds bonds = test::lattice_bonds(p, kL0, 3.0);
  const std::vector<Lame> lame(bonds.size(), lame_constants(kE, 0.3, Plane::stress));
  GhostSurface gs(bonds, lame);
  GhostSides sides;
  sides[0].kind = GhostSideCondition::Kind::dirichlet;
  sides[1].traction = [](const Vec2& x) { return Vec2{10.0 * x.y, 3.0}; };
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const GhostSurface::System one = gs.assemble(sides);
  omp_set_num_threads(2);
  const GhostSurface::System two = gs.assemble(sides);
  omp_set_num_threads(threads);
  ASSERT_EQ(one.A.nonZeros(), two.A.nonZeros());
  EXPECT_EQ((one.A - two.A).norm(), 0.0);
  EXPECT_EQ(one.load, two.load);
  EXPECT_GT(one.A.nonZeros(), 0);
  ASSERT_EQ(one.D.nonZeros(), two.D.nonZeros());
  ASSERT_EQ(one.R.nonZeros(), two.R.nonZeros());
  EXPECT_EQ((one.D - two.D).norm(), 0.0);
  EXPECT_EQ((one.R - two.R).norm(), 0.0);
  EXPECT_EQ(one.dr_offset, two.dr_offset);
  EXPECT_GT(one.D.nonZeros(), 0);
}

TEST(GhostSurface, MatrixDependsOnKindsAndLoadIsLinearInTheData) {
  // A u = f + c: A from the kinds of the sides alone, c linear in the tractions (so
  // SolidPhysics can keep one load per traction boundary).
  Block b = block(0.3, Plane::stress);
  GhostSides t1, t2, both;
  t1[1].traction = [](const Vec2& x) { return Vec2{100.0 * x.y, 0.0}; };
  t2[3].traction = [](const Vec2& x) { return Vec2{-30.0, 40.0 * x.x}; };
  both[1].traction = t1[1].traction;
  both[3].traction = t2[3].traction;
  const auto s1 = b.ghost->assemble(t1), s2 = b.ghost->assemble(t2), s12 = b.ghost->assemble(both);
  EXPECT_EQ((s1.A - s12.A).norm(), 0.0);
  double big = 0.0, diff = 0.0;
  for (std::size_t d = 0; d < s12.load.size(); ++d) {
    big = std::max(big, std::abs(s12.load[d]));
    diff = std::max(diff, std::abs(s12.load[d] - s1.load[d] - s2.load[d]));
  }
  EXPECT_GT(big, 0.0);
  EXPECT_LT(diff, 1e-12 * big);
  // The load-only assembly gives the same load and D/R offsets, and no matrices.
  const auto l1 = b.ghost->assemble(t1, false);
  EXPECT_EQ(l1.load, s1.load);
  EXPECT_EQ(l1.dr_offset, s1.dr_offset);
  EXPECT_EQ(l1.A.nonZeros(), 0);
  // The matrix is not symmetric (the ghosts couple surface rows one way only).
  const SparseMatrixD At = s1.A.transpose();
  EXPECT_GT((s1.A - At).norm(), 1e-6 * s1.A.norm());
}

TEST(GhostSurface, SidesOfTheRectangle) {
  Block b = block(0.3, Plane::stress);
  EXPECT_EQ(b.ghost->columns(), 9u);
  EXPECT_EQ(b.ghost->rows(), 7u);
  std::vector<std::size_t> right, half;
  for (int j = 0; j < kNy; ++j) right.push_back(at(8, j));
  for (int j = 0; j < 3; ++j) half.push_back(at(8, j));
  EXPECT_TRUE(b.ghost->covers_side(GhostSide::right, right));
  EXPECT_FALSE(b.ghost->covers_side(GhostSide::right, half));
  EXPECT_EQ(b.ghost->common_side(half), static_cast<int>(GhostSide::right));
  const std::vector<std::size_t> mixed{at(8, 3), at(4, 3)};
  EXPECT_EQ(b.ghost->common_side(mixed), -1);
  EXPECT_EQ(b.ghost->side_of(at(4, 3)), -1);
  EXPECT_EQ(b.ghost->side_of(at(4, 6)), static_cast<int>(GhostSide::top));
  const auto top = b.ghost->side_particles(GhostSide::top);  // in order along the side
  ASSERT_EQ(top.size(), static_cast<std::size_t>(kNx));
  for (int a = 0; a < kNx; ++a) EXPECT_EQ(top[static_cast<std::size_t>(a)], at(a, kNy - 1));
}

std::string error_of(const std::vector<Vec2>& p, const std::vector<Lame>& lame) {
  Bonds bonds = test::lattice_bonds(p, kL0, 3.0);
  try {
    GhostSurface g(bonds, lame);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(GhostSurface, RejectsWhatItCannotExtend) {
  const Lame l = lame_constants(kE, 0.3, Plane::stress);
  // An L-shaped body: not one rectangle.
  auto p = test::lattice(kNx, kNy, kL0);
  p.erase(p.begin() + static_cast<long>(at(8, 6)));
  EXPECT_NE(error_of(p, std::vector<Lame>(p.size(), l)).find("rectangle"), std::string::npos);
  // Two materials.
  p = test::lattice(kNx, kNy, kL0);
  std::vector<Lame> two(p.size(), l);
  two[5] = lame_constants(2 * kE, 0.3, Plane::stress);
  EXPECT_NE(error_of(p, two).find("one material"), std::string::npos);
  // Too thin for the ghosts' stencils at re = 3 l0 (4 rows; 5 are needed).
  p = test::lattice(kNx, 4, kL0);
  EXPECT_NE(error_of(p, std::vector<Lame>(p.size(), l)).find("at least 5"), std::string::npos);
}

}  // namespace
}  // namespace mpsfsi
