#include "solid/band_factor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>

#include <sys/mman.h>

#include "solid/permuted_entries.hpp"

extern "C" {
void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab, int* ipiv,
             int* info);
void dpbtrf_(const char* uplo, const int* n, const int* kd, double* ab, const int* ldab, int* info, std::size_t);
}

namespace mpsfsi {

Bandwidth band_of(const SparseMatrixD& A, std::span<const int> perm) {
  const std::vector<int> pos = positions(perm);
  Bandwidth bw;
  for (int c = 0; c < A.outerSize(); ++c) {
    const int pc = pos[static_cast<std::size_t>(c)];
    for (SparseMatrixD::InnerIterator it(A, c); it; ++it) {
      const int d = pos[static_cast<std::size_t>(it.row())] - pc;
      bw.lower = std::max(bw.lower, d);
      bw.upper = std::max(bw.upper, -d);
    }
  }
  return bw;
}

std::size_t band_entries(int n, Bandwidth bw) {
  return static_cast<std::size_t>(2 * bw.lower + bw.upper + 1) * static_cast<std::size_t>(n);
}

double band_flops(int n, Bandwidth bw) { return 2.0 * n * bw.lower * static_cast<double>(bw.upper); }

std::size_t band_cholesky_entries(int n, int kd) {
  return static_cast<std::size_t>(kd + 1) * static_cast<std::size_t>(n);
}

double band_cholesky_flops(int n, int kd) { return static_cast<double>(n) * kd * static_cast<double>(kd); }

BandStorage::~BandStorage() { release(); }

void BandStorage::release() {
  if (p_) munmap(p_, capacity_ * sizeof(double));
  p_ = nullptr;
  capacity_ = 0;
}

double* BandStorage::zeroed(std::size_t entries) {
  const auto total = static_cast<std::ptrdiff_t>(entries);
  if (entries > capacity_) {
    release();
    void* p = mmap(nullptr, std::max<std::size_t>(entries, 1) * sizeof(double), PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    p_ = static_cast<double*>(p);
    capacity_ = std::max<std::size_t>(entries, 1);
#if defined(MADV_HUGEPAGE)
    // Transparent huge pages for the band (the kernels here run THP in "madvise" mode):
    // first touches fault 2 MiB at a time, and the factorisation's strided column walks
    // miss the TLB 512 times less often (session 18, docs/solid-speed.md). A hint only:
    // without THP the mapping stays in 4 KiB pages. MPSFSI_NO_HUGEPAGES leaves it so, as
    // for the heap (common/allocator_tuning.hpp).
    if (std::getenv("MPSFSI_NO_HUGEPAGES") == nullptr) madvise(p, capacity_ * sizeof(double), MADV_HUGEPAGE);
#endif
    // Fresh pages are zero: touch one entry per page, on two threads.
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t q = 0; q < total; q += 512) p_[q] = 0.0;
  } else {
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t q = 0; q < total; ++q) p_[q] = 0.0;
  }
  return p_;
}

bool BandLU::factorize(const SparseMatrixD& A, std::span<const int> perm, Bandwidth bw) {
  if (A.rows() != A.cols() || static_cast<std::size_t>(A.rows()) != perm.size())
    throw std::logic_error("band LU: A must be square with one perm entry per row");
  n_ = static_cast<int>(A.rows());
  bw_ = bw;
  const int kl = bw.lower, ku = bw.upper, kv = kl + ku;
  // dgbtrf's layout: A(i, j) at row kv + i − j of column j; rows 0 .. kl−1 take the fill
  // of the row interchanges, rows kv + 1 .. kv + kl the multipliers of L.
  ldab_ = 2 * kl + ku + 1;
  ab_ = storage_.zeroed(band_entries(n_, bw));
  perm_.assign(perm.begin(), perm.end());
  const std::vector<int> pos = positions(perm);
  const auto ld = static_cast<std::size_t>(ldab_);
  const bool inside = scatter_permuted(A, pos, [&](int, int, int pr, int pc, double v) {
    const int d = pr - pc;
    if (d > kl || -d > ku) return false;
    ab_[static_cast<std::size_t>(pc) * ld + static_cast<std::size_t>(kv + d)] += v;
    return true;
  });
  if (!inside) throw std::logic_error("band LU: an entry lies outside the given band");
  ipiv_.assign(static_cast<std::size_t>(n_), 0);
  int info = 0;
  if (n_ > 0) dgbtrf_(&n_, &n_, &kl, &ku, ab_, &ldab_, ipiv_.data(), &info);
  if (info < 0) throw std::logic_error("band LU: dgbtrf rejected argument " + std::to_string(-info));
  // Row j of U ends at column JU_j (dgbtrf's running bound: the pivot of column j came
  // from row ipiv_j ≤ j + kl and brings that row's ku superdiagonals); JU is
  // non-decreasing, so column j of U starts at the first row i with JU_i ≥ j.
  top_.assign(static_cast<std::size_t>(n_), 0);
  int ju = -1, i = 0;
  std::vector<int> end(static_cast<std::size_t>(n_));
  for (int j = 0; j < n_; ++j) {
    ju = std::max(ju, std::min(ipiv_[static_cast<std::size_t>(j)] - 1 + ku, n_ - 1));
    end[static_cast<std::size_t>(j)] = ju;
  }
  for (int j = 0; j < n_; ++j) {
    while (end[static_cast<std::size_t>(i)] < j) ++i;
    top_[static_cast<std::size_t>(j)] = std::max(i, j - kv);
  }
  y_.assign(static_cast<std::size_t>(n_), 0.0);
  return info == 0;
}

