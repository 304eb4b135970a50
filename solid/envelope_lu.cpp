#include "solid/envelope_lu.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "solid/blas_threads.hpp"
#include "solid/permuted_entries.hpp"

extern "C" {
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc, std::size_t, std::size_t);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m, const int* n,
            const double* alpha, const double* a, const int* lda, double* b, const int* ldb, std::size_t, std::size_t,
            std::size_t, std::size_t);
}

namespace mpsfsi {

namespace {
// C −= A B, C m x n, A m x k, B k x n, all column-major with leading dimension ld.
void gemm_minus(int m, int n, int k, const double* a, const double* b, double* c, int ld) {
  if (m <= 0 || n <= 0 || k <= 0) return;
  const double minus_one = -1.0, one = 1.0;
  dgemm_("N", "N", &m, &n, &k, &minus_one, a, &ld, b, &ld, &one, c, &ld, 1, 1);
}
// B := L⁻¹ B, L m x m unit lower triangular, B m x n, leading dimension ld.
void trsm_unit_lower(int m, int n, const double* l, double* b, int ld) {
  if (m <= 0 || n <= 0) return;
  const double one = 1.0;
  dtrsm_("L", "L", "N", "U", &m, &n, &one, l, &ld, b, &ld, 1, 1, 1, 1);
}
// The runs [begin, end) of indices k in [from, to) with in(k), runs less than kGap apart
// joined (the entries between are zero; multiplying them costs less than a BLAS call).
template <class In>
void runs_of(int from, int to, In in, std::vector<std::pair<int, int>>& out) {
  constexpr int kGap = 8;
  out.clear();
  for (int k = from; k < to; ++k) {
    if (!in(k)) continue;
    if (!out.empty() && k - out.back().second < kGap) out.back().second = k + 1;
    else out.emplace_back(k, k + 1);
  }
}
// The first 8 cache lines of a column of the band, ahead of its turn in the solves: the
// hardware prefetcher follows a column once it has started, but not the jump to the next
// one (the band's columns are 7.5 KB apart, their entries about 2.4 KB). Two columns
// ahead, the solve of the ghost cantilever at 4257 particles took 0.0058-0.0084 s against
// 0.0077-0.0106 s without (5 alternated runs, best of 10 solves each).
inline void prefetch_start(const double* p) {
  const auto* c = reinterpret_cast<const char*>(p);
  for (int q = 0; q < 8; ++q) __builtin_prefetch(c + 64 * q);
}
// Leaves of the panel's recursion: columns factorised one at a time.
constexpr int kLeaf = 8;
}  // namespace

Envelope envelope_of(const SparseMatrixD& A, std::span<const int> perm) {
  if (A.rows() != A.cols() || static_cast<std::size_t>(A.rows()) != perm.size())
    throw std::logic_error("envelope: A must be square with one perm entry per row");
  const std::vector<int> pos = positions(perm);
  const int n = static_cast<int>(A.rows());
  Envelope e;
  e.first.resize(static_cast<std::size_t>(n));
  e.top.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) e.first[static_cast<std::size_t>(k)] = e.top[static_cast<std::size_t>(k)] = k;
  // Raw arrays: through references into the two vectors this loop took 5x as long.
  int* first = e.first.data();
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  for (int c = 0; c < n; ++c) {
    const int pc = pos[static_cast<std::size_t>(c)];
    int t = pc;
    const int end = A.isCompressed() ? outer[c + 1] : outer[c] + A.innerNonZeroPtr()[c];
    for (int q = outer[c]; q < end; ++q) {
      const int pr = pos[static_cast<std::size_t>(inner[q])];
      if (pc < first[pr]) first[pr] = pc;
      t = std::min(t, pr);
    }
    e.top[static_cast<std::size_t>(pc)] = t;
  }
  // Pivot k updates r_k = #{i > k : first_i ≤ k} rows and c_k = #{j > k : top_j ≤ k}
  // columns: 2 r_k c_k flops. Row i counts for k in [first_i, i): difference arrays.
  std::vector<int> dr(static_cast<std::size_t>(n) + 1, 0), dc(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) {
    const int f = e.first[static_cast<std::size_t>(i)], t = e.top[static_cast<std::size_t>(i)];
    e.bw.lower = std::max(e.bw.lower, i - f);
    e.bw.upper = std::max(e.bw.upper, i - t);
    ++dr[static_cast<std::size_t>(f)];
    --dr[static_cast<std::size_t>(i)];
    ++dc[static_cast<std::size_t>(t)];
    --dc[static_cast<std::size_t>(i)];
  }
  long r = 0, c = 0;
  for (int k = 0; k < n; ++k) {
    r += dr[static_cast<std::size_t>(k)];
    c += dc[static_cast<std::size_t>(k)];
    e.flops += 2.0 * static_cast<double>(r) * static_cast<double>(c);
  }
  return e;
}

