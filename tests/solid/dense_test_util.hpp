// Helpers for the tests of the dense factorisations (band_factor_test, envelope_lu_test):
// small matrices written densely and renumbered.
#pragma once

#include <algorithm>
#include <cmath>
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

// The largest |x − ref| / |ref| (max norms) over two solves of random right-hand sides in
// [−1, 1] (the second reusing the factor): x from factor.solve (in place), ref from
// reference(b).
template <class Factor, class Reference>
double relative_solve_error(const Factor& factor, Reference reference, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int rep = 0; rep < 2; ++rep) {
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = u(rng);
    const Eigen::VectorXd ref = reference(b);
    std::vector<double> x(b.data(), b.data() + n);
    factor.solve(x);
    double err = 0.0;
    for (int i = 0; i < n; ++i) err = std::max(err, std::abs(x[static_cast<std::size_t>(i)] - ref[i]));
    worst = std::max(worst, err / ref.lpNorm<Eigen::Infinity>());
  }
  return worst;
}

}  // namespace mpsfsi::test
