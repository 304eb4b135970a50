#include "solid/csr_rows.hpp"

#include <algorithm>
#include <cstdint>

namespace mpsfsi {

SparseMatrixD CsrRows::to_csc(std::span<const CsrRows> blocks, int cols) {
  const auto nb = static_cast<std::ptrdiff_t>(blocks.size());
  std::vector<int> first_row(blocks.size() + 1, 0);
  std::size_t nnz = 0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    first_row[b + 1] = first_row[b] + blocks[b].rows();
    nnz += blocks[b].inner_.size();
  }
  SparseMatrixD m(first_row.back(), cols);
  m.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  int* start = m.outerIndexPtr();
  int* row = m.innerIndexPtr();
  double* val = m.valuePtr();
  // Each block's entries per column, then each block's first place in every column: after
  // the earlier blocks' entries there, so that the rows stay in order.
  const auto ucols = static_cast<std::size_t>(cols);
  std::vector<std::vector<int>> next(blocks.size());
#pragma omp parallel for schedule(static, 1) if (nb > 1)
  for (std::ptrdiff_t b = 0; b < nb; ++b) {
    std::vector<int>& cnt = next[static_cast<std::size_t>(b)];
    cnt.assign(ucols, 0);
    for (int c : blocks[static_cast<std::size_t>(b)].inner_) ++cnt[static_cast<std::size_t>(c)];
  }
  start[0] = 0;
  for (std::size_t c = 0; c < ucols; ++c) {
    int at = start[c];
    for (std::vector<int>& cnt : next) {
      const int k = cnt[c];
      cnt[c] = at;
      at += k;
    }
    start[c + 1] = at;
  }
#pragma omp parallel for schedule(static, 1) if (nb > 1)
  for (std::ptrdiff_t b = 0; b < nb; ++b) {
    const CsrRows& blk = blocks[static_cast<std::size_t>(b)];
    std::vector<int>& put = next[static_cast<std::size_t>(b)];
    const int r0 = first_row[static_cast<std::size_t>(b)];
    for (int r = 0; r < blk.rows(); ++r)
      for (int p = blk.outer_[static_cast<std::size_t>(r)]; p < blk.outer_[static_cast<std::size_t>(r) + 1]; ++p) {
        const int q = put[static_cast<std::size_t>(blk.inner_[static_cast<std::size_t>(p)])]++;
        row[q] = r0 + r;
        val[q] = blk.value_[static_cast<std::size_t>(p)];
      }
  }
  return m;
}

}  // namespace mpsfsi
