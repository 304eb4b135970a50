// AmgHierarchy's V-cycle (fluid/amg_hierarchy.hpp) and the shared PCG
// (fluid/pcg.hpp) on systems with known answers: a two-level geometric
// hierarchy for the 1D Dirichlet Laplacian (linear interpolation, Galerkin
// coarse operator), a two-level hierarchy by aggregation for the 2D MPS
// Laplacian (the smoother's weight), a single-level hierarchy (exact dense
// solve), and the errors a wrong hierarchy gives.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fluid/amg_hierarchy.hpp"
#include "fluid/pcg.hpp"
#include "tests/fluid/amg_test_util.hpp"

namespace mpsfsi {
namespace {

using test::csr_of;
using test::Dense;
using test::dense_of;
using test::laplacian_1d;
using test::two_level;

double dot(const std::vector<double>& u, const std::vector<double>& v) {
  double s = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) s += u[i] * v[i];
  return s;
}

// a.rhs = A x* for the exact solution x*.
void set_rhs_of(PpeSystem& a, const std::vector<double>& exact) {
  for (std::size_t i = 0; i < a.rows(); ++i) {
    double s = 0.0;
    for (auto k = a.row_start[i]; k < a.row_start[i + 1]; ++k)
      s += a.value[static_cast<std::size_t>(k)] * exact[static_cast<std::size_t>(a.column[static_cast<std::size_t>(k)])];
    a.rhs[i] = s;
  }
}

// PCG preconditioned by h on the 1D system a for b = A x*, x*_i = i (n - 1 - i)
// (max 961 at n = 63), to a relative residual of 1e-12; checks x against x*
// and returns the solve's report.
PpeSolveInfo pcg_on_quadratic(const AmgHierarchy& h, PpeSystem& a) {
  const std::size_t n = a.rows();
  std::vector<double> exact(n);
  for (std::size_t i = 0; i < n; ++i) exact[i] = static_cast<double>(i * (n - 1 - i));
  set_rhs_of(a, exact);
  std::vector<double> x(n, 0.0);
  const PpeSolveInfo info =
      pcg_solve(a, [&](const std::vector<double>& r, std::vector<double>& z) { h.apply(a, r, z); }, x, 1e-12, 200);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(x[i], exact[i], 1e-8 * 961.0) << i;  // max x* = 961
  return info;
}

// The cycle M (set_fine(a) done) is symmetric and positive: <M u, v> =
// <u, M v> and <M u, u> > 0 for two fixed vectors (rounding: 1e-12 relative).
void expect_symmetric_positive(const AmgHierarchy& h, const PpeSystem& a, const std::string& what) {
  const std::size_t n = a.rows();
  std::vector<double> u(n), v(n), mu, mv;
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = std::sin(0.3 * static_cast<double>(i)) + 0.2;
    v[i] = std::cos(0.17 * static_cast<double>(i * i));
  }
  h.apply(a, u, mu);
  h.apply(a, v, mv);
  EXPECT_NEAR(dot(mu, v), dot(u, mv), 1e-12 * std::abs(dot(mu, v))) << what;
  EXPECT_GT(dot(mu, u), 0.0) << what;
}

TEST(AmgHierarchy, TwoLevelCycleIsSymmetricPositiveAndPreconditionsCg) {
  const std::size_t n = 63;
  PpeSystem a = laplacian_1d(n);
  AmgCsr p, ac;
  two_level(a, p, ac);
  AmgHierarchy h;
  h.set({ac}, {p}, n);
  ASSERT_EQ(h.levels(), 2u);
  h.set_fine(a);
  expect_symmetric_positive(h, a, "two-level 1D");
  // PCG with the cycle: exact solution x* = i (n - 1 - i), b = A x*.
  const PpeSolveInfo info = pcg_on_quadratic(h, a);
  EXPECT_TRUE(info.converged);
  EXPECT_LE(info.residual, 1e-12 * 1.0001);
  // A two-grid cycle with one l1-Jacobi sweep each way (here Jacobi damped
  // by 1/2) on the 1D Laplacian: a contraction of about 0.1 per iteration,
  // independent of n (measured: 11 iterations to 1e-12). CG without a
  // preconditioner needs n / 2 = 31 (exact arithmetic) and more in rounding,
  // so 14 shows the cycle works, with 3 iterations of margin.
  EXPECT_LE(info.iterations, 14);
}

