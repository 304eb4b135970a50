#include "fluid/symmetric_csr.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fluid/ppe_solver.hpp"

namespace mpsfsi {

void SymmetricCsr::reset(std::size_t rows) {
  n_ = rows;
  block_rows_ = std::clamp(rows / 16, kSymmetricMinBlockRows, kSymmetricMaxBlockRows);
  split_.assign(rows, 0);
  start_.assign(rows + 1, 0);
}

std::size_t SymmetricCsr::block_end(std::size_t row) const {
  return std::min(n_, (row / block_rows_ + 1) * block_rows_);
}

void SymmetricCsr::allocate() {
  for (std::size_t i = 0; i < n_; ++i) {
    const std::int64_t inside = split_[i], beyond = start_[i + 1];
    split_[i] = start_[i] + inside;
    start_[i + 1] = split_[i] + beyond;
  }
  const auto nnz = static_cast<std::size_t>(start_[n_]);
  column_.resize(nnz);
  value_.resize(nnz);
  diagonal_.resize(n_);
  abs_sum_.resize(n_);
}

void SymmetricCsr::fill_row(std::size_t i, const std::int32_t* col, const double* val, std::size_t len) {
  const std::size_t hi = block_end(i);
  std::int32_t* const row_col = column_.data() + start_[i];
  double* const row_val = value_.data() + start_[i];
  const auto n_in = static_cast<std::size_t>(split_[i] - start_[i]);
  double abs_sum = 0.0, d = 0.0;
  // Branch-free (the columns of a row come in cell order: which side of the
  // diagonal an entry lies on is a coin toss for the branch predictor): an
  // entry on or below the diagonal is written to a spare slot of this call.
  std::int32_t spare_col = 0;
  double spare_val = 0.0;
  std::size_t a = 0, b = 0;
  for (std::size_t k = 0; k < len; ++k) {
    const auto j = static_cast<std::size_t>(col[k]);
    const double v = val[k];
    abs_sum += std::abs(v);
    d += j == i ? v : 0.0;
    const bool above = j > i, inside = j < hi;
    const std::size_t at = inside ? a : n_in + b;
    *(above ? row_col + at : &spare_col) = col[k];
    *(above ? row_val + at : &spare_val) = v;
    a += above & inside;
    b += above & !inside;
  }
  diagonal_[i] = d;
  abs_sum_[i] = abs_sum;
}

void SymmetricCsr::full_rows(std::vector<std::int64_t>& start, std::vector<std::int32_t>& column,
                             std::vector<double>& value) const {
  const std::size_t n = n_;
  start.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) start[i + 1] = 1 + (start_[i + 1] - start_[i]);  // diagonal + upper
  for (std::size_t k = 0; k < column_.size(); ++k) ++start[static_cast<std::size_t>(column_[k]) + 1];  // lower
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  const auto nnz = static_cast<std::size_t>(start[n]);
  column.resize(nnz);
  value.resize(nnz);
  std::vector<std::int64_t> next(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto at = static_cast<std::size_t>(start[i]);
    column[at] = static_cast<std::int32_t>(i);
    value[at] = diagonal_[i];
    ++at;
    for (auto k = static_cast<std::size_t>(start_[i]); k < static_cast<std::size_t>(start_[i + 1]); ++k, ++at) {
      column[at] = column_[k];
      value[at] = value_[k];
    }
    next[i] = static_cast<std::int64_t>(at);
  }
  for (std::size_t i = 0; i < n; ++i)  // row i's upper entries are the lower ones of their rows, in row order
    for (auto k = static_cast<std::size_t>(start_[i]); k < static_cast<std::size_t>(start_[i + 1]); ++k) {
      const auto at = static_cast<std::size_t>(next[static_cast<std::size_t>(column_[k])]++);
      column[at] = static_cast<std::int32_t>(i);
      value[at] = value_[k];
    }
}

bool SymmetricCsr::finish() {
  const std::size_t n = n_, s = block_rows_;
  const std::size_t nb = (n + s - 1) / s;
  const auto nbi = static_cast<std::ptrdiff_t>(nb);
  // Each block's reach: one past the largest column its rows scatter to.
  reach_.assign(nb, 0);
#pragma omp parallel for schedule(static) if (nb > 1)
  for (std::ptrdiff_t bb = 0; bb < nbi; ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    const std::size_t lo = b * s, hi = std::min(n, lo + s);
    std::size_t reach = hi;
    for (auto k = static_cast<std::size_t>(split_[lo]); k < static_cast<std::size_t>(start_[hi]); ++k)
      reach = std::max(reach, static_cast<std::size_t>(column_[k]) + 1);  // (in-block entries are below hi)
    reach_[b] = reach;
  }
  offset_.assign(nb + 1, 0);
  for (std::size_t b = 0; b < nb; ++b) offset_[b + 1] = offset_[b] + (reach_[b] - std::min(n, (b + 1) * s));
  if (offset_[nb] > 2 * n) {  // too far from sorted: leave it to the CSR product
    clear();
    return false;
  }
  overflow_.assign(offset_[nb], 0.0);
  // The earlier blocks whose reach enters block b, in increasing order.
  source_start_.assign(nb + 1, 0);
  for (std::size_t c = 0; c < nb; ++c)
    for (std::size_t b = c + 1; b < nb && b * s < reach_[c]; ++b) ++source_start_[b + 1];
  for (std::size_t b = 0; b < nb; ++b) source_start_[b + 1] += source_start_[b];
  sources_.resize(source_start_[nb]);
  std::vector<std::size_t> fill(source_start_.begin(), source_start_.end() - 1);
  for (std::size_t c = 0; c < nb; ++c)
    for (std::size_t b = c + 1; b < nb && b * s < reach_[c]; ++b) sources_[fill[b]++] = c;
  return true;
}

