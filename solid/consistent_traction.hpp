// Consistent distribution of a traction over the particles behind a loaded edge
// (docs/solid.md, "Loads"). Not part of the paper, which loads the boundary
// particles only (the `distribution: edge` default of a traction).
//
// With the n^0 normalisation of Eq. (17), the internal force of a uniform stress
// state is not carried by the edge row alone: the rows within r_e of the edge have
// truncated neighbourhoods too (for σ_xx on an x-edge at r_e = 3 l0, ν = 0.3:
// 82 / 16 / 1.5 / 0.2 % of the load on rows 0 / 1 / 2 / 3). Loading only the edge row
// therefore leaves a spurious self-equilibrated force that bends the solution near
// every loaded edge (an O(l0) displacement error). `distribution: consistent`
// spreads the force F_k of each edge particle k over the particles behind it along
// the inward normal, in the proportions of the discrete internal force of the
// uniform stress states σ = n⊗n (normal traction) and n⊗s + s⊗n (shear traction),
// so that a uniform stress with that traction is an exact equilibrium of Eq. (17)
// on a straight lattice edge (the patch test of the loaded edge).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "common/vec.hpp"
#include "solid/bonds.hpp"
#include "solid/lame.hpp"

namespace mpsfsi {

// One particle's share of the column behind one edge particle k: with the traction
// t_k = t(x_k) (stress) at k, F_j += (t_k·n) wn + (t_k·s) ws (force, unit thickness).
// wn, ws are the consistent forces on j of the uniform unit stresses n⊗n and n⊗s + s⊗n.
struct TractionShare {
  std::size_t edge = 0;  // position of k in the edge list
  std::size_t j = 0;     // local particle index receiving the share
  Vec2 wn{}, ws{};       // force on j per unit normal / tangential traction, m
};

struct TractionSpread {
  bool straight = false;          // false: not a straight lattice edge; use edge loading
  Vec2 n{1.0, 0.0}, s{0.0, 1.0};  // outward normal and tangent of the edge
  std::vector<TractionShare> shares;
};

// The shares for the edge particles `edge` (local indices) of one traction boundary.
// The outward normal n is found on the lattice (the direction along which every edge
// particle misses its neighbour); an edge that is not straight along a lattice axis
// gives straight = false. The column of k is k and its partners straight behind it
// (along −n) up to the far side of the body. For a uniform traction the shares are
// the exact internal force of the uniform stress, so their sum over the whole edge is
// the stress times the width the lattice gives the body (h with surface: trapezoid).
TractionSpread consistent_traction_shares(const Bonds& b, std::span<const Lame> lame,
                                                      std::span<const std::size_t> edge);

}  // namespace mpsfsi
