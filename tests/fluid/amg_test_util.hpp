// Small AMG hierarchies with known structure for the tests of
// fluid/amg_hierarchy.hpp and fluid/amg_state.hpp: the 1D Dirichlet
// Laplacian and its two-level geometric hierarchy (linear interpolation,
// Galerkin coarse operator formed densely; n is small).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "fluid/amg_hierarchy.hpp"
#include "fluid/ppe_solver.hpp"

namespace mpsfsi::test {

// 1D Laplacian tridiag(-1, 2, -1) on n points (Dirichlet at both ends).
inline PpeSystem laplacian_1d(std::size_t n) {
  PpeSystem s;
  for (std::size_t i = 0; i < n; ++i) {
    auto add = [&](std::size_t c, double v) {
      s.column.push_back(static_cast<std::int32_t>(c));
      s.value.push_back(v);
    };
    if (i > 0) add(i - 1, -1.0);
    add(i, 2.0);
    if (i + 1 < n) add(i + 1, -1.0);
    s.row_start.push_back(static_cast<std::int64_t>(s.column.size()));
  }
  s.rhs.assign(n, 0.0);
  return s;
}

// Dense n x m helpers for building the Galerkin product in the test.
using Dense = std::vector<std::vector<double>>;

inline Dense dense_of(const PpeSystem& a) {
  Dense d(a.rows(), std::vector<double>(a.rows(), 0.0));
  for (std::size_t i = 0; i < a.rows(); ++i)
    for (auto k = a.row_start[i]; k < a.row_start[i + 1]; ++k)
      d[i][static_cast<std::size_t>(a.column[static_cast<std::size_t>(k)])] = a.value[static_cast<std::size_t>(k)];
  return d;
}

inline AmgCsr csr_of(const Dense& d, std::size_t cols) {
  AmgCsr c;
  c.rows = d.size();
  c.cols = cols;
  for (const auto& row : d) {
    for (std::size_t j = 0; j < cols; ++j)
      if (row[j] != 0.0) {
        c.column.push_back(static_cast<std::int32_t>(j));
        c.value.push_back(row[j]);
      }
    c.start.push_back(static_cast<std::int32_t>(c.column.size()));
  }
  return c;
}

// Linear interpolation from the m = (n-1)/2 odd points to n points, and the
// Galerkin coarse operator P^T A P.
inline void two_level(const PpeSystem& a, AmgCsr& p_out, AmgCsr& ac_out) {
  const std::size_t n = a.rows(), m = (n - 1) / 2;
  Dense p(n, std::vector<double>(m, 0.0));
  for (std::size_t c = 0; c < m; ++c) {
    const std::size_t f = 2 * c + 1;
    p[f][c] = 1.0;
    p[f - 1][c] += 0.5;
    p[f + 1][c] += 0.5;
  }
  const Dense ad = dense_of(a);
  Dense ac(m, std::vector<double>(m, 0.0));
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      double s = 0.0;
      for (std::size_t k = 0; k < n; ++k)
        for (std::size_t l = 0; l < n; ++l) s += p[k][i] * ad[k][l] * p[l][j];
      ac[i][j] = std::abs(s) < 1e-14 ? 0.0 : s;
    }
  p_out = csr_of(p, m);
  ac_out = csr_of(ac, m);
}

}  // namespace mpsfsi::test