bool SymmetricCsr::assign(const PpeSystem& a) {
  const std::size_t n = a.rows();
  reset(n);
  const auto ni = static_cast<std::ptrdiff_t>(n);
  std::int64_t lower = 0, upper = 0;
#pragma omp parallel for schedule(static) reduction(+ : lower, upper)
  for (std::ptrdiff_t ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const std::size_t hi = block_end(i);
    std::int64_t inside = 0, beyond = 0;
    for (auto k = static_cast<std::size_t>(a.row_start[i]); k < static_cast<std::size_t>(a.row_start[i + 1]); ++k) {
      const auto j = static_cast<std::size_t>(a.column[k]);
      lower += j < i;
      inside += (j > i) & (j < hi);
      beyond += j >= hi;
    }
    set_row_counts(i, inside, beyond);
    upper += inside + beyond;
  }
  if (lower != upper)
    throw std::invalid_argument("SymmetricCsr: the matrix is not symmetric (" + std::to_string(lower) +
                                " entries below the diagonal, " + std::to_string(upper) + " above)");
  allocate();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t ii = 0; ii < ni; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const auto lo = static_cast<std::size_t>(a.row_start[i]);
    fill_row(i, a.column.data() + lo, a.value.data() + lo, static_cast<std::size_t>(a.row_start[i + 1]) - lo);
  }
  return finish();
}

void SymmetricCsr::multiply(const double* __restrict x, double* __restrict y) const {
  const std::size_t n = n_, s = block_rows_;
  const std::size_t nb = reach_.size();
  const auto nbi = static_cast<std::ptrdiff_t>(nb);
  const std::int32_t* __restrict col = column_.data();
  const double* __restrict val = value_.data();
  double* __restrict over = overflow_.data();
  // Each block alone: its rows' gathers, and their scatters into y within
  // the block and into the block's overflow beyond it.
#pragma omp parallel for schedule(static) if (nb > 1)
  for (std::ptrdiff_t bb = 0; bb < nbi; ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    const std::size_t lo = b * s, hi = std::min(n, lo + s);
    double* __restrict ov = over + offset_[b];
    std::fill(y + lo, y + hi, 0.0);
    std::fill(ov, over + offset_[b + 1], 0.0);
    for (std::size_t i = lo; i < hi; ++i) {
      const double xi = x[i];
      // y[i] holds the scatters of the rows before i in the block.
      double s0 = y[i] + diagonal_[i] * xi, s1 = 0.0;
      const auto k1 = static_cast<std::size_t>(split_[i]), k2 = static_cast<std::size_t>(start_[i + 1]);
      auto k = static_cast<std::size_t>(start_[i]);
      for (; k + 2 <= k1; k += 2) {
        const auto j0 = static_cast<std::size_t>(col[k]), j1 = static_cast<std::size_t>(col[k + 1]);
        s0 += val[k] * x[j0];
        s1 += val[k + 1] * x[j1];
        y[j0] += val[k] * xi;
        y[j1] += val[k + 1] * xi;
      }
      for (; k < k1; ++k) {
        const auto j = static_cast<std::size_t>(col[k]);
        s0 += val[k] * x[j];
        y[j] += val[k] * xi;
      }
      for (; k < k2; ++k) {
        const auto j = static_cast<std::size_t>(col[k]);
        s1 += val[k] * x[j];
        ov[j - hi] += val[k] * xi;
      }
      y[i] = s0 + s1;
    }
  }
  // Each row's overflows from the blocks before it, in block order.
#pragma omp parallel for schedule(static) if (nb > 1)
  for (std::ptrdiff_t bb = 0; bb < nbi; ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    const std::size_t lo = b * s, hi = std::min(n, lo + s);
    for (std::size_t q = source_start_[b]; q < source_start_[b + 1]; ++q) {
      const std::size_t c = sources_[q];
      const std::size_t c_end = std::min(n, (c + 1) * s);
      const double* ov = over + offset_[c];
      const std::size_t from = std::max(lo, c_end), to = std::min(hi, reach_[c]);
      for (std::size_t j = from; j < to; ++j) y[j] += ov[j - c_end];
    }
  }
}

}  // namespace mpsfsi