// A hierarchy kept from a system in a larger numbering serves a system of a
// subset of its rows (set_fine's map): the identity map is the unmapped
// cycle to the bit, and a principal submatrix (every 7th row dropped, as
// particles leave the PPE at a free surface) is solved by PCG with it.
TEST(AmgHierarchy, MappedFineLevelServesASubsetOfRows) {
  const std::size_t n = 63;
  const PpeSystem a = laplacian_1d(n);
  AmgCsr p, ac;
  two_level(a, p, ac);
  AmgHierarchy h;
  h.set({ac}, {p}, n);
  std::vector<double> r(n), z_plain, z_mapped;
  for (std::size_t i = 0; i < n; ++i) r[i] = std::sin(0.2 * static_cast<double>(i)) + 0.1;
  h.set_fine(a);
  h.apply(a, r, z_plain);
  std::vector<std::int32_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = static_cast<std::int32_t>(i);
  h.set_fine(a, all);
  h.apply(a, r, z_mapped);
  EXPECT_EQ(0, std::memcmp(z_plain.data(), z_mapped.data(), n * sizeof(double)));

  // The principal submatrix on the kept rows, b = A_sub x* with x*_i = 1 + i / n.
  std::vector<std::int32_t> keep;
  for (std::size_t i = 0; i < n; ++i)
    if (i % 7 != 3) keep.push_back(static_cast<std::int32_t>(i));
  std::vector<std::int32_t> row_of(n, -1);
  for (std::size_t k = 0; k < keep.size(); ++k) row_of[static_cast<std::size_t>(keep[k])] = static_cast<std::int32_t>(k);
  PpeSystem sub;
  std::vector<double> exact(keep.size());
  for (std::size_t k = 0; k < keep.size(); ++k) exact[k] = 1.0 + static_cast<double>(keep[k]) / static_cast<double>(n);
  for (std::size_t k = 0; k < keep.size(); ++k) {
    const auto i = static_cast<std::size_t>(keep[k]);
    double b = 0.0;
    for (auto e = a.row_start[i]; e < a.row_start[i + 1]; ++e) {
      const std::int32_t c = row_of[static_cast<std::size_t>(a.column[static_cast<std::size_t>(e)])];
      if (c < 0) continue;
      sub.column.push_back(c);
      sub.value.push_back(a.value[static_cast<std::size_t>(e)]);
      b += a.value[static_cast<std::size_t>(e)] * exact[static_cast<std::size_t>(c)];
    }
    sub.row_start.push_back(static_cast<std::int64_t>(sub.column.size()));
    sub.rhs.push_back(b);
  }
  h.set_fine(sub, keep);
  std::vector<double> x(keep.size(), 0.0);
  const PpeSolveInfo info =
      pcg_solve(sub, [&](const std::vector<double>& res, std::vector<double>& zz) { h.apply(sub, res, zz); }, x, 1e-10,
                200);
  EXPECT_TRUE(info.converged);
  // The dropped rows decouple the chain into blocks of 6: an easier system
  // than the full one, which the full hierarchy still preconditions (more
  // than ~20 iterations would mean the mapping is wrong; CG alone needs ~6
  // per block here, so the bound is on correctness, not on speed).
  EXPECT_LE(info.iterations, 20);
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(x[k], exact[k], 1e-8) << k;
  // A map that does not increase, points outside, or has the wrong size.
  std::vector<std::int32_t> bad = keep;
  std::swap(bad[0], bad[1]);
  EXPECT_THROW(h.set_fine(sub, bad), std::invalid_argument);
  bad = keep;
  bad.back() = static_cast<std::int32_t>(n);
  EXPECT_THROW(h.set_fine(sub, bad), std::invalid_argument);
  bad = keep;
  bad.pop_back();
  EXPECT_THROW(h.set_fine(sub, bad), std::invalid_argument);
}

