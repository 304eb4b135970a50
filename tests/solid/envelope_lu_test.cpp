// Unit tests of the LU without row interchanges on the envelope (solid/envelope_lu.hpp):
// the envelope and its flops on patterns with known answers, solutions against Eigen's
// dense LU on a matrix of several panels with a few wide rows and columns, and the
// refusals (a vanishing pivot, large growth, an entry outside the given envelope).
#include <omp.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "dense_test_util.hpp"
#include "solid/envelope_lu.hpp"

namespace mpsfsi {
namespace {

using test::from_dense;
using test::scrambled;

std::vector<int> identity(int n) {
  std::vector<int> p(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) p[static_cast<std::size_t>(k)] = k;
  return p;
}

// An n x n matrix with a diagonal of 6 whose row i holds entries in the left(i) columns
// before the diagonal, and column i in the up(i) rows above it: uniform in
// [−lower(i), lower(i)] and [−upper(i), upper(i)], drawn row by row (the lower ones, then
// the upper).
template <class Left, class Lower, class Up, class Upper>
Eigen::MatrixXd reaching_band(int n, std::mt19937& rng, Left left, Lower lower, Up up, Upper upper) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - left(i)); j < i; ++j) B(i, j) = lower(i) * u(rng);
    for (int r = std::max(0, i - up(i)); r < i; ++r) B(r, i) = upper(i) * u(rng);
    B(i, i) = 6.0;
  }
  return B;
}

TEST(EnvelopeLU, EnvelopeAndFlopsOfKnownPatterns) {
  // Tridiagonal, n = 10: first_i = top_i = i − 1, one row and one column below/right of
  // each pivot but the last: 2 (n − 1) = 18 flops. Dense, n = 10: pivot k updates
  // (n − 1 − k)² entries, Σ 2 m² over m < 10 = 570 flops. The 5 x 5 identity with
  // A(4, 0) and A(1, 3): row 4 starts at column 0, column 3 at row 1; kl = 4, ku = 2.
  // Pivots 1 and 2 each update (4, 3), which lies in both envelopes: 4 flops (the count
  // is of the envelope: the product itself is zero here).
  const int n = 10;
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(n, n) * 4.0;
  for (int i = 0; i + 1 < n; ++i) T(i, i + 1) = T(i + 1, i) = -1.0;
  const Envelope t = envelope_of(from_dense(T), identity(n));
  EXPECT_EQ(t.bw.lower, 1);
  EXPECT_EQ(t.bw.upper, 1);
  EXPECT_EQ(t.first[5], 4);
  EXPECT_EQ(t.top[5], 4);
  EXPECT_DOUBLE_EQ(t.flops, 18.0);
  const Envelope d = envelope_of(from_dense(Eigen::MatrixXd::Ones(n, n)), identity(n));
  EXPECT_EQ(d.bw.lower, n - 1);
  EXPECT_DOUBLE_EQ(d.flops, 570.0);
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(5, 5);
  S(4, 0) = 1.0;
  S(1, 3) = 1.0;
  const Envelope s = envelope_of(from_dense(S), identity(5));
  EXPECT_EQ(s.first[4], 0);
  EXPECT_EQ(s.top[3], 1);
  EXPECT_EQ(s.first[3], 3);
  EXPECT_EQ(s.bw.lower, 4);
  EXPECT_EQ(s.bw.upper, 2);
  EXPECT_DOUBLE_EQ(s.flops, 4.0);
  // A renumbering changes the envelope: reversed, (4, 0) sits at (0, 4) and (1, 3) at (3, 1).
  const Envelope r = envelope_of(from_dense(S), std::vector<int>{4, 3, 2, 1, 0});
  EXPECT_EQ(r.bw.lower, 2);
  EXPECT_EQ(r.bw.upper, 4);
}

TEST(EnvelopeLU, SolvesLikeADenseLU) {
  // n = 300 (five panels of 64 and a part), in the permuted numbering: each row reaches
  // 5 columns left, every 13th row 40 (as the ghost rows of the cantilever reach further
  // than the others), each column 6 rows up, every 17th column 35; random entries
  // |a| <= 0.3 and a diagonal of 6, so that no row interchange is needed (κ about 10).
  // Reference: Eigen's dense LU with partial pivoting. Tolerance 1e-12 relative: both
  // are backward stable with small growth, so they agree to about κ times rounding.
  const int n = 300;
  std::mt19937 rng(5);
  const Eigen::MatrixXd B = reaching_band(
      n, rng, [](int i) { return i % 13 == 0 ? 40 : 5; }, [](int i) { return i % 13 == 0 ? 0.075 : 0.3; },
      [](int i) { return i % 17 == 0 ? 35 : 6; }, [](int i) { return i % 17 == 0 ? 0.075 : 0.3; });
  std::vector<int> perm;
  const Eigen::MatrixXd M = scrambled(B, rng, perm);
  const SparseMatrixD A = from_dense(M);
  const Envelope env = envelope_of(A, perm);
  EXPECT_EQ(env.bw.lower, 40);
  EXPECT_EQ(env.bw.upper, 35);
  EXPECT_EQ(env.first[52], 52 - 40);
  EXPECT_EQ(env.first[53], 53 - 5);
  EXPECT_EQ(env.top[51], 51 - 35);
  EXPECT_EQ(env.top[52], 52 - 6);
  // Most rows and columns are narrow: the envelope's flops are well below the band's.
  EXPECT_LT(env.flops, 0.25 * band_flops(n, env.bw));
  EnvelopeLU lu;
  ASSERT_TRUE(lu.factorize(A, perm, env));
  EXPECT_GT(lu.growth(), 0.0);
  EXPECT_LT(lu.growth(), 10.0);
  EXPECT_GT(lu.pivot_ratio(), 0.3);
  // Two solves (the second reuses the factor) against Eigen's dense LU.
  const auto dense = [&](const Eigen::VectorXd& b) { return Eigen::VectorXd(M.partialPivLu().solve(b)); };
  EXPECT_LT(test::relative_solve_error(lu, dense, n, rng), 1e-12);
}

