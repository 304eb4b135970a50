// Helpers for the tests of the dense factorisations (band_factor_test, envelope_lu_test):
// small matrices written densely and renumbered.
#pragma once

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "solid/spring_system.hpp"

namespace mpsfsi::test {

inline SparseMatrixD from_dense(const Eigen::MatrixXd& M) {
  SparseMatrixD A = M.sparseView(0.0, 0.0);
  A.makeCompressed();
  return A;
}

// B renumbered by a random permutation: returns A with A(perm[r], perm[c]) = B(r, c), so
// that P A Pᵀ = B for that perm (written to `perm`).
inline Eigen::MatrixXd scrambled(const Eigen::MatrixXd& B, std::mt19937& rng, std::vector<int>& perm) {
  const auto n = static_cast<int>(B.rows());
  perm.resize(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  Eigen::MatrixXd M(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) M(perm[static_cast<std::size_t>(r)], perm[static_cast<std::size_t>(c)]) = B(r, c);
  return M;
}

}  // namespace mpsfsi::test
