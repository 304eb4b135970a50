// Unit tests of the ghost surfaces' two helpers: affine term lists (solid/affine_terms.hpp)
// and the row-by-row sparse matrix (solid/csr_rows.hpp).
#include <gtest/gtest.h>

#include "solid/affine_terms.hpp"
#include "solid/csr_rows.hpp"

namespace mpsfsi {
namespace {

TEST(AffineTerms, AddScalesAndCompactMergesEqualIndices) {
  // 2 (x3 + 1) + (−1)(x3 − 2 x1) − 0.5 = x3 + 2 x1 + 1.5.
  Affine a = Affine::unit(3);
  a.c = 1.0;
  Affine b = Affine::unit(3);
  b.terms.emplace_back(1, -2.0);
  Affine s = Affine::constant(-0.5);
  s.add(a, 2.0);
  s.add(b, -1.0);
  s.compact();
  ASSERT_EQ(s.terms.size(), 2u);
  EXPECT_EQ(s.terms[0].first, 1);
  EXPECT_DOUBLE_EQ(s.terms[0].second, 2.0);
  EXPECT_EQ(s.terms[1].first, 3);
  EXPECT_DOUBLE_EQ(s.terms[1].second, 1.0);
  EXPECT_DOUBLE_EQ(s.c, 1.5);
}

TEST(CsrRows, RowsInAnyColumnOrderGiveTheSortedCsc) {
  // [[0 5 1] [2 0 0] [0 3 4]] written with the columns of rows 0 and 2 out of order, and an
  // empty last row.
  CsrRows r(4, 8);
  r.put(2, 1.0); r.put(1, 5.0); r.end_row();
  r.put(0, 2.0); r.end_row();
  r.put(2, 4.0); r.put(1, 3.0); r.end_row();
  r.end_row();
  const SparseMatrixD m = r.to_csc(3);
  ASSERT_EQ(m.rows(), 4);
  ASSERT_EQ(m.cols(), 3);
  EXPECT_EQ(m.nonZeros(), 5);
  const double want[4][3] = {{0, 5, 1}, {2, 0, 0}, {0, 3, 4}, {0, 0, 0}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(m.coeff(i, j), want[i][j]) << i << ", " << j;
  for (int j = 0; j < 3; ++j)  // rows increase within each column (what the solvers need)
    for (int p = m.outerIndexPtr()[j] + 1; p < m.outerIndexPtr()[j + 1]; ++p)
      EXPECT_LT(m.innerIndexPtr()[p - 1], m.innerIndexPtr()[p]);
}

TEST(CsrRows, BlocksGiveTheirRowsInOrder) {
  // The ghost assembly writes a block of rows per thread: rows 0-1, 2-4 and 5 of
  // [[1 0] [0 2] [0 0] [3 0] [0 4] [5 6]], the second block with an empty row first and
  // its columns unsorted, converted together (on parallel threads).
  std::vector<CsrRows> blocks{CsrRows(2, 2), CsrRows(3, 2), CsrRows(1, 2)};
  blocks[0].put(0, 1.0); blocks[0].end_row();
  blocks[0].put(1, 2.0); blocks[0].end_row();
  blocks[1].end_row();
  blocks[1].put(0, 3.0); blocks[1].end_row();
  blocks[1].put(1, 4.0); blocks[1].end_row();
  blocks[2].put(1, 6.0); blocks[2].put(0, 5.0); blocks[2].end_row();
  const SparseMatrixD m = CsrRows::to_csc(blocks, 2);
  ASSERT_EQ(m.rows(), 6);
  ASSERT_EQ(m.nonZeros(), 6);
  const double want[6][2] = {{1, 0}, {0, 2}, {0, 0}, {3, 0}, {0, 4}, {5, 6}};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_EQ(m.coeff(i, j), want[i][j]) << i << ", " << j;
  // Rows sorted within each column (the solvers and the band factorisations rely on it).
  for (int c = 0; c < 2; ++c)
    for (int p = m.outerIndexPtr()[c] + 1; p < m.outerIndexPtr()[c + 1]; ++p)
      EXPECT_LT(m.innerIndexPtr()[p - 1], m.innerIndexPtr()[p]);
}

}  // namespace
}  // namespace mpsfsi
