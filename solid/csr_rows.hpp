// A sparse matrix written row by row (CSR) and handed over as the CSC SparseMatrixD that
// the solid's solvers take (solid/ghost_surface.cpp assembles its rows this way, a block
// of rows per thread).
#pragma once

#include <cstddef>
#include <span>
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
  int rows() const { return static_cast<int>(outer_.size()) - 1; }
  // The rows of all the blocks, one after the other, as CSC (cols columns). Rows need not
  // have sorted columns: the CSC built here (a counting sort by column, the blocks on
  // parallel threads) has sorted rows in every column.
  static SparseMatrixD to_csc(std::span<const CsrRows> blocks, int cols);
  SparseMatrixD to_csc(int cols) const { return to_csc(std::span<const CsrRows>(this, 1), cols); }

 private:
  std::vector<int> outer_, inner_;
  std::vector<double> value_;
};

}  // namespace mpsfsi