bool EnvelopeLU::factorize(const SparseMatrixD& A, std::span<const int> perm, const Envelope& env) {
  if (A.rows() != A.cols() || static_cast<std::size_t>(A.rows()) != perm.size() ||
      env.first.size() != perm.size() || env.top.size() != perm.size())
    throw std::logic_error("envelope LU: A must be square, with one perm and envelope entry per row");
  n_ = static_cast<int>(A.rows());
  kl_ = env.bw.lower + kPanel;
  ku_ = env.bw.upper + kPanel;
  ld_ = kl_ + ku_ + 1;
  ab_ = storage_.zeroed(static_cast<std::size_t>(ld_) * static_cast<std::size_t>(n_));
  perm_.assign(perm.begin(), perm.end());
  first_ = env.first;
  top_ = env.top;
  // L's column j ends at the last row i with first_i ≤ j (non-decreasing in j).
  last_.resize(static_cast<std::size_t>(n_));
  for (int j = 0; j < n_; ++j) last_[static_cast<std::size_t>(j)] = j;
  for (int i = 0; i < n_; ++i) {
    int& l = last_[static_cast<std::size_t>(first_[static_cast<std::size_t>(i)])];
    l = std::max(l, i);
  }
  for (int j = 1; j < n_; ++j)
    last_[static_cast<std::size_t>(j)] = std::max(last_[static_cast<std::size_t>(j)], last_[static_cast<std::size_t>(j) - 1]);
  const std::vector<int> pos = positions(perm);
  const bool inside = scatter_permuted(A, pos, [&](int, int, int pr, int pc, double v) {
    if (pc < first_[static_cast<std::size_t>(pr)] || pr < top_[static_cast<std::size_t>(pc)]) return false;
    at(pr, pc) += v;
    return true;
  });
  if (!inside) throw std::logic_error("envelope LU: an entry lies outside the given envelope");
  y_.assign(static_cast<std::size_t>(n_), 0.0);
  double amax = 0.0;
  for (int c = 0; c < n_; ++c)
    for (SparseMatrixD::InnerIterator it(A, c); it; ++it) amax = std::max(amax, std::abs(it.value()));
  growth_ = 0.0;
  if (n_ == 0) return true;
  // Lookahead: while thread 0 brings the next panel's columns up to date and factorises
  // that panel, the team updates the rest of the trailing columns, in chunks of at most
  // kChunk columns taken in turn. Each BLAS call then runs on one thread: on the 2-core
  // machine OpenBLAS's own two threads gained little on these shapes (its 2-thread dgemm
  // of 300 x 300 x 64 ran 1.2x its 1-thread one), and the panels, the dtrsm and the small
  // calls of the envelope's far rows and columns, half the time, gained nothing from it.
  const int team = omp_in_parallel() || !lookahead_ ? 1 : std::max(1, omp_get_max_threads());
  std::optional<SingleThreadedBlas> one_thread_blas;
  if (team > 1) one_thread_blas.emplace();
  double lmax = 1.0, umax = 0.0;  // L's unit diagonal
  if (!panel(0, std::min(kPanel, n_))) {
    growth_ = std::numeric_limits<double>::infinity();
    return false;
  }
  panel_maxima(0, std::min(kPanel, n_), lmax, umax);
  std::vector<std::pair<int, int>> rows, cols, head, tail;
  for (int k0 = 0; k0 < n_; k0 += kPanel) {
    const int k1 = std::min(k0 + kPanel, n_), k2 = std::min(k1 + kPanel, n_);
    // The panel's rows reach down to the last row of L's column k1 − 1.
    const int rows_end = std::max(k1, last_[static_cast<std::size_t>(k1) - 1] + 1);
    runs_of(k1, rows_end, [&](int i) { return first_[static_cast<std::size_t>(i)] < k1; }, rows);
    runs_of(k1, std::min(n_, k1 + env.bw.upper), [&](int j) { return top_[static_cast<std::size_t>(j)] < k1; }, cols);
    // The columns of the next panel (head) and the others (tail, in chunks).
    head.clear();
    tail.clear();
    for (const auto& [c0, c1] : cols) {
      if (c0 < k2) head.emplace_back(c0, std::min(c1, k2));
      for (int c = std::max(c0, k2); c < c1; c += kChunk) tail.emplace_back(c, std::min(c1, c + kChunk));
    }
    std::atomic<std::size_t> next_chunk{0};
    bool next_ok = true;
#pragma omp parallel num_threads(team) if (team > 1)
    {
      double lm = 1.0, um = 0.0;
      if (omp_get_thread_num() == 0) {
        for (const auto& c : head) update_columns(k0, k1, c, rows, um);
        if (k1 < n_) {
          next_ok = panel(k1, k2);
          if (next_ok) panel_maxima(k1, k2, lm, um);
        }
      }
      for (std::size_t q; (q = next_chunk.fetch_add(1)) < tail.size();) update_columns(k0, k1, tail[q], rows, um);
#pragma omp critical(mpsfsi_envelope_lu_maxima)
      {
        lmax = std::max(lmax, lm);
        umax = std::max(umax, um);
      }
    }
    growth_ = amax > 0.0 ? lmax * umax / amax : 0.0;
    if (!next_ok) growth_ = std::numeric_limits<double>::infinity();
    if (!(growth_ <= kMaxGrowth)) return false;
  }
  return true;
}

