#include "fluid/pcg.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "fluid/csr_row.hpp"

namespace mpsfsi {

namespace {

// Reductions run over fixed blocks of rows whose partial sums are added in
// block order, so a sum (and every CG iterate) is the same to the bit on any
// number of threads (tests/app: Determinism.SameBytesOnOneAndTwoThreads...).
constexpr std::size_t kBlock = 2048;

// Calls f(begin, end) for the blocks of [0, n) in parallel and returns the
// sum of what it returns, in block order.
template <class F>
double blocked_sum(std::size_t n, F&& f) {
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> part(blocks, 0.0);
  const auto nb = static_cast<std::ptrdiff_t>(blocks);
#pragma omp parallel for schedule(static) if (nb > 1)
  for (std::ptrdiff_t b = 0; b < nb; ++b) {
    const auto lo = static_cast<std::size_t>(b) * kBlock;
    part[static_cast<std::size_t>(b)] = f(lo, std::min(n, lo + kBlock));
  }
  double s = 0.0;
  for (double v : part) s += v;
  return s;
}

double row_product(const PpeSystem& a, const std::vector<double>& x, std::size_t i) {
  return csr_row_dot(static_cast<std::size_t>(a.row_start[i]), static_cast<std::size_t>(a.row_start[i + 1]),
                     a.column.data(), a.value.data(), x.data());
}

}  // namespace

void ppe_spmv(const PpeSystem& a, const std::vector<double>& x, std::vector<double>& y) {
  if (a.upper_only) {
    a.upper.multiply(x.data(), y.data());
    return;
  }
  const auto n = static_cast<std::ptrdiff_t>(a.rows());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t ii = 0; ii < n; ++ii) y[static_cast<std::size_t>(ii)] = row_product(a, x, static_cast<std::size_t>(ii));
}

PpeSolveInfo pcg_solve(const PpeSystem& a, const PpePreconditioner& m, std::vector<double>& x, double tol, int max_it) {
  PpeSolveInfo info;
  const std::size_t n = a.rows();
  if (n == 0) { info.converged = true; return info; }
  std::vector<double> r(n), z(n), p(n), q(n);
  const std::vector<double>& b = a.rhs;
  // The matrix stored once, when the assembly filled it (half the bytes per
  // product; fluid/symmetric_csr.hpp).
  const SymmetricCsr* sym = a.upper_only ? &a.upper : nullptr;
  const double nb = std::sqrt(blocked_sum(n, [&](std::size_t lo, std::size_t hi) {
    double s = 0.0;
    for (std::size_t i = lo; i < hi; ++i) s += b[i] * b[i];
    return s;
  }));
  const double target = tol * (nb > 0.0 ? nb : 1.0);
  // r = b - A x, returns |r|^2.
  auto residual = [&] {
    if (sym != nullptr) {
      sym->multiply(x.data(), r.data());
      return blocked_sum(n, [&](std::size_t lo, std::size_t hi) {
        double s = 0.0;
        for (std::size_t i = lo; i < hi; ++i) {
          r[i] = b[i] - r[i];
          s += r[i] * r[i];
        }
        return s;
      });
    }
    return blocked_sum(n, [&](std::size_t lo, std::size_t hi) {
      double s = 0.0;
      for (std::size_t i = lo; i < hi; ++i) {
        r[i] = b[i] - row_product(a, x, i);
        s += r[i] * r[i];
      }
      return s;
    });
  };
  auto dot = [&](const std::vector<double>& u, const std::vector<double>& v) {
    return blocked_sum(n, [&](std::size_t lo, std::size_t hi) {
      double s = 0.0;
      for (std::size_t i = lo; i < hi; ++i) s += u[i] * v[i];
      return s;
    });
  };
  int it = 0;
  double true_res = 0.0;
  // The recursive residual drifts from the true one: CG is restarted from the
  // current x (at most 4 times) until the true residual meets the tolerance.
  for (int restart = 0; restart < 5; ++restart) {
    double nr = std::sqrt(residual());
    true_res = nr;
    if (nr <= target || !std::isfinite(nr) || it >= max_it) break;
    m(r, z);
    p = z;
    double rz = dot(r, z);
    while (it < max_it) {
      // q = A p and p.q (in one pass with the CSR rows).
      double pq = 0.0;
      if (sym != nullptr) {
        sym->multiply(p.data(), q.data());
        pq = dot(p, q);
      } else {
        pq = blocked_sum(n, [&](std::size_t lo, std::size_t hi) {
          double s = 0.0;
          for (std::size_t i = lo; i < hi; ++i) {
            q[i] = row_product(a, p, i);
            s += p[i] * q[i];
          }
          return s;
        });
      }
      if (!(pq > 0.0)) break;  // breakdown (not SPD or exact solution)
      const double alpha = rz / pq;
      // x += alpha p, r -= alpha q and |r|^2 in one pass.
      nr = std::sqrt(blocked_sum(n, [&](std::size_t lo, std::size_t hi) {
        double s = 0.0;
        for (std::size_t i = lo; i < hi; ++i) {
          x[i] += alpha * p[i];
          r[i] -= alpha * q[i];
          s += r[i] * r[i];
        }
        return s;
      }));
      ++it;
      if (!std::isfinite(nr) || nr <= target) break;
      m(r, z);
      const double rz_new = dot(r, z);
      const double beta = rz_new / rz;
      rz = rz_new;
      const auto nn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
      for (std::ptrdiff_t ii = 0; ii < nn; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        p[i] = z[i] + beta * p[i];
      }
    }
    true_res = std::sqrt(residual());
    if (true_res <= target || !std::isfinite(true_res)) break;
  }
  info.iterations = it;
  info.residual = nb > 0.0 ? true_res / nb : true_res;
  info.converged = std::isfinite(info.residual) && info.residual <= tol * 1.0001;
  return info;
}

}  // namespace mpsfsi
