// The fill-reducing ordering of the solid's factorisations (CHOLMOD's Cholesky and
// UMFPACK's LU of A_ff, solid/spring_system.hpp).
//
// AMD, the solvers' own choice, suits compact bodies. For a slender one (a beam) a sweep
// along the body is cheaper: the particles by their coordinate along the longer side of
// their bounding box, a particle's dofs together, which makes A_ff a band as wide as a
// cross-section times the stencil's reach. The cantilever at 4257 particles (129 x 33)
// needs 6.1e8 flops for its Cholesky with the sweep against 9.9e8 with AMD, and its LU
// (surface: ghost) 1.4e9 against 2.3e9.
//
// The two are compared on the particle graph (the 2x2 blocks of A, a quarter of its
// entries) by the flop count of CHOLMOD's symbolic analysis, and the sweep is used when it
// is the cheaper; otherwise the solvers order the dofs themselves as before.
#pragma once

#include <span>
#include <vector>

#include "common/vec.hpp"
#include "solid/spring_system.hpp"

namespace mpsfsi {

struct FillOrdering {
  bool sweep = false;     // use `perm`; else leave the ordering to the solver
  std::vector<int> perm;  // the sweep: perm[k] is the dof eliminated k-th
  double sweep_flops = 0.0, amd_flops = 0.0;  // Cholesky on the particle graph
};

// A: square, its pattern read (one triangle or both); group[d] in [0, x.size()): the
// particle of dof d; x: the particles' positions. If CHOLMOD's analysis of the graph
// fails (out of memory), sweep is false and the flops are −1.
FillOrdering choose_fill_ordering(const SparseMatrixD& A, std::span<const int> group, std::span<const Vec2> x);

}  // namespace mpsfsi
