#include "fluid/amg_hierarchy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "fluid/csr_row.hpp"

namespace mpsfsi {

namespace {

// A pass runs in parallel only with more than this many entries (matrix
// entries, or rows for a vector pass); smaller ones run as a plain loop. A
// parallel region costs 1-2 us even when its if clause keeps it on one
// thread: with `omp parallel for if (rows > 4096)` the cycle's levels 1-7
// (1 325 rows and fewer) took 150-190 us of a 750-850 us cycle on the
// 24 444-particle dam break (session 7).
constexpr std::size_t kParallelWork = 16384;

// f(i) for the rows i in [0, n): in parallel (static schedule) if work > kParallelWork.
template <class F>
void for_rows(std::size_t n, std::size_t work, F&& f) {
  if (work > kParallelWork) {
    const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < m; ++i) f(static_cast<std::size_t>(i));
  } else {
    for (std::size_t i = 0; i < n; ++i) f(i);
  }
}
// The coarsest level is solved densely (n^2 doubles): meant for BoomerAMG's
// coarsest level of at most 9 rows; a larger one means the coarsening stalled.
constexpr std::size_t kMaxDenseRows = 3000;

// res = b - A x for rows [0, n) of a CSR matrix (row starts of type I).
// With out_map, row i's residual goes to res[out_map[i]] instead.
template <class I>
void residual(std::size_t rows, const I* start, const std::int32_t* col, const double* val, const double* b,
              const double* x, double* res, const std::int32_t* out_map = nullptr) {
  for_rows(rows, static_cast<std::size_t>(start[rows] - start[0]), [&](std::size_t i) {
    const double r = b[i] - csr_row_dot(static_cast<std::size_t>(start[i]), static_cast<std::size_t>(start[i + 1]),
                                        col, val, x);
    res[out_map ? static_cast<std::size_t>(out_map[i]) : i] = r;
  });
}

// y = M v (overwrite) or y += M v (add) for an AmgCsr M. With a row map,
// y has map.size() entries and y_i takes row map[i] of M.
void multiply(const AmgCsr& m, const double* v, double* y, bool add, std::span<const std::int32_t> map = {}) {
  const std::size_t n = map.empty() ? m.rows : map.size();
  for_rows(n, std::max(n, m.column.size()), [&](std::size_t i) {
    const std::size_t row = map.empty() ? i : static_cast<std::size_t>(map[i]);
    const double s = csr_row_dot(static_cast<std::size_t>(m.start[row]), static_cast<std::size_t>(m.start[row + 1]),
                                 m.column.data(), m.value.data(), v);
    y[i] = add ? y[i] + s : s;
  });
}

// omega / sum_j |a_ij| per row, rows in parallel, the sums from row_sum(i);
// throws naming the first bad row.
template <class F>
void inverse_l1(std::size_t rows, F&& row_sum, double omega, const std::string& what, std::vector<double>& d) {
  d.resize(rows);
  const auto n = static_cast<std::ptrdiff_t>(rows);
  std::ptrdiff_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (rows > kParallelWork)
  for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const double s = row_sum(i);
    if (!(s > 0.0) || !std::isfinite(s)) bad = std::min(bad, ii);
    d[i] = omega / s;
  }
  if (bad < n)
    throw std::runtime_error("AmgHierarchy: row " + std::to_string(bad) + " of " + what + " is zero or not finite");
}

template <class I>
void inverse_l1(std::size_t rows, const I* start, const double* val, double omega, const std::string& what,
                std::vector<double>& d) {
  inverse_l1(
      rows,
      [&](std::size_t i) {
        double s = 0.0;
        for (auto k = static_cast<std::size_t>(start[i]); k < static_cast<std::size_t>(start[i + 1]); ++k)
          s += std::abs(val[k]);
        return s;
      },
      omega, what, d);
}

AmgCsr transpose(const AmgCsr& p) {
  AmgCsr t;
  t.rows = p.cols;
  t.cols = p.rows;
  t.start.assign(t.rows + 1, 0);
  for (std::int32_t c : p.column) ++t.start[static_cast<std::size_t>(c) + 1];
  for (std::size_t i = 0; i < t.rows; ++i) t.start[i + 1] += t.start[i];
  t.column.resize(p.column.size());
  t.value.resize(p.value.size());
  std::vector<std::int32_t> next(t.start.begin(), t.start.end() - 1);
  for (std::size_t i = 0; i < p.rows; ++i)
    for (auto k = static_cast<std::size_t>(p.start[i]); k < static_cast<std::size_t>(p.start[i + 1]); ++k) {
      const auto at = static_cast<std::size_t>(next[static_cast<std::size_t>(p.column[k])]++);
      t.column[at] = static_cast<std::int32_t>(i);
      t.value[at] = p.value[k];
    }
  return t;
}

