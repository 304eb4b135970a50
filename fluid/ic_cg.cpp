#include "fluid/ic_cg.hpp"

#include "fluid/pcg.hpp"

#include <cmath>
#include <cstddef>

namespace mpsfsi {

bool Ic0Factor::compute(const PpeSystem& a) {
  for (double s : {0.0, 1e-3, 1e-2, 1e-1, 1.0}) {
    if (factor(a, s)) {
      shift_ = s;
      return true;
    }
  }
  return false;
}

bool Ic0Factor::factor(const PpeSystem& a, double shift) {
  const std::size_t n = a.rows();
  // Pattern: the strictly lower entries of each row (sorted), then the diagonal.
  start_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t c = 0;
    for (auto k = a.row_start[i]; k < a.row_start[i + 1]; ++k)
      if (static_cast<std::size_t>(a.column[static_cast<std::size_t>(k)]) < i) ++c;
    start_[i + 1] = start_[i] + c + 1;
  }
  col_.resize(static_cast<std::size_t>(start_[n]));
  val_.resize(static_cast<std::size_t>(start_[n]));
  for (std::size_t i = 0; i < n; ++i) {
    auto m = static_cast<std::size_t>(start_[i]);
    double diag = 0.0;
    for (auto k = static_cast<std::size_t>(a.row_start[i]); k < static_cast<std::size_t>(a.row_start[i + 1]); ++k) {
      const auto j = static_cast<std::size_t>(a.column[k]);
      if (j < i) {
        col_[m] = static_cast<std::int32_t>(j);
        val_[m] = a.value[k];
        ++m;
      } else if (j == i) {
        diag = a.value[k];
      }
    }
    col_[m] = static_cast<std::int32_t>(i);
    val_[m] = diag * (1.0 + shift);
  }
  // Row-wise IC(0): L_ik = (A_ik - sum_{j<k} L_ij L_kj) / L_kk over the common
  // pattern of rows i and k, L_ii = sqrt(A_ii - sum_k L_ik^2).
  for (std::size_t i = 0; i < n; ++i) {
    const auto bi = static_cast<std::size_t>(start_[i]);
    const auto ei = static_cast<std::size_t>(start_[i + 1]) - 1;  // diagonal slot
    double d = val_[ei];
    for (std::size_t p = bi; p < ei; ++p) {
      const auto k = static_cast<std::size_t>(col_[p]);
      const auto bk = static_cast<std::size_t>(start_[k]);
      const auto ek = static_cast<std::size_t>(start_[k + 1]) - 1;
      double s = val_[p];
      std::size_t q = bi, r = bk;
      while (q < p && r < ek) {  // merge of the sorted column lists, columns < k
        if (col_[q] == col_[r]) { s -= val_[q] * val_[r]; ++q; ++r; }
        else if (col_[q] < col_[r]) ++q;
        else ++r;
      }
      val_[p] = s / val_[ek];
      d -= val_[p] * val_[p];
    }
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    val_[ei] = std::sqrt(d);
  }
  // What the solves use: 1/L_ii in each row's diagonal slot (a multiply
  // instead of a divide in the sweeps), L itself in double (val_, default)
  // or rounded to float (fval_, set_single_precision(true): half the bytes
  // per entry of the memory-bound sweeps; L L^T stays SPD since the diagonal
  // stays positive). Measured on bench_fluid_ppe (24 444 particles, 1
  // thread, shared machine): the same 63 iterations and 91-108 ms per solve
  // either way, i.e. no gain within the noise, so double is the default
  // (it needs no second copy of L).
  if (single_) {
    fval_.resize(val_.size());
    for (std::size_t i = 0; i < n; ++i) {
      const auto b = static_cast<std::size_t>(start_[i]);
      const auto e = static_cast<std::size_t>(start_[i + 1]) - 1;
      for (std::size_t p = b; p < e; ++p) fval_[p] = static_cast<float>(val_[p]);
      fval_[e] = static_cast<float>(1.0 / val_[e]);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const auto e = static_cast<std::size_t>(start_[i + 1]) - 1;
      val_[e] = 1.0 / val_[e];
    }
  }
  return true;
}

namespace {

// z = (L L^T)^{-1} r with L's entries in v (T = float or double) and 1/L_ii in
// each row's last slot.
template <class T>
void ic_sweeps(const std::vector<std::int64_t>& start, const std::int32_t* c, const T* v,
               const std::vector<double>& r, std::vector<double>& z) {
  const std::size_t n = start.size() - 1;
  // Forward: L y = r (y in z).
  for (std::size_t i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(start[i]);
    const auto e = static_cast<std::size_t>(start[i + 1]) - 1;
    double s = r[i];
    for (std::size_t p = b; p < e; ++p) s -= static_cast<double>(v[p]) * z[static_cast<std::size_t>(c[p])];
    z[i] = s * static_cast<double>(v[e]);
  }
  // Backward: L^T z = y, column-oriented over the rows of L.
  for (std::size_t ii = n; ii-- > 0;) {
    const auto b = static_cast<std::size_t>(start[ii]);
    const auto e = static_cast<std::size_t>(start[ii + 1]) - 1;
    z[ii] *= static_cast<double>(v[e]);
    const double zi = z[ii];
    for (std::size_t p = b; p < e; ++p) z[static_cast<std::size_t>(c[p])] -= static_cast<double>(v[p]) * zi;
  }
}

}  // namespace

void Ic0Factor::apply(const std::vector<double>& r, std::vector<double>& z) const {
  if (single_) ic_sweeps(start_, col_.data(), fval_.data(), r, z);
  else ic_sweeps(start_, col_.data(), val_.data(), r, z);
}

PpeSolveInfo ic0_cg_solve(const PpeSystem& a, const Ic0Factor& m, std::vector<double>& x, double tol, int max_it) {
  return pcg_solve(a, [&m](const std::vector<double>& r, std::vector<double>& z) { m.apply(r, z); }, x, tol, max_it);
}

}  // namespace mpsfsi
