// Unit tests of the choice of fill-reducing ordering (solid/fill_ordering.hpp): a known
// answer (a chain swept in order has no fill), the choice on a slender and on a compact
// body, and the same solution with either ordering.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "solid/fill_ordering.hpp"
#include "solid/spring_system.hpp"
#include "solid_test_util.hpp"

namespace mpsfsi {
namespace {

SparseMatrixD literal_matrix(const Bonds& b, double E = 1e7, double nu = 0.3) {
  return assemble_spring_matrix(b, std::vector<Lame>(b.size(), lame_constants(E, nu, Plane::stress)), {});
}

// P A with P swapping the rows of each particle's two dofs (2k <-> 2k + 1): the same
// solutions for P b, but on the diagonal the x-y couplings of the particles' own blocks,
// zero or nearly so in the lattice's interior. An LU without row interchanges cannot
// take it (solid/envelope_lu.hpp), so the band LU with partial pivoting does.
SparseMatrixD rows_swapped_in_pairs(const SparseMatrixD& A) {
  std::vector<int> p(static_cast<std::size_t>(A.rows()));
  for (std::size_t d = 0; d < p.size(); ++d) p[d] = static_cast<int>(d ^ 1U);
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(Eigen::Map<Eigen::VectorXi>(p.data(), A.rows()));
  SparseMatrixD B = P * A;
  B.makeCompressed();
  return B;
}

TEST(FillOrdering, SweepOfAShuffledChainHasNoFill) {
  // n particles on a line, numbered at random, each coupled to its two neighbours (2x2
  // blocks): the sweep along the line is the chain's order, whose Cholesky has no fill,
  // so its flop count on the particle graph is CHOLMOD's Σ_k c_k², c_k = 2 (diagonal and
  // the next particle) for all but the last column (1): 4 (n − 1) + 1.
  const int n = 40;
  std::vector<int> slot(n);  // particle -> place on the line
  std::iota(slot.begin(), slot.end(), 0);
  std::shuffle(slot.begin(), slot.end(), std::mt19937(7));
  std::vector<int> at(n);
  for (int k = 0; k < n; ++k) at[static_cast<std::size_t>(slot[static_cast<std::size_t>(k)])] = k;
  std::vector<Eigen::Triplet<double, int>> t;
  std::vector<Vec2> x(n);
  for (int k = 0; k < n; ++k) {
    x[static_cast<std::size_t>(k)] = {1.0 * slot[static_cast<std::size_t>(k)], 0.0};
    for (int m : {slot[static_cast<std::size_t>(k)] - 1, slot[static_cast<std::size_t>(k)], slot[static_cast<std::size_t>(k)] + 1}) {
      if (m < 0 || m >= n) continue;
      const int j = at[static_cast<std::size_t>(m)];
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) t.emplace_back(2 * k + a, 2 * j + b, j == k && a == b ? 4.0 : -1.0);
    }
  }
  SparseMatrixD A(2 * n, 2 * n);
  A.setFromTriplets(t.begin(), t.end());
  std::vector<int> group(2 * n);
  for (int d = 0; d < 2 * n; ++d) group[static_cast<std::size_t>(d)] = d / 2;
  const FillOrdering f = choose_fill_ordering(A, group, x);
  EXPECT_DOUBLE_EQ(f.sweep_flops, 4.0 * (n - 1) + 1.0);
  // Minimum degree eliminates the chain from its ends, with no fill either: the same count,
  // so the sweep (taken only when strictly cheaper) is not taken and the solver orders.
  EXPECT_DOUBLE_EQ(f.amd_flops, 4.0 * (n - 1) + 1.0);
  EXPECT_FALSE(f.sweep);
  EXPECT_TRUE(f.perm.empty());
}

TEST(FillOrdering, SlenderBeamTakesTheSweepCompactPlateDoesNot) {
  // A 97 x 9 strip (a beam) and a 31 x 31 plate, re = 3 l0: the band of the sweep is a
  // cross-section wide, cheap for the beam and dear for the plate.
  for (const auto& [nx, ny, sweep] : {std::tuple{97, 9, true}, std::tuple{31, 31, false}}) {
    const auto p = test::lattice(nx, ny, 0.1);
    const Bonds b = test::lattice_bonds(p, 0.1, 3.0);
    const SparseMatrixD A = literal_matrix(b);
    std::vector<int> group(A.cols());
    for (int d = 0; d < A.cols(); ++d) group[static_cast<std::size_t>(d)] = d / 2;
    const FillOrdering f = choose_fill_ordering(A, group, p);
    EXPECT_EQ(f.sweep, sweep) << nx << " x " << ny << ": sweep " << f.sweep_flops << " amd " << f.amd_flops;
    if (sweep) {
      EXPECT_LT(f.sweep_flops, 0.8 * f.amd_flops);
      ASSERT_EQ(f.perm.size(), static_cast<std::size_t>(A.cols()));
      std::vector<int> sorted = f.perm;
      std::sort(sorted.begin(), sorted.end());
      for (int d = 0; d < A.cols(); ++d) EXPECT_EQ(sorted[static_cast<std::size_t>(d)], d);
      for (std::size_t q = 0; q + 1 < f.perm.size(); q += 2) EXPECT_EQ(f.perm[q] / 2, f.perm[q + 1] / 2);
      // Along x: the first particle eliminated is on the column x = 0.
      EXPECT_NEAR(p[static_cast<std::size_t>(f.perm[0] / 2)].x, 0.0, 1e-12);
    }
  }
}

TEST(FillOrdering, SolutionIsTheSameWithEitherOrdering) {
  // The strip clamped at x = 0 under a load: the sweep (positions given) solves the system
  // as the solvers' own orderings do, with CHOLMOD and with UMFPACK, each also with the
  // sweep's band factorised densely (solid/band_factor.hpp; for the LU first without row
  // interchanges on the envelope, solid/envelope_lu.hpp, and with them where that fails:
  // the rows swapped in pairs), to rounding.
  const auto p = test::lattice(97, 9, 0.1);
  const Bonds b = test::lattice_bonds(p, 0.1, 3.0);
  const SparseMatrixD A = literal_matrix(b);
  const std::size_t nd = static_cast<std::size_t>(A.cols());
  std::vector<std::uint8_t> fixed(nd, 0);
  std::vector<double> rhs(nd, 0.0), u0(nd, 0.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p[k].x < 1e-9) fixed[2 * k] = fixed[2 * k + 1] = 1;
    rhs[2 * k + 1] = -1e3 * (1.0 + p[k].x);
  }
  // The reference: CHOLMOD with its own ordering. Tolerance 1e-10 relative (max norm):
  // about κ times rounding; the variants measured 7e-12 to 6e-11 (the largest: the band
  // LU of the swapped rows).
  SpringSolver reference;
  reference.factorize(A, fixed, {}, LinearSolver::cholmod);
  std::vector<double> ref(nd);
  reference.solve(rhs, u0, ref);
  double big = 0.0;
  for (double r : ref) big = std::max(big, std::abs(r));
  ASSERT_GT(big, 0.0);
  const SparseMatrixD PA = rows_swapped_in_pairs(A);
  std::vector<double> Prhs(nd);
  for (std::size_t d = 0; d < nd; ++d) Prhs[d] = rhs[d ^ 1U];
  struct Variant { LinearSolver solver; bool band, swapped; const char* ordering; };
  for (const Variant& v : {Variant{LinearSolver::cholmod, false, false, "sweep"},
                           Variant{LinearSolver::cholmod, true, false, "sweep, band Cholesky"},
                           Variant{LinearSolver::umfpack, false, false, "sweep"},
                           Variant{LinearSolver::umfpack, true, false, "sweep, envelope LU"},
                           Variant{LinearSolver::umfpack, true, true, "sweep, band LU"}}) {
    SpringSolver own, swept;
    swept.allow_band(v.band);
    own.factorize(v.swapped ? PA : A, fixed, {}, v.solver);
    swept.factorize(v.swapped ? PA : A, fixed, {}, v.solver, p);
    EXPECT_STREQ(own.ordering(), "auto");
    EXPECT_STREQ(swept.ordering(), v.ordering);
    std::vector<double> u(nd);
    swept.solve(v.swapped ? Prhs : rhs, u0, u);
    double diff = 0.0;
    for (std::size_t d = 0; d < nd; ++d) diff = std::max(diff, std::abs(ref[d] - u[d]));
    EXPECT_LT(diff, 1e-10 * big) << v.ordering;
  }
}