void check_csr(const AmgCsr& m, std::size_t rows, std::size_t cols, const std::string& what) {
  if (m.rows != rows || m.cols != cols || m.start.size() != rows + 1 || m.start.front() != 0 ||
      static_cast<std::size_t>(m.start.back()) != m.column.size() || m.column.size() != m.value.size())
    throw std::invalid_argument("AmgHierarchy: " + what + " has the wrong size");
  for (std::size_t i = 0; i < rows; ++i)
    if (m.start[i + 1] < m.start[i]) throw std::invalid_argument("AmgHierarchy: " + what + " row starts decrease");
  for (std::int32_t c : m.column)
    if (c < 0 || static_cast<std::size_t>(c) >= cols)
      throw std::invalid_argument("AmgHierarchy: " + what + " has a column out of range");
}

// Dense lower Cholesky factor (row-major n x n) of a sparse SPD matrix given
// by its rows; false if a pivot is not positive.
template <class I>
bool dense_cholesky(std::size_t n, const I* start, const std::int32_t* col, const double* val,
                    std::vector<double>& l) {
  l.assign(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (auto k = static_cast<std::size_t>(start[i]); k < static_cast<std::size_t>(start[i + 1]); ++k)
      l[i * n + static_cast<std::size_t>(col[k])] += val[k];
  for (std::size_t j = 0; j < n; ++j) {
    double d = l[j * n + j];
    for (std::size_t k = 0; k < j; ++k) d -= l[j * n + k] * l[j * n + k];
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    d = std::sqrt(d);
    l[j * n + j] = d;
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = l[i * n + j];
      for (std::size_t k = 0; k < j; ++k) s -= l[i * n + k] * l[j * n + k];
      l[i * n + j] = s / d;
    }
  }
  for (std::size_t i = 0; i < n; ++i)  // keep the lower triangle only
    for (std::size_t j = i + 1; j < n; ++j) l[i * n + j] = 0.0;
  return true;
}

}  // namespace

AmgHierarchy::AmgHierarchy(double relax_weight, AmgCycle cycle) : omega_(relax_weight), cycle_(cycle) {
  if (!(relax_weight > 0.0 && relax_weight < 2.0))
    throw std::invalid_argument("AmgHierarchy: the relaxation weight " + std::to_string(relax_weight) +
                                " is outside (0, 2), where the l1-Jacobi sweep converges");
}

void AmgHierarchy::set(std::vector<AmgCsr> coarse, std::vector<AmgCsr> interpolation, std::size_t fine_rows) {
  if (coarse.size() != interpolation.size())
    throw std::invalid_argument("AmgHierarchy: one interpolation per coarse level is needed");
  std::size_t rows = fine_rows;
  for (std::size_t k = 0; k < coarse.size(); ++k) {
    check_csr(interpolation[k], rows, coarse[k].rows, "interpolation to level " + std::to_string(k));
    check_csr(coarse[k], coarse[k].rows, coarse[k].rows, "operator of level " + std::to_string(k + 1));
    rows = coarse[k].rows;
  }
  fine_rows_ = fine_rows;
  coarse_ = std::move(coarse);
  interpolation_ = std::move(interpolation);
  restriction_.clear();
  for (const AmgCsr& p : interpolation_) restriction_.push_back(transpose(p));
  const std::size_t nl = levels();
  inv_l1_.assign(nl, {});
  for (std::size_t l = 1; l + 1 < nl; ++l) {
    const AmgCsr& a = coarse_[l - 1];
    inverse_l1(a.rows, a.start.data(), a.value.data(), omega_, "the operator of level " + std::to_string(l),
               inv_l1_[l]);
  }
  b_.assign(nl, {});
  x_.assign(nl, {});
  res_.assign(nl, {});
  for (std::size_t l = 0; l < nl; ++l) {
    const std::size_t n = l == 0 ? fine_rows_ : coarse_[l - 1].rows;
    b_[l].assign(n, 0.0);
    x_[l].assign(n, 0.0);
    if (l + 1 < nl) res_[l].assign(n, 0.0);
  }
  dense_.clear();
  dense_n_ = 0;
  if (nl > 1) {
    const AmgCsr& c = coarse_.back();
    if (c.rows > kMaxDenseRows)
      throw std::runtime_error("AmgHierarchy: the coarsest level has " + std::to_string(c.rows) +
                               " rows, too many for its dense solve (the coarsening stalled)");
    if (!dense_cholesky(c.rows, c.start.data(), c.column.data(), c.value.data(), dense_))
      throw std::runtime_error("AmgHierarchy: the coarsest operator (" + std::to_string(c.rows) +
                               " rows) is not positive definite");
    dense_n_ = c.rows;
  }
}