void BandLU::solve(std::span<double> b) const {
  const int kl = bw_.lower, kv = bw_.lower + bw_.upper;
  const auto ld = static_cast<std::size_t>(ldab_);
  double* y = y_.data();
  for (int k = 0; k < n_; ++k) y[k] = b[static_cast<std::size_t>(perm_[static_cast<std::size_t>(k)])];
  // L y = P b: the interchanges and multipliers column by column, as dgbtrs applies them.
  for (int j = 0; j < n_; ++j) {
    const int p = ipiv_[static_cast<std::size_t>(j)] - 1;
    if (p != j) std::swap(y[j], y[p]);
    const double yj = y[j];
    if (yj == 0.0) continue;
    const double* l = ab_ + static_cast<std::size_t>(j) * ld + kv + 1;
    const int m = std::min(kl, n_ - 1 - j);
    double* yy = y + j + 1;
    for (int q = 0; q < m; ++q) yy[q] -= yj * l[q];
  }
  // U x = y, column by column from the last, over U's rows top_j .. j − 1 only.
  for (int j = n_ - 1; j >= 0; --j) {
    const double* u = ab_ + static_cast<std::size_t>(j) * ld + kv;  // u[0] = U(j, j)
    const double xj = (y[j] /= u[0]);
    if (xj == 0.0) continue;
    const int t = top_[static_cast<std::size_t>(j)];
    const double* uc = u - (j - t);
    double* yy = y + t;
    for (int q = 0; q < j - t; ++q) yy[q] -= xj * uc[q];
  }
  for (int k = 0; k < n_; ++k) b[static_cast<std::size_t>(perm_[static_cast<std::size_t>(k)])] = y[k];
}

double diagonal_ratio(const double* ab, int n, std::size_t ld, std::size_t offset) {
  if (n == 0) return 1.0;
  double lo = std::abs(ab[offset]), hi = lo;
  for (std::size_t j = 1; j < static_cast<std::size_t>(n); ++j) {
    const double d = std::abs(ab[j * ld + offset]);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return hi > 0.0 ? lo / hi : 0.0;
}

double BandLU::pivot_ratio() const {
  return diagonal_ratio(ab_, n_, static_cast<std::size_t>(ldab_), static_cast<std::size_t>(bw_.lower + bw_.upper));
}

bool BandCholesky::factorize(const SparseMatrixD& lower, std::span<const int> perm, int kd) {
  if (lower.rows() != lower.cols() || static_cast<std::size_t>(lower.rows()) != perm.size())
    throw std::logic_error("band Cholesky: A must be square with one perm entry per row");
  n_ = static_cast<int>(lower.rows());
  kd_ = kd;
  const auto ld = static_cast<std::size_t>(kd + 1);
  ab_ = storage_.zeroed(band_cholesky_entries(n_, kd));
  perm_.assign(perm.begin(), perm.end());
  const std::vector<int> pos = positions(perm);
  // One triangle is stored, so each entry has a place of its own in the band.
  const bool inside = scatter_permuted(lower, pos, [&](int r, int c, int pr, int pc, double v) {
    if (r < c) return true;  // the upper triangle, if stored, is not read
    const int i = std::max(pr, pc), j = std::min(pr, pc);
    if (i - j > kd) return false;
    ab_[static_cast<std::size_t>(j) * ld + static_cast<std::size_t>(i - j)] = v;
    return true;
  });
  if (!inside) throw std::logic_error("band Cholesky: an entry lies outside the given band");
  int info = 0;
  const int ldab = kd + 1;
  if (n_ > 0) dpbtrf_("L", &n_, &kd_, ab_, &ldab, &info, 1);
  if (info < 0) throw std::logic_error("band Cholesky: dpbtrf rejected argument " + std::to_string(-info));
  y_.assign(static_cast<std::size_t>(n_), 0.0);
  return info == 0;
}

void BandCholesky::solve(std::span<double> b) const {
  // L y = P b by columns (an axpy down each), then Lᵀ x = y by columns (a dot product up
  // each): both stream through the band once, contiguously (dpbtrs's dtbsv took 1.3x as long).
  const auto ld = static_cast<std::size_t>(kd_ + 1);
  double* y = y_.data();
  for (int k = 0; k < n_; ++k) y[k] = b[static_cast<std::size_t>(perm_[static_cast<std::size_t>(k)])];
  for (int j = 0; j < n_; ++j) {
    const double* l = ab_ + static_cast<std::size_t>(j) * ld;  // l[0] = L(j, j), l[q] = L(j + q, j)
    const double yj = (y[j] /= l[0]);
    const int m = std::min(kd_, n_ - 1 - j);
    double* yy = y + j + 1;
    for (int q = 0; q < m; ++q) yy[q] -= yj * l[q + 1];
  }
  for (int j = n_ - 1; j >= 0; --j) {
    const double* l = ab_ + static_cast<std::size_t>(j) * ld;
    const int m = std::min(kd_, n_ - 1 - j);
    const double* yy = y + j + 1;
    double sum = 0.0;
    for (int q = 0; q < m; ++q) sum += l[q + 1] * yy[q];
    y[j] = (y[j] - sum) / l[0];
  }
  for (int k = 0; k < n_; ++k) b[static_cast<std::size_t>(perm_[static_cast<std::size_t>(k)])] = y[k];
}

double BandCholesky::rcond() const {
  // L's diagonal is positive after dpbtrf succeeds, so |.| changes nothing.
  const double r = diagonal_ratio(ab_, n_, static_cast<std::size_t>(kd_ + 1), 0);
  return r * r;
}

}  // namespace mpsfsi