// The additive fine level (AmgCycle::additive_fine) on the two-level 1D
// hierarchy is, to rounding, z = D^{-1} r + P A_c^{-1} P^T r with D the l1
// norms over omega (here 4 inside, 3 at the two ends, omega = 1) and the
// coarse system solved exactly (dense Gaussian elimination below): the known
// answer. It is symmetric positive, preconditions CG, and the identity map
// gives it to the bit.
TEST(AmgHierarchy, AdditiveFineLevelIsJacobiPlusTheExactCoarseCorrection) {
  const std::size_t n = 63;
  PpeSystem a = laplacian_1d(n);
  AmgCsr p, ac;
  two_level(a, p, ac);
  AmgHierarchy h(1.0, AmgCycle::additive_fine);
  EXPECT_EQ(h.cycle(), AmgCycle::additive_fine);
  h.set({ac}, {p}, n);
  h.set_fine(a);
  std::vector<double> r(n), z;
  for (std::size_t i = 0; i < n; ++i) r[i] = std::sin(0.2 * static_cast<double>(i)) + 0.1;
  h.apply(a, r, z);
  // The expected answer: b_c = P^T r, A_c e = b_c (dense elimination), P e.
  const std::size_t m = ac.rows;
  Dense acd(m, std::vector<double>(m + 1, 0.0));
  for (std::size_t i = 0; i < m; ++i)
    for (auto k = static_cast<std::size_t>(ac.start[i]); k < static_cast<std::size_t>(ac.start[i + 1]); ++k)
      acd[i][static_cast<std::size_t>(ac.column[k])] = ac.value[k];
  for (std::size_t f = 0; f < n; ++f)
    for (auto k = static_cast<std::size_t>(p.start[f]); k < static_cast<std::size_t>(p.start[f + 1]); ++k)
      acd[static_cast<std::size_t>(p.column[k])][m] += p.value[k] * r[f];
  for (std::size_t j = 0; j < m; ++j)  // A_c is SPD: no pivoting needed
    for (std::size_t i = j + 1; i < m; ++i) {
      const double f = acd[i][j] / acd[j][j];
      for (std::size_t k = j; k <= m; ++k) acd[i][k] -= f * acd[j][k];
    }
  std::vector<double> e(m);
  for (std::size_t i = m; i-- > 0;) {
    double s = acd[i][m];
    for (std::size_t k = i + 1; k < m; ++k) s -= acd[i][k] * e[k];
    e[i] = s / acd[i][i];
  }
  double zmax = 0.0;
  for (double v : z) zmax = std::max(zmax, std::abs(v));
  for (std::size_t f = 0; f < n; ++f) {
    double expect = r[f] / (f == 0 || f + 1 == n ? 3.0 : 4.0);
    for (auto k = static_cast<std::size_t>(p.start[f]); k < static_cast<std::size_t>(p.start[f + 1]); ++k)
      expect += p.value[k] * e[static_cast<std::size_t>(p.column[k])];
    EXPECT_NEAR(z[f], expect, 1e-12 * zmax) << f;  // rounding of the two solves
  }
  expect_symmetric_positive(h, a, "additive fine level, 1D");
  // The identity map: the same bits.
  std::vector<std::int32_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = static_cast<std::int32_t>(i);
  std::vector<double> z_mapped;
  h.set_fine(a, all);
  h.apply(a, r, z_mapped);
  EXPECT_EQ(0, std::memcmp(z.data(), z_mapped.data(), n * sizeof(double)));
  // PCG with it on b = A x*, x*_i = i (n - 1 - i). Measured: 21 iterations to
  // 1e-12 (the V-cycle: 11). CG alone needs n / 2 = 31 in exact arithmetic
  // and more in rounding; 26 shows the additive cycle preconditions.
  h.set_fine(a);
  const PpeSolveInfo info = pcg_on_quadratic(h, a);
  EXPECT_TRUE(info.converged);
  EXPECT_LE(info.iterations, 26);
}

TEST(AmgHierarchy, SingleLevelSolvesExactly) {
  const std::size_t n = 9;
  const PpeSystem a = laplacian_1d(n);
  AmgHierarchy h;
  h.set({}, {}, n);
  h.set_fine(a);
  std::vector<double> r(n, 1.0), z;
  h.apply(a, r, z);
  // A z = 1 on the 1D Laplacian: z_i = (i + 1)(n - i) / 2.
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR(z[i], 0.5 * static_cast<double>((i + 1) * (n - i)), 1e-12 * 25.0) << i;
}

