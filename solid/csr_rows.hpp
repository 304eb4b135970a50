// A sparse matrix written row by row (CSR) and handed over as the CSC SparseMatrixD that
// the solid's solvers take (solid/ghost_surface.cpp assembles its rows this way).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "solid/spring_system.hpp"

namespace mpsfsi {

class CsrRows {
 public:
  CsrRows(int rows, std::size_t nnz_hint) {
    outer_.reserve(static_cast<std::size_t>(rows) + 1);
    outer_.push_back(0);
    inner_.reserve(nnz_hint);
    value_.reserve(nnz_hint);
  }
  void put(int col, double v) { inner_.push_back(col); value_.push_back(v); }
  void end_row() { outer_.push_back(static_cast<int>(inner_.size())); }
  // The rows of `b` after these.
  void append(const CsrRows& b) {
    const int base = outer_.back();
    for (std::size_t r = 1; r < b.outer_.size(); ++r) outer_.push_back(base + b.outer_[r]);
    inner_.insert(inner_.end(), b.inner_.begin(), b.inner_.end());
    value_.insert(value_.end(), b.value_.begin(), b.value_.end());
  }
  // Rows need not have sorted columns: the CSC built here (a counting sort by column)
  // has sorted rows in every column.
  SparseMatrixD to_csc(int cols) const {
    const int nrows = static_cast<int>(outer_.size()) - 1;
    SparseMatrixD m(nrows, cols);
    m.resizeNonZeros(static_cast<Eigen::Index>(inner_.size()));
    int* start = m.outerIndexPtr();
    std::fill(start, start + cols + 1, 0);
    for (int c : inner_) ++start[c + 1];
    for (int c = 0; c < cols; ++c) start[c + 1] += start[c];
    std::vector<int> next(start, start + cols);
    int* row = m.innerIndexPtr();
    double* val = m.valuePtr();
    for (int r = 0; r < nrows; ++r)
      for (int p = outer_[static_cast<std::size_t>(r)]; p < outer_[static_cast<std::size_t>(r) + 1]; ++p) {
        const int q = next[static_cast<std::size_t>(inner_[static_cast<std::size_t>(p)])]++;
        row[q] = r;
        val[q] = value_[static_cast<std::size_t>(p)];
      }
    return m;
  }

 private:
  std::vector<int> outer_, inner_;
  std::vector<double> value_;
};

}  // namespace mpsfsi