void AmgHierarchy::set_fine(const PpeSystem& a0, std::span<const std::int32_t> map) {
  if (x_.empty()) throw std::logic_error("AmgHierarchy: set_fine before set");
  if (map.empty()) {
    if (a0.rows() != fine_rows_) throw std::invalid_argument("AmgHierarchy: the fine matrix has the wrong size");
    map_.clear();
  } else {
    if (map.size() != a0.rows()) throw std::invalid_argument("AmgHierarchy: the map needs one entry per row");
    for (std::size_t i = 0; i < map.size(); ++i)
      if (map[i] < 0 || static_cast<std::size_t>(map[i]) >= fine_rows_ || (i > 0 && map[i] <= map[i - 1]))
        throw std::invalid_argument("AmgHierarchy: the map must increase within the hierarchy's rows");
    map_.assign(map.begin(), map.end());
    // Zero once per map: each cycle writes the mapped rows only (all of
    // them), so the rows without an entry stay zero.
    res_mapped_.assign(fine_rows_, 0.0);
  }
  x_[0].resize(a0.rows());
  if (levels() > 1) res_[0].resize(a0.rows());
  if (levels() == 1) {
    if (a0.upper_only)
      throw std::logic_error("AmgHierarchy: a single-level hierarchy needs the fine matrix in rows (not upper_only)");
    if (a0.rows() > kMaxDenseRows)
      throw std::runtime_error("AmgHierarchy: a single-level hierarchy for " + std::to_string(a0.rows()) +
                               " rows (the dense solve is for small systems)");
    if (!dense_cholesky(a0.rows(), a0.row_start.data(), a0.column.data(), a0.value.data(), dense_))
      throw std::runtime_error("AmgHierarchy: the matrix is not positive definite");
    dense_n_ = a0.rows();
    return;
  }
  // The matrix stored once, when the assembly filled it (fluid/symmetric_csr.hpp):
  // its products read half the bytes, and it holds the l1 norms.
  if (a0.upper_only) {
    const std::vector<double>& sums = a0.upper.abs_row_sums();
    inverse_l1(a0.rows(), [&](std::size_t i) { return sums[i]; }, omega_, "the fine matrix", inv_l1_[0]);
    ax_.resize(a0.rows());
  } else {
    inverse_l1(a0.rows(), a0.row_start.data(), a0.value.data(), omega_, "the fine matrix", inv_l1_[0]);
  }
}

// res = b - A_0 x for the fine matrix (with out_map: row i into res[out_map[i]]).
void AmgHierarchy::fine_residual(const PpeSystem& a0, const double* b, const double* x, double* res,
                                 const std::int32_t* out_map) const {
  if (!a0.upper_only) {
    residual(a0.rows(), a0.row_start.data(), a0.column.data(), a0.value.data(), b, x, res, out_map);
    return;
  }
  a0.upper.multiply(x, ax_.data());
  const double* ax = ax_.data();
  const std::size_t n = a0.rows();
  for_rows(n, n, [&](std::size_t i) { res[out_map ? static_cast<std::size_t>(out_map[i]) : i] = b[i] - ax[i]; });
}

// Level l's operator applied as res = b - A x (level 0: the system's matrix).
void AmgHierarchy::residual_of(std::size_t l, const PpeSystem& a0, const double* b, const double* x, double* res) const {
  if (l == 0) {
    fine_residual(a0, b, x, res);
  } else {
    const AmgCsr& a = coarse_[l - 1];
    residual(a.rows, a.start.data(), a.column.data(), a.value.data(), b, x, res);
  }
}

// Down: x_l = D_l^{-1} b_l, res_l = b_l - A_l x_l, b_{l+1} = P_l^T res_l.
void AmgHierarchy::smooth_down(std::size_t l, const PpeSystem& a0, const double* b) const {
  const double* d = inv_l1_[l].data();
  double* x = x_[l].data();
  const std::size_t n = x_[l].size();
  for_rows(n, n, [&](std::size_t i) { x[i] = d[i] * b[i]; });
  if (l == 0 && !map_.empty()) {
    // The residual straight into the hierarchy's numbering (set_fine keeps
    // the rows without an entry at zero), then restricted from there.
    fine_residual(a0, b, x, res_mapped_.data(), map_.data());
    multiply(restriction_[0], res_mapped_.data(), b_[1].data(), false);
    return;
  }
  residual_of(l, a0, b, x, res_[l].data());
  multiply(restriction_[l], res_[l].data(), b_[l + 1].data(), false);
}

