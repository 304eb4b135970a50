// SymmetricCsr (fluid/symmetric_csr.hpp): the matrix stored once, on matrices
// with known products, and assemble_ppe's upper-only form of the MPS
// Laplacian against its rows.
#include "fluid/symmetric_csr.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/kernel.hpp"
#include "fluid/pcg.hpp"
#include "fluid/ppe_solver.hpp"
#include "tests/fluid/fluid_test_util.hpp"

namespace mpsfsi {
namespace {

// A symmetric matrix of n rows in compressed rows, columns in a scrambled
// order within each row: a band (i +- 1, i +- 150) and, for every 7th row, a
// coupling to i + 5000, which reaches across more than one block of
// kSymmetricMinBlockRows rows (the overflow of a block then feeds two later
// blocks). Values are distinct per pair, so a transposed or lost entry shows.
PpeSystem banded(std::size_t n) {
  std::vector<std::vector<std::pair<std::int32_t, double>>> rows(n);
  auto couple = [&](std::size_t i, std::size_t j, double v) {
    rows[i].emplace_back(static_cast<std::int32_t>(j), v);
    rows[j].emplace_back(static_cast<std::int32_t>(i), v);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i + 1 < n) couple(i, i + 1, -1.0 - 1e-3 * static_cast<double>(i % 17));
    if (i + 150 < n) couple(i, i + 150, -0.5 - 1e-3 * static_cast<double>(i % 13));
    if (i % 7 == 0 && i + 5000 < n) couple(i, i + 5000, -0.25 - 1e-4 * static_cast<double>(i % 11));
  }
  PpeSystem s;
  for (std::size_t i = 0; i < n; ++i) {
    double d = 0.0;
    for (const auto& e : rows[i]) d -= e.second;
    rows[i].emplace_back(static_cast<std::int32_t>(i), d + 1.0);
    // Scramble (deterministically) as the neighbour list's cell order does.
    std::rotate(rows[i].begin(), rows[i].begin() + static_cast<std::ptrdiff_t>(i % rows[i].size()), rows[i].end());
    for (const auto& e : rows[i]) {
      s.column.push_back(e.first);
      s.value.push_back(e.second);
    }
    s.row_start.push_back(static_cast<std::int64_t>(s.column.size()));
  }
  s.rhs.assign(n, 1.0);
  s.columns_sorted = false;
  return s;
}

std::vector<double> row_product(const PpeSystem& a, const std::vector<double>& x) {
  std::vector<double> y(a.rows(), 0.0);
  for (std::size_t i = 0; i < a.rows(); ++i)
    for (auto k = static_cast<std::size_t>(a.row_start[i]); k < static_cast<std::size_t>(a.row_start[i + 1]); ++k)
      y[i] += a.value[k] * x[static_cast<std::size_t>(a.column[k])];
  return y;
}

std::vector<double> test_vector(std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(0.37 * static_cast<double>(i)) + 0.1;
  return x;
}

TEST(SymmetricCsr, ProductMatchesTheRowProduct) {
  const PpeSystem a = banded(20000);  // 5 blocks of 4 096 rows
  SymmetricCsr s;
  ASSERT_TRUE(s.assign(a));
  EXPECT_EQ(s.rows(), a.rows());
  // Every off-diagonal entry once: (nnz - n) / 2 upper entries.
  EXPECT_EQ(s.upper_entries(), (a.value.size() - a.rows()) / 2);
  const std::vector<double> x = test_vector(a.rows());
  const std::vector<double> ref = row_product(a, x);
  std::vector<double> y(a.rows(), -7.0);  // overwritten, not added to
  s.multiply(x.data(), y.data());
  // The same products added in another order: rounding, ~1e-16 of the
  // largest term per addition over at most 7 terms; 1e-13 leaves margin and
  // still catches any lost or doubled entry (>= 1e-4 of the row).
  EXPECT_LT(test::relative_max_difference(y, ref), 1e-13);
  // The l1 norms and the diagonal, summed in the rows' order: equal bits.
  for (std::size_t i = 0; i < a.rows(); ++i) {
    double abs_sum = 0.0, d = 0.0;
    for (auto k = static_cast<std::size_t>(a.row_start[i]); k < static_cast<std::size_t>(a.row_start[i + 1]); ++k) {
      abs_sum += std::abs(a.value[k]);
      if (a.column[k] == static_cast<std::int32_t>(i)) d = a.value[k];
    }
    ASSERT_EQ(s.abs_row_sums()[i], abs_sum) << "row " << i;
    ASSERT_EQ(s.diagonal()[i], d) << "row " << i;
  }
}

TEST(SymmetricCsr, SameBitsOnOneAndTwoThreads) {
  const PpeSystem a = banded(20000);
  SymmetricCsr s;
  ASSERT_TRUE(s.assign(a));
  const std::vector<double> x = test_vector(a.rows());
  const int threads = omp_get_max_threads();
  std::vector<double> y1(a.rows()), y2(a.rows());
  omp_set_num_threads(1);
  s.multiply(x.data(), y1.data());
  omp_set_num_threads(2);
  s.multiply(x.data(), y2.data());
  omp_set_num_threads(threads);
  // The blocks are fixed by the number of rows, and each row's overflows are
  // added in block order: the same additions in the same order.
  EXPECT_EQ(std::memcmp(y1.data(), y2.data(), y1.size() * sizeof(double)), 0);
}

TEST(SymmetricCsr, FullRowsGiveTheMatrixBack) {
  const PpeSystem a = banded(9000);
  SymmetricCsr s;
  ASSERT_TRUE(s.assign(a));
  std::vector<std::int64_t> start;
  std::vector<std::int32_t> col;
  std::vector<double> val;
  s.full_rows(start, col, val);
  ASSERT_EQ(start, a.row_start);  // the same number of entries in every row
  for (std::size_t i = 0; i < a.rows(); ++i) {
    std::vector<std::pair<std::int32_t, double>> ea, eb;
    for (auto k = static_cast<std::size_t>(a.row_start[i]); k < static_cast<std::size_t>(a.row_start[i + 1]); ++k) {
      ea.emplace_back(a.column[k], a.value[k]);
      eb.emplace_back(col[k], val[k]);
    }
    std::sort(ea.begin(), ea.end());
    std::sort(eb.begin(), eb.end());
    ASSERT_EQ(ea, eb) << "row " << i;
    EXPECT_EQ(col[static_cast<std::size_t>(start[i])], static_cast<std::int32_t>(i));  // the diagonal first
  }
}

// Rows coupled to the far end (i with n - 1 - i) make every block's overflow
// reach to the last rows: more than 2 n values in all, so assign declines.
TEST(SymmetricCsr, RowsThatReachTooFarAreLeftToTheRowProduct) {
  const std::size_t n = 40000;
  PpeSystem a;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = n - 1 - i;
    if (j != i) {
      a.column.push_back(static_cast<std::int32_t>(j));
      a.value.push_back(-1.0);
    }
    a.column.push_back(static_cast<std::int32_t>(i));
    a.value.push_back(2.0);
    a.row_start.push_back(static_cast<std::int64_t>(a.column.size()));
  }
  SymmetricCsr s;
  EXPECT_FALSE(s.assign(a));
  EXPECT_TRUE(s.empty());
}