TEST(AmgHierarchy, RejectsInconsistentLevels) {
  const std::size_t n = 15;
  const PpeSystem a = laplacian_1d(n);
  AmgCsr p, ac;
  two_level(a, p, ac);
  AmgHierarchy h;
  EXPECT_THROW(h.set_fine(a), std::logic_error);                 // nothing set yet
  EXPECT_THROW(h.set({ac}, {}, n), std::invalid_argument);       // a level without interpolation
  EXPECT_THROW(h.set({ac}, {p}, n + 1), std::invalid_argument);  // P has n rows, not n + 1
  AmgCsr bad = p;
  bad.column[0] = 99;
  EXPECT_THROW(h.set({ac}, {bad}, n), std::invalid_argument);    // column out of range
  AmgCsr indefinite = ac;
  for (double& v : indefinite.value) v = -v;
  EXPECT_THROW(h.set({indefinite}, {p}, n), std::runtime_error);  // coarsest not positive definite
  h.set({ac}, {p}, n);
  EXPECT_THROW(h.set_fine(laplacian_1d(n + 2)), std::invalid_argument);
  // A fine matrix with an empty row (l1 norm 0): the error names the row.
  PpeSystem zero_row = a;
  for (auto k = zero_row.row_start[5]; k < zero_row.row_start[6]; ++k) zero_row.value[static_cast<std::size_t>(k)] = 0.0;
  try {
    h.set_fine(zero_row);
    ADD_FAILURE() << "a zero row was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("row 5 "), std::string::npos) << e.what();
  }
}

// The blocked reductions make pcg_solve's iterates independent of the
// thread count: the same bytes on 1 and 2 threads (a system of several
// reduction blocks).
TEST(Pcg, SameBytesOnOneAndTwoThreads) {
  const std::size_t n = 10000;
  PpeSystem a = laplacian_1d(n);
  for (std::size_t i = 0; i < n; ++i) a.rhs[i] = std::sin(0.01 * static_cast<double>(i));
  auto jacobi = [](const std::vector<double>& r, std::vector<double>& z) {
    for (std::size_t i = 0; i < r.size(); ++i) z[i] = 0.5 * r[i];
  };
  const int saved = omp_get_max_threads();
  std::vector<std::vector<double>> xs;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    std::vector<double> x(n, 0.0);
    const PpeSolveInfo info = pcg_solve(a, jacobi, x, 1e-6, 300);
    EXPECT_EQ(info.iterations, 300);  // not converged in 300 (cond ~ 4e7): many reductions compared
    xs.push_back(x);
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(0, std::memcmp(xs[0].data(), xs[1].data(), n * sizeof(double)));
}

// The MPS Laplacian of the PPE on an N x N lattice (spacing 1, re = 4, w =
// re / r - 1, Eq. 6), Dirichlet p = 0 on every lattice point outside: row i
// holds sum_j w_ij on the diagonal and -w_ij for its lattice neighbours.
PpeSystem mps_laplacian_2d(int side, double re) {
  PpeSystem s;
  const int reach = static_cast<int>(std::ceil(re));
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      double diag = 0.0;
      std::vector<std::pair<std::int32_t, double>> row;
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
          const double r = std::hypot(dx, dy);
          if ((dx == 0 && dy == 0) || r >= re) continue;
          const double w = re / r - 1.0;
          diag += w;
          const int xj = x + dx, yj = y + dy;
          if (xj >= 0 && xj < side && yj >= 0 && yj < side) row.emplace_back(yj * side + xj, -w);
        }
      row.emplace_back(y * side + x, diag);
      std::sort(row.begin(), row.end());
      for (const auto& [c, v] : row) {
        s.column.push_back(c);
        s.value.push_back(v);
      }
      s.row_start.push_back(static_cast<std::int64_t>(s.column.size()));
    }
  s.rhs.assign(static_cast<std::size_t>(side * side), 0.0);
  return s;
}

