// Bonds: the reference neighbour pairs of the solid particles (design.md,
// "Solid bonds"). The spring model of the paper (Eqs. 14-21) is a sum over
// these pairs in the reference configuration (small deformation): r_ij, w_ij,
// t_ij and s_ij are those of the initial positions and never change. A crack
// (§5.2) is a line segment across which no bond exists; fracture breaks bonds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/vec.hpp"

namespace mpsfsi {

struct CrackSegment {
  Vec2 a, b;  // end points, m
};

// True if the open segment p-q crosses the closed segment a-b (used to cut bonds).
bool segments_cross(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b);

struct Bonds {
  double re = 0.0;   // r_e of Eq. (6), m
  double l0 = 0.0;   // initial spacing, m
  double n0 = 0.0;   // n^0: Eq. (7) at an interior particle of the full lattice
  // Local solid index k -> particle index in the ParticleStore.
  std::vector<std::uint32_t> particle;
  std::vector<Vec2> x0;  // reference positions (local order), m
  // CSR over local indices: bonds of k are offset[k] .. offset[k+1].
  std::vector<std::size_t> offset{0};
  std::vector<std::uint32_t> j;   // local index of the partner
  std::vector<double> r;          // r_ij, m (reference)
  std::vector<double> w;          // w(r_ij) of Eq. (6)
  std::vector<Vec2> t;            // t_ij = (x_j - x_i)/r_ij (reference); s_ij = perp(t_ij)
  std::vector<std::uint32_t> mate;  // position of the reverse bond (j -> i) in the CSR
  std::vector<std::uint8_t> alive;  // 0 once broken or cut by a crack
  std::vector<double> n;          // n_i of Eq. (7) over alive bonds

  std::size_t size() const { return particle.size(); }
  std::size_t bond_count() const { return j.size(); }
  // Recomputes n_i after bonds were broken.
  void update_number_density();
  // Breaks bond b and its mate.
  void break_bond(std::size_t b);
  std::size_t alive_count() const;
};

// Builds the bonds among the particles listed in `members` (indices into pos)
// for weight radius re (m) on a lattice of spacing l0 (m). Pairs crossing any
// crack segment are left out (alive = 0). Throws std::invalid_argument for
// coincident particles.
Bonds build_bonds(std::span<const Vec2> pos, std::span<const std::uint32_t> members, double re,
                  double l0, const std::vector<CrackSegment>& cracks);

}  // namespace mpsfsi
