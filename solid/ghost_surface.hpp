// Ghost-particle surfaces for a rectangular lattice body (`surface: ghost`; not in the
// paper: an option beside `literal` and `trapezoid`, docs/solid.md "Ghost surfaces").
//
// The paper (§2.3 a) leaves the outside neighbours of a boundary particle out of the
// springs (n^0 normalisation) and lets D and R average over the inside ones (n_i), and
// says itself that this "may cause some error". Here each particle keeps its full
// lattice neighbourhood instead: every lattice site within r_e of the body but outside
// it holds a ghost particle, whose displacement continues the field across the side
// with the side's condition built in, so that every real particle obeys Eq. (17) with
// the interior stencil and n_i = n^0. Each rule is exact for displacement fields that
// are cubic polynomials (the interior stencil of Eq. 17 on the full lattice is exact for
// those too, so such a field, the Timoshenko cantilever among them, is reproduced to
// rounding):
//   - beyond a side with a traction t = σ·n (t = 0: a free side), mirror particle m of
//     ghost g across the side at the surface particle s (g − s = δ n):
//       u_g = u_m + 2δ ∂u/∂n(s) + δ³/3 ∂³u/∂n³(s)
//     (u(δ) − u(−δ) has no even terms). The normal derivatives come from the traction
//     condition, σ_nn = (λ+2μ) ∂u_n/∂n + λ ∂u_s/∂s and τ_ns = μ (∂u_s/∂n + ∂u_n/∂s), and
//     the third ones from the Navier equations (Eq. 1) differentiated along n with the
//     condition differentiated along the side; the tangential derivatives are lattice
//     differences along the side that are exact for cubics (central, one-sided at the
//     ends);
//   - beyond a corner of two such sides, the point reflection through the corner
//     particle c with the gradient and the third derivatives at c from both sides (the
//     corner's strain from both tractions, its rotation from the two sides' tangential
//     derivatives);
//   - beyond a Dirichlet side (all its particles fixed in both components, Eq. 24, or
//     prescribed, Eq. 31), the cubic through the side particle and the three behind it
//     along the normal (beyond the corner of a Dirichlet side, through ghosts of the
//     other side).
// D and R of a ghost (needed by the (D_i + D_j)/2 and (R_i + R_j)/2 terms of Eq. 17):
// the quadratic through three points of the body on the line from the ghost's surface or
// corner particle inward. The tractions enter as data of the ghosts, not as forces on
// the edge particles.
//
// Every ghost is an affine function of the real displacements, so Eq. (17) becomes
// K u + c = −f with K no longer symmetric: the matrix A = −K is solved by LU
// (LinearSolver::umfpack: the envelope LU of solid/envelope_lu.hpp under the sweep, else
// UMFPACK).
// The third-derivative rule assumes no body force varying in space (a uniform one,
// gravity, drops out). One material, static solves, no cracks (SolidPhysics checks this).
#pragma once

#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "common/vec.hpp"
#include "solid/bonds.hpp"
#include "solid/lame.hpp"
#include "solid/spring_system.hpp"

namespace mpsfsi {

enum class GhostSide : int { left = 0, right = 1, bottom = 2, top = 3 };
const char* ghost_side_name(GhostSide s);

// What the ghosts beyond one side carry.
struct GhostSideCondition {
  // traction: the side carries `traction`; dirichlet: the side's particles are all fixed
  // (their prescribed values enter through the solver's fixed dofs).
  enum class Kind { traction, dirichlet } kind = Kind::traction;
  // The traction t = σ·n (force per area) at a point of the side (empty: free); it is
  // read at the side's particles only.
  std::function<Vec2(const Vec2&)> traction;
};
using GhostSides = std::array<GhostSideCondition, 4>;  // indexed by GhostSide

class GhostSurface {
 public:
  // The particles of `bonds` must fill one rectangle of lattice nodes (spacing l0,
  // axis-aligned) with at least max(5, 2 ceil(r_e/l0) − 1) particles along each side,
  // and share one material (`lame` all equal); else std::invalid_argument saying which.
  GhostSurface(const Bonds& bonds, std::span<const Lame> lame);

  std::size_t columns() const { return nx_; }
  std::size_t rows() const { return ny_; }
  // The side a particle lies on (-1 inside; a corner reports its x side).
  int side_of(std::size_t k) const;
  // True if every particle of the side is in `particles` (local indices).
  bool covers_side(GhostSide s, std::span<const std::size_t> particles) const;
  // The side all of `particles` lie on, or -1 if they do not lie on one side.
  int common_side(std::span<const std::size_t> particles) const;
  // The particles of a side in order along it (corners included).
  std::vector<std::size_t> side_particles(GhostSide s) const;

  // A = −K of the ghost-extended Eq. (17) (2N x 2N, dof 2k = x, 2k+1 = y), and the force
  // per unit volume c that the sides' tractions put on the particles: A u = f + c. The
  // matrix depends on the sides' kinds only; c is linear in the tractions, so a load can
  // be split by calling this once per traction.
  // Also D and R of the particles (Eqs. 15-16 over their full neighbourhoods):
  // D = D_op u + dr_offset[0, N), R = R_op u + dr_offset[N, 2N), linear in the tractions.
  struct System {
    SparseMatrixD A;
    std::vector<double> load;
    SparseMatrixD D, R;            // N x 2N
    std::vector<double> dr_offset;  // 2N
  };
  // with_matrices = false: the load and dr_offset only (A, D, R left empty), for a
  // further traction on the same kinds of sides.
  System assemble(const GhostSides& sides, bool with_matrices = true) const;

 private:
  double l0_ = 0.0, re_ = 0.0, n0_ = 0.0;
  Lame lame_;
  std::size_t nx_ = 0, ny_ = 0;
  Vec2 origin_{};
  std::vector<int> site_;  // lattice site i * ny + j -> local particle
  std::vector<std::array<int, 2>> ij_;
};

}  // namespace mpsfsi