// Two levels by 2 x 2 aggregation: P of ones (one coarse point per
// aggregate), A_c = P^T A P (sums of a_ij over pairs of aggregates).
void aggregated_two_level(const PpeSystem& a, int side, AmgCsr& p, AmgCsr& ac) {
  const int cside = side / 2;
  const auto m = static_cast<std::size_t>(cside * cside);
  auto agg = [&](std::size_t i) {
    const int x = static_cast<int>(i) % side, y = static_cast<int>(i) / side;
    return static_cast<std::size_t>((y / 2) * cside + x / 2);
  };
  Dense acd(m, std::vector<double>(m, 0.0));
  Dense pd(a.rows(), std::vector<double>(m, 0.0));
  for (std::size_t i = 0; i < a.rows(); ++i) {
    pd[i][agg(i)] = 1.0;
    for (auto k = a.row_start[i]; k < a.row_start[i + 1]; ++k)
      acd[agg(i)][agg(static_cast<std::size_t>(a.column[static_cast<std::size_t>(k)]))] +=
          a.value[static_cast<std::size_t>(k)];
  }
  p = csr_of(pd, m);
  ac = csr_of(acd, m);
}

// The l1-Jacobi weight omega (kAmgRelaxWeight for amg_hypre): any omega in
// (0, 2) keeps the cycle symmetric positive definite (the sweep converges in
// the A-norm), and on the MPS Laplacian omega = 1.6 preconditions better than
// the unweighted l1-Jacobi. The reason: a row's l1 norm is twice its
// diagonal, and the wide stencil's largest eigenvalue of D^{-1} A is about
// 1.3 (checkerboard mode: 2 x 22.6 / 35.5 of the weight), so unweighted
// l1-Jacobi (Jacobi damped by 1/2) damps even the most oscillatory modes by
// only a factor 0.35, while 1.6 (Jacobi damped by 0.8) damps them almost
// completely. (On the 1D Laplacian above, whose largest eigenvalue is 2, the
// weight does not help: 11 iterations at 1.0, 14 at 1.6.) Outside (0, 2) the
// hierarchy refuses the weight.
TEST(AmgHierarchy, WeightedSmootherStaysSymmetricPositiveAndConvergesFasterOnTheMpsLaplacian) {
  const int side = 32;
  PpeSystem a = mps_laplacian_2d(side, 4.0);
  const std::size_t n = a.rows();
  AmgCsr p, ac;
  aggregated_two_level(a, side, p, ac);
  std::vector<double> exact(n);
  for (std::size_t i = 0; i < n; ++i)
    exact[i] = std::sin(0.1 * static_cast<double>(i % 32)) * std::cos(0.07 * static_cast<double>(i / 32)) + 1.0;
  set_rhs_of(a, exact);
  std::vector<int> iterations;
  for (double omega : {1.0, kAmgRelaxWeight, 1.99}) {
    AmgHierarchy h(omega);
    EXPECT_EQ(h.relax_weight(), omega);
    h.set({ac}, {p}, n);
    h.set_fine(a);
    expect_symmetric_positive(h, a, "omega " + std::to_string(omega));
    std::vector<double> x(n, 0.0);
    const PpeSolveInfo info =
        pcg_solve(a, [&](const std::vector<double>& r, std::vector<double>& z) { h.apply(a, r, z); }, x, 1e-10, 500);
    EXPECT_TRUE(info.converged) << omega;
    for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(x[i], exact[i], 1e-7) << omega << " " << i;
    iterations.push_back(info.iterations);
  }
  // Measured: 11 / 9 / 9 iterations (omega 1.0 / 1.6 / 1.99). With this
  // weak coarse space (piecewise constants) the coarse correction limits the
  // rate, so the smoother's gain shows as 2 iterations; an unweighted sweep
  // (the weight ignored) takes 11 again and fails this.
  EXPECT_LT(iterations[1], iterations[0]);
  EXPECT_THROW(AmgHierarchy(0.0), std::invalid_argument);
  EXPECT_THROW(AmgHierarchy(2.0), std::invalid_argument);
  EXPECT_THROW(AmgHierarchy(std::nan("")), std::invalid_argument);
}
}  // namespace
}  // namespace mpsfsi
