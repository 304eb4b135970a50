// Cantilever (§4.2) built programmatically: factorise once, solve many loads; the two
// direct solvers agree; the stress recovery of Eq. (19) is checked in cases_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "solid/analytic.hpp"
#include "solid/loads.hpp"
#include "solid/solid_model.hpp"
#include "solid_test_util.hpp"

namespace mpsfsi {
namespace {

struct Cantilever {
  std::vector<Vec2> p;
  std::unique_ptr<SolidModel> model;
  std::vector<std::size_t> edge_k;
  std::vector<Vec2> edge_f;
  std::size_t tip = 0;
};

// L = 4, h = 1, spacing h/m, E = 1e7, ν = 0.3, plane stress, clamped (u = 0) at x = 0,
// parabolic shear of resultant 1000 at x = 4.
Cantilever make_cantilever(int m) {
  Cantilever c;
  const double l0 = 1.0 / m;
  const TimoshenkoBeam beam{1000.0, 4.0, 1.0, 1e7, 0.3, Plane::stress};
  c.p = test::lattice(4 * m + 1, m + 1, l0, Vec2{0.0, -0.5});
  Bonds b = test::lattice_bonds(c.p, l0, 3.0);
  const std::size_t n = c.p.size();
  c.model = std::make_unique<SolidModel>(std::move(b), std::vector<Lame>(n, lame_constants(1e7, 0.3, Plane::stress)),
                                         std::vector<double>(n, 1.0), std::vector<ViscoPlastic>(n),
                                         Plane::stress, std::vector<double>(n, 0.3));
  std::vector<Vec2> edge;
  for (std::size_t k = 0; k < n; ++k) {
    if (std::abs(c.p[k].x) < 1e-9) { c.model->fix(k, 0, 0.0); c.model->fix(k, 1, 0.0); }
    if (std::abs(c.p[k].x - 4.0) < 1e-9) { edge.push_back(c.p[k]); c.edge_k.push_back(k); }
    if (std::abs(c.p[k].x - 4.0) < 1e-9 && std::abs(c.p[k].y) < 1e-9) c.tip = k;
  }
  c.edge_f = edge_forces(edge, [&](const Vec2& x) { return Vec2{0.0, beam.tau_xy(x.y)}; }, l0, Vec2{0.0, 1000.0});
  return c;
}

TEST(Cantilever, EdgeForcesHaveTheExactResultant) {
  Cantilever c = make_cantilever(4);
  Vec2 s{};
  for (const auto& f : c.edge_f) s += f;
  EXPECT_NEAR(s.y, 1000.0, 1e-9);  // scaled to the resultant; rounding only
  EXPECT_NEAR(s.x, 0.0, 1e-12);
}

TEST(Cantilever, FactoriseOnceSolveManyIsLinearInTheLoad) {
  Cantilever c = make_cantilever(8);
  c.model->prepare_static();
  for (std::size_t q = 0; q < c.edge_k.size(); ++q) c.model->add_point_force(c.edge_k[q], c.edge_f[q]);
  c.model->solve_static();
  const double v1 = c.model->displacement()[c.tip].y;
  for (std::size_t q = 0; q < c.edge_k.size(); ++q) c.model->add_point_force(c.edge_k[q], 2.0 * c.edge_f[q]);
  c.model->solve_static();  // back-substitution only: the factor is reused
  const double v3 = c.model->displacement()[c.tip].y;
  EXPECT_GT(v1, 0.0);
  EXPECT_NEAR(v3, 3.0 * v1, 1e-10 * std::abs(v1));  // linear system: exactly 3x up to rounding
}

TEST(Cantilever, CholmodAndUmfpackAgree) {
  Cantilever a = make_cantilever(8), b = make_cantilever(8);
  for (auto* c : {&a, &b})
    for (std::size_t q = 0; q < c->edge_k.size(); ++q) c->model->add_point_force(c->edge_k[q], c->edge_f[q]);
  a.model->prepare_static(LinearSolver::cholmod);
  b.model->prepare_static(LinearSolver::umfpack);
  EXPECT_EQ(a.model->solver().used(), LinearSolver::cholmod);
  EXPECT_EQ(b.model->solver().used(), LinearSolver::umfpack);
  a.model->solve_static();
  b.model->solve_static();
  for (std::size_t k = 0; k < a.p.size(); ++k) {
    // Two direct solvers on a well-conditioned system: agreement to ~1e-9 relative.
    EXPECT_NEAR(a.model->displacement()[k].x, b.model->displacement()[k].x, 1e-9 * 0.03);
    EXPECT_NEAR(a.model->displacement()[k].y, b.model->displacement()[k].y, 1e-9 * 0.03);
  }
}

TEST(Cantilever, FreeBodyIsReportedSingular) {
  const auto p = test::lattice(9, 3, 0.5);
  Bonds b = test::lattice_bonds(p, 0.5, 3.0);
  const std::size_t n = p.size();
  SolidModel m(std::move(b), std::vector<Lame>(n, lame_constants(1.0, 0.3, Plane::stress)), std::vector<double>(n, 1.0),
               std::vector<ViscoPlastic>(n), Plane::stress, std::vector<double>(n, 0.3));
  m.fix(0, 0, 0.0);
  m.fix(0, 1, 0.0);  // one particle: the rigid rotation is still free
  EXPECT_THROW(m.prepare_static(), std::runtime_error);
}

}  // namespace
}  // namespace mpsfsi