TEST(EnvelopeLU, LookaheadOnSeveralThreadsAgreesWithOneThread) {
  // n = 640 (ten panels): each column reaches 200 rows up, so that the columns a panel
  // updates run 136 past the next panel's (two chunks of the trailing update, taken in
  // turn by the team); each row 150 columns left, every 11th 230. Entries |a| <= 0.02, a
  // diagonal of 6 (κ about 3). Factorised on one thread (the panels in sequence) and on
  // two (the lookahead: the next panel on one thread while the other updates the rest).
  // Both against Eigen's dense LU, 1e-12 relative as above; and against each other: the
  // same operations on each entry in another order only, so 1e-13.
  const int n = 640;
  std::mt19937 rng(11);
  const auto small = [](int) { return 0.02; };
  const Eigen::MatrixXd B = reaching_band(
      n, rng, [](int i) { return i % 11 == 0 ? 230 : 150; }, small, [](int) { return 200; }, small);
  std::vector<int> perm;
  const Eigen::MatrixXd M = scrambled(B, rng, perm);
  const SparseMatrixD A = from_dense(M);
  const Envelope env = envelope_of(A, perm);
  ASSERT_EQ(env.bw.upper, 200);
  ASSERT_GT(env.bw.upper, EnvelopeLU::kPanel + EnvelopeLU::kChunk);
  const int threads = omp_get_max_threads();
  EnvelopeLU one, two;
  omp_set_num_threads(1);
  const bool ok1 = one.factorize(A, perm, env);
  omp_set_num_threads(2);
  const bool ok2 = two.factorize(A, perm, env);
  omp_set_num_threads(threads);
  ASSERT_TRUE(ok1);
  ASSERT_TRUE(ok2);
  EXPECT_DOUBLE_EQ(one.growth(), two.growth());
  const auto dense = [&](const Eigen::VectorXd& b) { return Eigen::VectorXd(M.partialPivLu().solve(b)); };
  EXPECT_LT(test::relative_solve_error(one, dense, n, rng), 1e-12);
  EXPECT_LT(test::relative_solve_error(two, dense, n, rng), 1e-12);
  const auto by_one = [&](const Eigen::VectorXd& b) {
    Eigen::VectorXd x = b;
    one.solve(std::span<double>(x.data(), static_cast<std::size_t>(n)));
    return x;
  };
  EXPECT_LT(test::relative_solve_error(two, by_one, n, rng), 1e-13);
  // The lookahead switched off (the benchmark's comparison): the panels in sequence on
  // any number of threads, as on one.
  EnvelopeLU plain;
  plain.set_lookahead(false);
  ASSERT_TRUE(plain.factorize(A, perm, env));
  EXPECT_DOUBLE_EQ(plain.growth(), one.growth());
  EXPECT_LT(test::relative_solve_error(plain, by_one, n, rng), 1e-13);
}

TEST(EnvelopeLU, RefusesAVanishingPivotAndLargeGrowth) {
  // [[0, 1], [1, 0]] has no LU without interchanges. [[1e-6, 1], [1, 1]] has one, with
  // l21 = 1e6 and u22 = 1 − 1e6: growth 1e12, beyond kMaxGrowth (its backward error could
  // reach 1e12 times rounding). [[0.1, 1], [1, 1]]: l21 = 10, u22 = −9, growth 90: taken,
  // and solved exactly enough (x = (1, 1) for b = (1.1, 2)).
  EnvelopeLU lu;
  const SparseMatrixD swap = from_dense((Eigen::MatrixXd(2, 2) << 0.0, 1.0, 1.0, 0.0).finished());
  EXPECT_FALSE(lu.factorize(swap, identity(2), envelope_of(swap, identity(2))));
  const SparseMatrixD tiny = from_dense((Eigen::MatrixXd(2, 2) << 1e-6, 1.0, 1.0, 1.0).finished());
  EXPECT_FALSE(lu.factorize(tiny, identity(2), envelope_of(tiny, identity(2))));
  EXPECT_GT(lu.growth(), EnvelopeLU::kMaxGrowth);
  const SparseMatrixD fair = from_dense((Eigen::MatrixXd(2, 2) << 0.1, 1.0, 1.0, 1.0).finished());
  lu.release();  // as SpringSolver does after a refusal; the next factorisation maps afresh
  ASSERT_TRUE(lu.factorize(fair, identity(2), envelope_of(fair, identity(2))));
  EXPECT_NEAR(lu.growth(), 90.0, 1e-9);
  std::vector<double> x{1.1, 2.0};
  lu.solve(x);
  EXPECT_NEAR(x[0], 1.0, 1e-14);
  EXPECT_NEAR(x[1], 1.0, 1e-14);
}

TEST(EnvelopeLU, RejectsAnEntryOutsideTheGivenEnvelope) {
  // The envelope of the identity does not hold the entry (2, 0).
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(3, 3);
  const Envelope env = envelope_of(from_dense(M), identity(3));
  M(2, 0) = 1.0;
  EnvelopeLU lu;
  EXPECT_THROW(lu.factorize(from_dense(M), identity(3), env), std::logic_error);
  EXPECT_THROW(envelope_of(from_dense(M), std::vector<int>{0, 1, 1}), std::logic_error);
}

}  // namespace
}  // namespace mpsfsi
