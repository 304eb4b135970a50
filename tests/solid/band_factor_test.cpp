// Unit tests of the dense band LU (solid/band_factor.hpp): the half-bandwidths of a permuted
// pattern (known answers), solutions against Eigen's dense LU on matrices that force row
// interchanges, and an exactly singular matrix.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "dense_test_util.hpp"
#include "solid/band_factor.hpp"

namespace mpsfsi {
namespace {

using test::from_dense;
using test::scrambled;

TEST(BandLU, BandwidthOfAPermutedPattern) {
  // Entries (0, 3) and (4, 1) of a 5 x 5 diagonal matrix: kl = 3, ku = 3 as numbered;
  // reversed, (0, 3) sits at (4, 1) and (4, 1) at (0, 3): the same; the order
  // 0 3 1 4 2 puts (0, 3) at (0, 1) and (4, 1) at (3, 2): kl = 1, ku = 1.
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(5, 5);
  M(0, 3) = 2.0;
  M(4, 1) = 3.0;
  const SparseMatrixD A = from_dense(M);
  const std::vector<int> id{0, 1, 2, 3, 4}, rev{4, 3, 2, 1, 0}, good{0, 3, 1, 4, 2};
  const Bandwidth a = band_of(A, id), b = band_of(A, rev), c = band_of(A, good);
  EXPECT_EQ(a.lower, 3);
  EXPECT_EQ(a.upper, 3);
  EXPECT_EQ(b.lower, 3);
  EXPECT_EQ(b.upper, 3);
  EXPECT_EQ(c.lower, 1);
  EXPECT_EQ(c.upper, 1);
  EXPECT_EQ(band_entries(5, c), std::size_t{4 * 5});
  EXPECT_DOUBLE_EQ(band_flops(5, c), 10.0);
}

TEST(BandLU, SolvesLikeADenseLUWithRowInterchanges) {
  // A band matrix (kl = 7, ku = 4, n = 300) under a random permutation: small random
  // entries (|a| <= 0.3) and, in each triple of rows, the large ones (6) at (i + 1, i),
  // (i, i + 1) and (i + 2, i + 2), so that partial pivoting interchanges rows i and i + 1
  // (which gives U entries beyond ku) and each row is diagonally dominant after the
  // interchange (κ about 3e2). Reference: Eigen's dense partial-pivoting LU. Tolerance
  // 1e-12 relative: both are backward stable, so they agree to about κ times rounding.
  const int n = 300, kl = 7, ku = 4;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);  // banded in the permuted numbering
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - kl); j <= std::min(n - 1, i + ku); ++j) B(i, j) = 0.3 * u(rng);
  for (int i = 0; i + 2 < n; i += 3) {
    B(i + 1, i) = 6.0;
    B(i, i + 1) = -6.0;
    B(i + 2, i + 2) = 6.0;
  }
  std::vector<int> perm;
  const Eigen::MatrixXd M = scrambled(B, rng, perm);
  const SparseMatrixD A = from_dense(M);
  const Bandwidth bw = band_of(A, perm);
  EXPECT_EQ(bw.lower, kl);
  EXPECT_EQ(bw.upper, ku);
  BandLU lu;
  ASSERT_TRUE(lu.factorize(A, perm, bw));
  // After the interchanges the pivots are the large entries plus small corrections: 6
  // within a factor ~2 (the rows' small entries sum to at most 12 x 0.3).
  EXPECT_GT(lu.pivot_ratio(), 0.1);
  EXPECT_LT(lu.pivot_ratio(), 1.0);
  // Two solves (the second reuses the factor) against Eigen's dense LU.
  const auto dense = [&](const Eigen::VectorXd& b) { return Eigen::VectorXd(M.partialPivLu().solve(b)); };
  EXPECT_LT(test::relative_solve_error(lu, dense, n, rng), 1e-12);
  // Refactorising a smaller matrix reuses the band's memory.
  const SparseMatrixD I = from_dense(Eigen::MatrixXd::Identity(3, 3) * 2.0);
  ASSERT_TRUE(lu.factorize(I, std::vector<int>{2, 0, 1}, band_of(I, std::vector<int>{2, 0, 1})));
  std::vector<double> y{2.0, 4.0, 6.0};
  lu.solve(y);
  EXPECT_DOUBLE_EQ(y[0], 1.0);
  EXPECT_DOUBLE_EQ(y[1], 2.0);
  EXPECT_DOUBLE_EQ(y[2], 3.0);
}

TEST(BandLU, ExactlySingularIsReported) {
  // Two equal rows: dgbtrf meets an exactly zero pivot.
  Eigen::MatrixXd M(3, 3);
  M << 1, 2, 0, 1, 2, 0, 0, 1, 1;
  const SparseMatrixD A = from_dense(M);
  const std::vector<int> id{0, 1, 2};
  BandLU lu;
  EXPECT_FALSE(lu.factorize(A, id, band_of(A, id)));
}

TEST(BandLU, RejectsAnEntryOutsideTheBand) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(4, 4);
  M(3, 0) = 1.0;
  const SparseMatrixD A = from_dense(M);
  const std::vector<int> id{0, 1, 2, 3};
  BandLU lu;
  EXPECT_THROW(lu.factorize(A, id, Bandwidth{1, 1}), std::logic_error);
}

TEST(BandCholesky, SolvesLikeADenseCholeskyFromTheLowerTriangle) {
  // An SPD band matrix (kd = 6, n = 200: random off-diagonal entries |a| <= 0.3, diagonal
  // 4 + |row sum|, so diagonally dominant, κ ~ 10) under a random permutation; only the
  // lower triangle of A is given, so the permutation puts half of it above the diagonal.
  // Reference: Eigen's dense LLT; tolerance 1e-13 relative (κ times rounding).
  const int n = 200, kd = 6;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - kd); j < i; ++j) B(i, j) = B(j, i) = u(rng);
  for (int i = 0; i < n; ++i) B(i, i) = 4.0 + B.row(i).cwiseAbs().sum();
  std::vector<int> perm;
  const Eigen::MatrixXd M = scrambled(B, rng, perm);
  const Eigen::MatrixXd lowerM = M.triangularView<Eigen::Lower>();
  const SparseMatrixD lower = from_dense(lowerM);
  const Bandwidth bw = band_of(lower, perm);
  EXPECT_EQ(std::max(bw.lower, bw.upper), kd);
  BandCholesky llt;
  ASSERT_TRUE(llt.factorize(lower, perm, kd));
  EXPECT_GT(llt.rcond(), 0.1);  // the diagonal of L within a factor ~2 for this dominance
  // Two solves (the second reuses the factor) against Eigen's dense Cholesky.
  const auto dense = [&](const Eigen::VectorXd& b) { return Eigen::VectorXd(M.llt().solve(b)); };
  EXPECT_LT(test::relative_solve_error(llt, dense, n, rng), 1e-13);
}

TEST(BandCholesky, IndefiniteIsReported) {
  Eigen::MatrixXd M(3, 3);
  M << 2, 1, 0, 1, -1, 1, 0, 1, 3;
  const Eigen::MatrixXd lowerM = M.triangularView<Eigen::Lower>();
  const SparseMatrixD lower = from_dense(lowerM);
  const std::vector<int> id{0, 1, 2};
  BandCholesky llt;
  EXPECT_FALSE(llt.factorize(lower, id, 1));
}

}  // namespace
}  // namespace mpsfsi
