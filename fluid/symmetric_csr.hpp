// SymmetricCsr: a symmetric PPE matrix stored once, A = D + U + U^T with D its
// diagonal and U its strictly upper triangle, and the product y = A x on it.
//
// Why (issue 4, the loss from 25 000 to 10^6 particles): at 10^6 particles the
// PPE's matrix (46 entries per row, 12 bytes each: 540 MB) no longer fits any
// cache, and each of the three fine-level matrix passes per PCG iteration
// (the PCG's A p and the V-cycle's two residuals) streams it from memory.
// Stored once, a pass reads about half the bytes: row i gathers
// sum_{j>i} u_ij x_j and scatters u_ij x_i to y_j.
//
// The scatter makes rows depend on each other, so the rows are cut into
// blocks of a size that depends on the number of rows only. A block scatters
// to its own rows directly and to the rows after it into a buffer of its own
// (its overflow); a second pass adds each row's overflows in block order.
// Every y_i is then summed in the same order on any number of threads, and
// the product is the same to the bit on 1 and 2 threads, as pcg.cpp's
// reductions are. It differs from the row-by-row CSR product (ppe_spmv) only
// in the order of the additions.
//
// Filled either from a PpeSystem's rows (assign) or row by row while the
// system is assembled (reset, set_row_counts, allocate, fill_row, finish;
// assemble_ppe does this, so that the matrix is not read twice).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mpsfsi {

struct PpeSystem;

// Rows per block: n / 16 within these bounds. With particles sorted by cell
// a row of the dam break reaches about 3 000 rows ahead at 10^6 particles,
// and a block should be several times that so that most scatters stay in it
// (bench_fluid_ppe 700, session 8: blocks of 4 096 rows made the product 10 %
// faster than the CSR one, blocks of 16 384-65 536 rows 1.3x).
inline constexpr std::size_t kSymmetricMinBlockRows = 4096;
inline constexpr std::size_t kSymmetricMaxBlockRows = 65536;

class SymmetricCsr {
 public:
  // Takes D and U from a's rows (columns in any order, one diagonal entry
  // per row) and returns true; or returns false, and stays empty, when the
  // rows reach so far beyond their blocks that the overflow buffers would
  // hold more than 2 rows() values (rows far from sorted by position: the
  // CSR product is then the better one). a must be symmetric to the bit:
  // std::invalid_argument if the entries above the diagonal are not as many
  // as those below it (the values are the assembler's promise: the MPS
  // Laplacian's w(r_ij) = w(r_ji) to the bit, tests/fluid/symmetric_csr_test.cpp).
  bool assign(const PpeSystem& a);

  // Filling row by row: reset(n); for each row set_row_counts (its upper
  // entries inside its block and beyond it; rows in parallel); allocate();
  // fill_row for each row (in parallel); finish(), which returns assign's
  // result.
  void reset(std::size_t rows);
  std::size_t block_end(std::size_t row) const;  // one past the last row of row's block
  void set_row_counts(std::size_t row, std::int64_t inside, std::int64_t beyond) {
    split_[row] = inside;
    start_[row + 1] = beyond;
  }
  void allocate();
  // Row `row` of the full matrix (len entries, columns in any order).
  void fill_row(std::size_t row, const std::int32_t* col, const double* val, std::size_t len);
  bool finish();

  void clear() { *this = SymmetricCsr(); }
  std::size_t rows() const { return n_; }
  bool empty() const { return n_ == 0; }
  std::size_t upper_entries() const { return n_ == 0 ? 0 : static_cast<std::size_t>(start_[n_]); }
  // y = A x (y: rows() entries, not aliasing x). Blocks in parallel (OpenMP).
  void multiply(const double* x, double* y) const;
  // Each row's l1 norm sum_j |a_ij| (summed in the full row's order), which
  // the V-cycle's l1-Jacobi needs (fluid/amg_hierarchy.hpp).
  const std::vector<double>& abs_row_sums() const { return abs_sum_; }
  const std::vector<double>& diagonal() const { return diagonal_; }
  // The full matrix in compressed rows (for BoomerAMG's setup): row i holds
  // its diagonal, then its upper entries, then its lower ones (by row).
  void full_rows(std::vector<std::int64_t>& start, std::vector<std::int32_t>& column,
                 std::vector<double>& value) const;

 private:
  std::size_t block_rows_ = 1;
  std::size_t n_ = 0;
  std::vector<double> diagonal_;
  std::vector<double> abs_sum_;
  // Row i's upper entries: [start_[i], split_[i]) have columns in i's block,
  // [split_[i], start_[i + 1]) columns in later blocks.
  std::vector<std::int64_t> start_{0}, split_;
  std::vector<std::int32_t> column_;
  std::vector<double> value_;
  // Block b scatters beyond its rows into overflow_[offset_[b] + (j - end_b)]
  // for end_b <= j < reach_[b].
  std::vector<std::size_t> reach_, offset_;
  // For block b, the earlier blocks whose overflow reaches into it:
  // sources_[source_start_[b] .. source_start_[b + 1]), in increasing order.
  std::vector<std::size_t> source_start_, sources_;
  mutable std::vector<double> overflow_;
};

}  // namespace mpsfsi
