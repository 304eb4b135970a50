// The entries of a sparse matrix under a symmetric permutation, for the dense factorisations
// of solid/band_factor.hpp and solid/envelope_lu.hpp.
#pragma once

#include <span>
#include <vector>

#include "solid/spring_system.hpp"

namespace mpsfsi {

// pos[r] = k where perm[k] = r; throws std::logic_error if perm is not a permutation.
std::vector<int> positions(std::span<const int> perm);

// Calls put(r, c, pr, pc, v) for every stored entry v = A(r, c), with pr = pos[r] and
// pc = pos[c], the columns of A on parallel threads (put may write only to places that
// no other entry maps to). put returns false for an entry outside the band; so does this.
template <class Put>
bool scatter_permuted(const SparseMatrixD& A, const std::vector<int>& pos, Put put) {
  bool outside = false;
  const int n = static_cast<int>(A.outerSize());
#pragma omp parallel for schedule(static) reduction(|| : outside)
  for (int c = 0; c < n; ++c) {
    const int pc = pos[static_cast<std::size_t>(c)];
    for (SparseMatrixD::InnerIterator it(A, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (!put(r, c, pos[static_cast<std::size_t>(r)], pc, it.value())) outside = true;
    }
  }
  return !outside;
}

}  // namespace mpsfsi