// The update of the columns [c.first, c.second) from the panel [k0, k1): their rows of U
// (dtrsm), the trailing rows below (dgemm over the runs `rows`), and their largest entry
// of U into umax.
void EnvelopeLU::update_columns(int k0, int k1, std::pair<int, int> c, std::span<const std::pair<int, int>> rows,
                                double& umax) {
  const int lda = ld_ - 1, w = k1 - k0;
  const auto [c0, c1] = c;
  trsm_unit_lower(w, c1 - c0, &at(k0, k0), &at(k0, c0), lda);
  for (const auto& [r0, r1] : rows) gemm_minus(r1 - r0, c1 - c0, w, &at(r0, k0), &at(k0, c0), &at(r0, c0), lda);
  for (int j = c0; j < c1; ++j)
    for (int i = std::max(k0, top_[static_cast<std::size_t>(j)]); i < k1; ++i) umax = std::max(umax, std::abs(at(i, j)));
}

// The largest entries of the panel [k0, k1)'s columns of L and of its diagonal block of U
// (final once the panel is factorised).
void EnvelopeLU::panel_maxima(int k0, int k1, double& lmax, double& umax) const {
  for (int j = k0; j < k1; ++j) {
    for (int i = j + 1; i <= last_[static_cast<std::size_t>(j)]; ++i) lmax = std::max(lmax, std::abs(at(i, j)));
    for (int i = std::max(k0, top_[static_cast<std::size_t>(j)]); i <= j; ++i) umax = std::max(umax, std::abs(at(i, j)));
  }
}

// LU of the columns [a, b) of a panel, down to the last row of L's column b − 1: halves
// joined by the update of the right one from the left (dtrsm for its rows of U, dgemm
// below, down to the last row of L's column m − 1).
bool EnvelopeLU::panel(int a, int b) {
  if (b - a <= kLeaf) {
    for (int j = a; j < b; ++j) {
      const double pivot = at(j, j);
      if (!(std::abs(pivot) > 0.0) || !std::isfinite(pivot)) return false;
      const double inv = 1.0 / pivot;
      const int m = last_[static_cast<std::size_t>(j)] - j;  // L's column j below the diagonal
      double* l = &at(j + 1, j);
      for (int q = 0; q < m; ++q) l[q] *= inv;
      for (int c = j + 1; c < b; ++c) {
        const double u = at(j, c);
        if (u == 0.0) continue;
        double* col = &at(j + 1, c);
        for (int q = 0; q < m; ++q) col[q] -= u * l[q];
      }
    }
    return true;
  }
  const int m = a + (b - a) / 2;
  const int left_end = std::max(m, last_[static_cast<std::size_t>(m) - 1] + 1);
  if (!panel(a, m)) return false;
  const int lda = ld_ - 1;
  trsm_unit_lower(m - a, b - m, &at(a, a), &at(a, m), lda);
  gemm_minus(left_end - m, b - m, m - a, &at(m, a), &at(a, m), &at(m, m), lda);
  return panel(m, b);
}

void EnvelopeLU::solve(std::span<double> b) const {
  double* y = y_.data();
  for (int k = 0; k < n_; ++k) y[k] = b[static_cast<std::size_t>(perm_[static_cast<std::size_t>(k)])];
  // L y = P b, column by column down L's column envelope.
  for (int j = 0; j < n_; ++j) {
    if (j + 2 < n_) prefetch_start(&at(j + 3, j + 2));
    const double yj = y[j];
    if (yj == 0.0) continue;
    const int m = last_[static_cast<std::size_t>(j)] - j;
    const double* l = &at(j + 1, j);
    double* yy = y + j + 1;
    for (int q = 0; q < m; ++q) yy[q] -= yj * l[q];
  }
  // U x = y, column by column from the last, over U's rows top_j .. j − 1.
  for (int j = n_ - 1; j >= 0; --j) {
    if (j >= 2) prefetch_start(&at(top_[static_cast<std::size_t>(j) - 2], j - 2));
    const double xj = (y[j] /= at(j, j));
    if (xj == 0.0) continue;
    const int t = top_[static_cast<std::size_t>(j)];
    const double* u = &at(t, j);
    double* yy = y + t;
    for (int q = 0; q < j - t; ++q) yy[q] -= xj * u[q];
  }
  for (int k = 0; k < n_; ++k) b[static_cast<std::size_t>(perm_[static_cast<std::size_t>(k)])] = y[k];
}

void EnvelopeLU::release() {
  storage_.release();
  ab_ = nullptr;
  n_ = 0;
}

double EnvelopeLU::pivot_ratio() const {
  return diagonal_ratio(ab_, n_, static_cast<std::size_t>(ld_), static_cast<std::size_t>(ku_));
}

}  // namespace mpsfsi
