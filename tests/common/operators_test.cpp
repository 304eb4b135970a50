#include "common/operators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "common/kernel.hpp"
#include "common/neighbour_search.hpp"

namespace mpsfsi {
namespace {

// A 25 x 25 square lattice of spacing l0 = 0.1 m around the origin. A particle
// is "interior" if its full neighbourhood (radius re) lies inside the lattice;
// there the MPS operators are exact for the fields below, up to round-off of
// sums of O(50) terms of size O(1/l0): tolerance 1e-9 (relative to O(1)
// results; observed ~1e-13).
class LatticeOperators : public ::testing::TestWithParam<double> {
 protected:
  void SetUp() override {
    re_ = GetParam() * l0_;
    for (int b = -12; b <= 12; ++b)
      for (int a = -12; a <= 12; ++a) pos_.push_back({a * l0_, b * l0_});
    ns_.add_radius(re_);
    ns_.rebuild(pos_);
    n_.resize(pos_.size());
    number_density(ns_.list(0), n_);
  }
  bool interior(std::size_t i) const {
    const double m = 12 * l0_ - re_ - 1e-9;
    return std::abs(pos_[i].x) <= m && std::abs(pos_[i].y) <= m;
  }
  // A particle on the left edge, mid-height: the free boundary.
  std::size_t edge() const { return 12 * 25 + 0; }
  const NeighbourList& list() const { return ns_.list(0); }
  Normalisation norm() const { return Normalisation::number_density(n_); }

  const double l0_ = 0.1;
  double re_ = 0.0;
  std::vector<Vec2> pos_;
  NeighbourSearch ns_;
  std::vector<double> n_;
  static constexpr double kTol = 1e-9;
};

TEST_P(LatticeOperators, NumberDensityIsN0Inside) {
  const double n0 = square_lattice_constants(l0_, re_).n0;
  for (std::size_t i = 0; i < pos_.size(); ++i)
    if (interior(i)) { EXPECT_NEAR(n_[i], n0, kTol * n0); }
  EXPECT_LT(n_[edge()], 0.75 * n0);  // a free boundary has fewer neighbours
}

TEST_P(LatticeOperators, GradientOfLinearFieldEq11AndEq12) {
  std::vector<double> f(pos_.size());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = 2.0 * pos_[i].x - 3.0 * pos_[i].y + 0.7;
  std::vector<Vec2> g(f.size()), gs(f.size());
  gradient(list(), pos_, f, norm(), g);
  gradient_sph(list(), pos_, f, norm(), gs);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!interior(i)) continue;
    EXPECT_NEAR(g[i].x, 2.0, kTol);
    EXPECT_NEAR(g[i].y, -3.0, kTol);
    EXPECT_NEAR(gs[i].x, 2.0, kTol);
    EXPECT_NEAR(gs[i].y, -3.0, kTol);
  }
  // Near the free boundary the operator is not exact: report, do not hide.
  const double dev = std::hypot(g[edge()].x - 2.0, g[edge()].y + 3.0);
  std::cout << "[ report ] re = " << GetParam() << " l0: gradient error at a free edge = " << dev
            << " (of |grad f| = 3.6)\n";
  RecordProperty("edge_gradient_error", std::to_string(dev));
  EXPECT_GT(dev, 1e-3);  // a deviation exists there (one-sided neighbourhood)
}

TEST_P(LatticeOperators, DivergenceOfLinearFieldEq9) {
  std::vector<Vec2> u(pos_.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    u[i] = {1.5 * pos_[i].x + 0.4 * pos_[i].y, -0.2 * pos_[i].x + 0.5 * pos_[i].y};
  std::vector<double> d(u.size());
  divergence(list(), pos_, u, norm(), d);
  for (std::size_t i = 0; i < u.size(); ++i)
    if (interior(i)) { EXPECT_NEAR(d[i], 2.0, kTol); }  // 1.5 + 0.5
  std::cout << "[ report ] re = " << GetParam() << " l0: divergence error at a free edge = "
            << std::abs(d[edge()] - 2.0) << " (of 2)\n";
}

TEST_P(LatticeOperators, RotationOfRigidRotationIsTwoOmegaEq10AndEq13) {
  const double omega = 0.8;
  std::vector<Vec2> u(pos_.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = {-omega * pos_[i].y, omega * pos_[i].x};
  std::vector<double> r(u.size()), rs(u.size()), d(u.size());
  rotation(list(), pos_, u, norm(), r);
  rotation_sph(list(), pos_, u, norm(), rs);
  divergence(list(), pos_, u, norm(), d);
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (!interior(i)) continue;
    EXPECT_NEAR(r[i], 2.0 * omega, kTol);
    EXPECT_NEAR(rs[i], 2.0 * omega, kTol);
    EXPECT_NEAR(d[i], 0.0, kTol);  // a rigid rotation has no divergence
  }
  std::cout << "[ report ] re = " << GetParam() << " l0: rotation error at a free edge = "
            << std::abs(r[edge()] - 2.0 * omega) << " (of " << 2.0 * omega << ")\n";
}

TEST_P(LatticeOperators, LaplacianOfQuadraticFieldEq8AndLambdaForm) {
  const auto c = square_lattice_constants(l0_, re_);
  std::vector<double> f(pos_.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    f[i] = pos_[i].x * pos_[i].x + 3.0 * pos_[i].y * pos_[i].y + pos_[i].x * pos_[i].y + 1.0;
  std::vector<double> l8(f.size()), ll(f.size());
  laplacian(list(), f, norm(), l8);
  laplacian_lambda(list(), f, c.n0, c.lambda0, ll);
  // Relative tolerance: the sums are of terms O(f/l0^2) = O(100).
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!interior(i)) continue;
    EXPECT_NEAR(l8[i], 8.0, 100 * kTol);  // 2 + 6; the xy term cancels by symmetry
    EXPECT_NEAR(ll[i], 8.0, 100 * kTol);
  }
  std::vector<Vec2> v(f.size()), lv(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) v[i] = {f[i], -f[i]};
  laplacian_lambda(list(), std::span<const Vec2>(v), c.n0, c.lambda0, std::span<Vec2>(lv));
  for (std::size_t i = 0; i < f.size(); ++i)
    if (interior(i)) { EXPECT_NEAR(lv[i].y, -8.0, 100 * kTol); }
  std::cout << "[ report ] re = " << GetParam() << " l0: Laplacian (Eq. 8) error at a free edge = "
            << std::abs(l8[edge()] - 8.0) << " (of 8)\n";
}

TEST_P(LatticeOperators, ReferenceNormalisationEqualsN0Inside) {
  // Eq. (14) normalises by n0: identical to n_i inside, smaller at edges.
  const double n0 = square_lattice_constants(l0_, re_).n0;
  std::vector<double> f(pos_.size());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = pos_[i].x * pos_[i].x;
  std::vector<double> a(f.size()), b(f.size());
  laplacian(list(), f, norm(), a);
  laplacian(list(), f, Normalisation::reference(n0), b);
  for (std::size_t i = 0; i < f.size(); ++i)
    if (interior(i)) { EXPECT_NEAR(a[i], b[i], 100 * kTol); }
  EXPECT_LT(std::abs(b[edge()]), std::abs(a[edge()]));  // missing neighbours count as absent
}

INSTANTIATE_TEST_SUITE_P(Radii, LatticeOperators, ::testing::Values(2.1, 3.0, 4.0));

}  // namespace
}  // namespace mpsfsi
