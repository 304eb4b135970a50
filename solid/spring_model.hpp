// The spring interpretation of elasticity (Chikazawa, Koshizuka & Oka), Eqs. (14)-(21),
// evaluated literally, pair by pair, over the reference bonds (small deformation).
//
// Symbols -> names: u_i = u[k] (Vec2, displacement), D_i = D[k] (Eq. 15), R_i = R[k]
// (Eq. 16), n_i = bonds.n[k], n^0 = bonds.n0, d = kDim, r_ij = bonds.r[e],
// w(r_ij) = bonds.w[e], t_ij = bonds.t[e], s_ij = perp(t_ij), λ, μ = lame[k].
//
// Several materials: the pair coefficients are 2μ_ij = μ_i + μ_j for the springs and
// (λ_i D_i + λ_j D_j)/2, (μ_i R_i + μ_j R_j)/2 for the D and R terms; for one material
// these are exactly the paper's terms. An optional visco-plastic eigenstrain ε_vp
// (a symmetric tensor per particle, §3) is subtracted from the bond strains.
#pragma once

#include <span>

#include "common/vec.hpp"
#include "solid/bonds.hpp"
#include "solid/lame.hpp"

namespace mpsfsi {

// Symmetric 2x2 tensor (stress or strain): xx, yy, xy.
struct Sym2 {
  double xx = 0.0, yy = 0.0, xy = 0.0;
  double trace() const { return xx + yy; }
  // t . S . t and s . S . t for a unit vector t and s = perp(t).
  double nn(const Vec2& t) const { return t.x * t.x * xx + 2.0 * t.x * t.y * xy + t.y * t.y * yy; }
  double sn(const Vec2& t) const {
    const Vec2 s = perp(t);
    return s.x * (xx * t.x + xy * t.y) + s.y * (xy * t.x + yy * t.y);
  }
};

// Eqs. (15)-(16): D_i = Σ_j (u_j−u_i)·t_ij / r_ij · d/n_i · w_ij and
// R_i = Σ_j (u_j−u_i)·s_ij / r_ij · d/n_i · w_ij, over the alive bonds of i (a
// free boundary is the paper's rule (a) of §2.3: normalisation by n_i).
// A particle with n_i = 0 gets D = R = 0.
void divergence_rotation(const Bonds& bonds, std::span<const Vec2> u, std::span<double> D,
                         std::span<double> R);

struct PairStress {
  double sigma = 0.0;  // σ_ij of Eq. (20)
  double tau = 0.0;    // τ_ij of Eq. (21)
};

// Eqs. (20)-(21) for bond e = (i -> j):
//   σ_ij = 2μ ((u_j−u_i)·t_ij / r_ij − ε_vp,n) + λ (D_i + D_j)/2 − λ tr ε_vp
//   τ_ij = 2μ ((u_j−u_i)·s_ij / r_ij − ε_vp,s) − μ (R_i + R_j)/2
// with ε_vp,n = t·ε̄_vp·t (Eq. 26: the bond's visco-plastic strain), ε_vp,s = s·ε̄_vp·t,
// ε̄_vp the mean of the two particles' tensors. eig may be empty (elastic).
PairStress pair_stress(const Bonds& bonds, std::span<const Lame> lame, std::span<const Vec2> u,
                       std::span<const double> D, std::span<const double> R,
                       std::span<const Sym2> eig, std::size_t i, std::size_t e);

// Eq. (17), left side: F_i = Σ_j (σ_ij t_ij + τ_ij s_ij) / r_ij · 2d/n^0 · w_ij, the
// discrete ∇·σ (force per unit volume); equilibrium is F_i = −f_i. The sum runs over
// alive bonds only: with the n^0 normalisation a missing (outside) partner exerts no
// force, which is the free-boundary rule (a) of §2.3, Eq. (23).
void internal_force(const Bonds& bonds, std::span<const Lame> lame, std::span<const Vec2> u,
                    std::span<const double> D, std::span<const double> R,
                    std::span<const Sym2> eig, std::span<Vec2> F);

// Eq. (19): σ̄·t_ij = σ_ij t_ij + τ_ij s_ij. The particle tensor (σx, σy, τxy) is the
// weighted (w_ij) least-squares fit of σ̄·t_ij to the pair tractions of its alive
// bonds; it is exact for a uniform strain.
void particle_stress(const Bonds& bonds, std::span<const Lame> lame, std::span<const Vec2> u,
                     std::span<const double> D, std::span<const double> R,
                     std::span<const Sym2> eig, std::span<Sym2> stress);

// Von Mises equivalent stress; plane stress (σz = 0) or plane strain
// (σz = ν_zz (σx + σy), with nu_z the Poisson's ratio).
double von_mises(const Sym2& s, Plane plane, double nu_z);

}  // namespace mpsfsi