TEST(SymmetricCsr, AMatrixThatIsNotSymmetricIsRefused) {
  PpeSystem a = banded(100);
  // Row 50's coupling to row 51 becomes one to row 10: an entry below the
  // diagonal without its mirror above, and row 51's entry (51, 50) loses its own.
  for (auto k = static_cast<std::size_t>(a.row_start[50]); k < static_cast<std::size_t>(a.row_start[51]); ++k)
    if (a.column[k] == 51) a.column[k] = 10;
  SymmetricCsr s;
  try {
    s.assign(a);
    ADD_FAILURE() << "an asymmetric matrix was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not symmetric"), std::string::npos) << e.what();
  }
}

// assemble_ppe's upper-only form (for amg_hypre from kAmgUpperTriangleRows
// rows on) of an MPS Laplacian with walls and a free surface, on a lattice
// large enough for several blocks: the same matrix as its rows.
TEST(SymmetricCsr, AssembledUpperOnlyHoldsTheRowsMatrix) {
  constexpr int nx = 120;
  constexpr double l0 = 0.01;
  const test::LatticeTank t = test::lattice_tank(nx, l0);
  const auto nl = test::list_for(t.pos, 4.0 * l0);
  const auto c = square_lattice_constants(l0, 4.0 * l0);
  std::vector<double> src(t.pos.size());
  for (std::size_t i = 0; i < t.pos.size(); ++i) src[i] = 1000.0 * std::sin(0.3 * static_cast<double>(i));
  PpeSystem rows, once;
  std::vector<std::int32_t> ur, uo;
  assemble_ppe(nl, t.role, t.surface, src, c.n0, c.lambda0, rows, ur, 1e-3, {}, false);
  assemble_ppe(nl, t.role, t.surface, src, c.n0, c.lambda0, once, uo, 1e-3, {}, false, 0);
  ASSERT_FALSE(rows.upper_only);
  ASSERT_TRUE(once.upper_only);
  EXPECT_TRUE(once.column.empty());  // the rows are not kept beside it
  ASSERT_EQ(once.rows(), rows.rows());
  EXPECT_EQ(uo, ur);
  EXPECT_EQ(once.rhs, rows.rhs);
  EXPECT_EQ(once.row_particle, rows.row_particle);
  // The rows' matrix is symmetric to the bit (w(r_ij) = w(r_ji)): every
  // entry has its mirror with the same value.
  for (std::size_t i = 0; i < rows.rows(); ++i)
    for (auto k = static_cast<std::size_t>(rows.row_start[i]); k < static_cast<std::size_t>(rows.row_start[i + 1]); ++k) {
      const auto j = static_cast<std::size_t>(rows.column[k]);
      bool mirrored = false;
      for (auto m = static_cast<std::size_t>(rows.row_start[j]); m < static_cast<std::size_t>(rows.row_start[j + 1]); ++m)
        mirrored = mirrored || (rows.column[m] == static_cast<std::int32_t>(i) && rows.value[m] == rows.value[k]);
      ASSERT_TRUE(mirrored) << "entry (" << i << ", " << j << ")";
    }
  // The same triangle as one taken from the rows (the same entries in the
  // same order): equal products, bit for bit.
  SymmetricCsr from_rows;
  ASSERT_TRUE(from_rows.assign(rows));
  const std::vector<double> x = test_vector(rows.rows());
  std::vector<double> y1(rows.rows()), y2(rows.rows()), y3(rows.rows());
  once.upper.multiply(x.data(), y1.data());
  from_rows.multiply(x.data(), y2.data());
  EXPECT_EQ(std::memcmp(y1.data(), y2.data(), y1.size() * sizeof(double)), 0);
  EXPECT_EQ(once.upper.abs_row_sums(), from_rows.abs_row_sums());
  ppe_spmv(once, x, y3);  // the PPE's product takes either form
  EXPECT_EQ(y3, y1);
  // ~46 terms added in another order (rounding).
  EXPECT_LT(test::relative_max_difference(y1, row_product(rows, x)), 1e-12);
  // The solvers that read rows refuse it, naming the fix.
  for (const char* name : {"cg_ic", "cg_diag", "cholmod", "cg_ic_eigen"}) {
    auto solver = make_ppe_solver(name, 1e-8, 100);
    std::vector<double> p(once.rows(), 0.0);
    try {
      solver->solve(once, p);
      ADD_FAILURE() << name << " solved a system stored once";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("upper_triangle_from_rows"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace mpsfsi