// Up: x_l += P_l x_{l+1}, then out = x_l + D_l^{-1} (b_l - A_l x_l).
void AmgHierarchy::smooth_up(std::size_t l, const PpeSystem& a0, const double* b, double* out) const {
  // x_l += P_l x_{l+1} (level 0 with a map: on the mapped rows of P_0).
  multiply(interpolation_[l], x_[l + 1].data(), x_[l].data(), true,
           l == 0 ? std::span<const std::int32_t>(map_) : std::span<const std::int32_t>());
  const double* x = x_[l].data();
  double* res = res_[l].data();
  residual_of(l, a0, b, x, res);
  const double* d = inv_l1_[l].data();
  const std::size_t n = x_[l].size();
  for_rows(n, n, [&](std::size_t i) { out[i] = x[i] + d[i] * res[i]; });
}

void AmgHierarchy::solve_coarsest() const {
  const std::size_t n = dense_n_;
  std::vector<double>& x = x_.back();
  const std::vector<double>& b = b_.back();
  for (std::size_t i = 0; i < n; ++i) {  // L y = b
    double s = b[i];
    for (std::size_t k = 0; k < i; ++k) s -= dense_[i * n + k] * x[k];
    x[i] = s / dense_[i * n + i];
  }
  for (std::size_t i = n; i-- > 0;) {  // L^T x = y
    double s = x[i];
    for (std::size_t k = i + 1; k < n; ++k) s -= dense_[k * n + i] * x[k];
    x[i] = s / dense_[i * n + i];
  }
}

void AmgHierarchy::apply(const PpeSystem& a0, const std::vector<double>& r, std::vector<double>& z) const {
  const std::size_t n = map_.empty() ? fine_rows_ : map_.size();
  if (r.size() != n || a0.rows() != n)
    throw std::invalid_argument("AmgHierarchy: the vector or the fine matrix does not match set_fine");
  z.resize(n);
  const std::size_t nl = levels();
  if (nl == 1) {
    b_[0] = r;
    solve_coarsest();
    z = x_[0];
    return;
  }
  if (cycle_ == AmgCycle::additive_fine) {
    apply_additive_fine(a0, r, z);
    return;
  }
  // Level 0 reads r and writes z directly; level l > 0 works in b_[l], x_[l].
  smooth_down(0, a0, r.data());
  coarse_cycle(1, a0);
  smooth_up(0, a0, r.data(), z.data());
}

// The V-cycle on levels from .. L-1 for b_[from], its result in x_[from].
void AmgHierarchy::coarse_cycle(std::size_t from, const PpeSystem& a0) const {
  const std::size_t nl = levels();
  for (std::size_t l = from; l + 1 < nl; ++l) smooth_down(l, a0, b_[l].data());
  solve_coarsest();
  for (std::size_t l = nl - 1; l-- > from;) {
    smooth_up(l, a0, b_[l].data(), res_[l].data());  // out in res_[l] (free after the residual pass)
    std::swap(x_[l], res_[l]);
  }
}

// z = D_0^{-1} r + P_0 V_1(P_0^T r) (AmgCycle::additive_fine): the fine
// matrix is not read.
void AmgHierarchy::apply_additive_fine(const PpeSystem& a0, const std::vector<double>& r,
                                       std::vector<double>& z) const {
  const std::size_t n = z.size();
  if (map_.empty()) {
    multiply(restriction_[0], r.data(), b_[1].data(), false);
  } else {
    // r into the hierarchy's numbering (set_fine keeps the rows without an
    // entry at zero), then restricted from there.
    double* rm = res_mapped_.data();
    const std::int32_t* map = map_.data();
    for_rows(n, n, [&](std::size_t i) { rm[static_cast<std::size_t>(map[i])] = r[i]; });
    multiply(restriction_[0], rm, b_[1].data(), false);
  }
  coarse_cycle(1, a0);
  // z_i = r_i / D_i + (P_0 x_1)_i in one pass (with a map: row map[i] of P_0).
  const AmgCsr& p = interpolation_[0];
  const double* d = inv_l1_[0].data();
  const double* x1 = x_[1].data();
  double* out = z.data();
  for_rows(n, std::max(n, p.column.size()), [&](std::size_t i) {
    const std::size_t row = map_.empty() ? i : static_cast<std::size_t>(map_[i]);
    out[i] = d[i] * r[i] + csr_row_dot(static_cast<std::size_t>(p.start[row]), static_cast<std::size_t>(p.start[row + 1]),
                                       p.column.data(), p.value.data(), x1);
  });
}

}  // namespace mpsfsi