TEST(FillOrdering, BandFactorisationsReportAFreeRotation) {
  // The strip held at one particle only: the rigid rotation about it is free. The
  // envelope LU, the band LU (for the rows swapped in pairs) and the band Cholesky of the
  // sweep leave a pivot at rounding level, and the factorisation says "singular".
  const auto p = test::lattice(97, 9, 0.1);
  const Bonds b = test::lattice_bonds(p, 0.1, 3.0);
  const SparseMatrixD A = literal_matrix(b);
  std::vector<std::uint8_t> fixed(static_cast<std::size_t>(A.cols()), 0);
  fixed[0] = fixed[1] = 1;
  const SparseMatrixD PA = rows_swapped_in_pairs(A);
  struct Variant { LinearSolver solver; const SparseMatrixD& A; const char* ordering; };
  for (const Variant& v : {Variant{LinearSolver::umfpack, A, "sweep, envelope LU"}, Variant{LinearSolver::umfpack, PA, "sweep, band LU"},
                           Variant{LinearSolver::cholmod, A, "sweep, band Cholesky"}}) {
    SpringSolver s;
    try {
      s.factorize(v.A, fixed, {}, v.solver, p);
      ADD_FAILURE() << "a free rotation factorised: " << v.ordering;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
    }
    EXPECT_STREQ(s.ordering(), v.ordering);
  }
}

}  // namespace
}  // namespace mpsfsi
