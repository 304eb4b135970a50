// MPS particle-interaction models of the differential operators, Eqs. (7)-(13).
//
// Symbols: i the particle, j its neighbours in `nl` (r_ij < re), r_ij the
// distance, t_ij = (x_j - x_i)/r_ij, s_ij = perp(t_ij) (t_ij turned by +90
// degrees, Fig. 2), w(r_ij) the weight of Eq. (6) stored in the list, d = kDim.
// Every operator is a gather loop (each particle sums over its own list), so
// results are independent of the number of threads. Outputs are written for
// every particle of the list.
#pragma once

#include <span>

#include "common/neighbour_list.hpp"
#include "common/vec.hpp"

namespace mpsfsi {

// The denominator "n" of the operators: the particle's own number density n_i
// (the paper's Eqs. 8-13, 15, 16) or the constant n0 (Eqs. 14, 17 and the
// fluid Laplacian), which leaves missing neighbours out at free boundaries.
struct Normalisation {
  std::span<const double> per_particle;  // used when not empty
  double constant = 0.0;
  static Normalisation number_density(std::span<const double> n) { return {n, 0.0}; }
  static Normalisation reference(double n0) { return {{}, n0}; }
  double at(std::size_t i) const { return per_particle.empty() ? constant : per_particle[i]; }
};

// Eq. (7): n_i = sum_j w(r_ij). With r_cap > 0 (m), a pair nearer than r_cap
// counts as if at r_cap, w(r_cap) = re/r_cap - 1: the weight of Eq. (6) grows
// without bound as r -> 0, and one near-overlapping pair would otherwise make
// n_i, and with it the pressure source, arbitrarily large (the fluid's
// `weight_cap`, docs/fluid.md "Robustness through impacts"). Pairs at
// r >= r_cap add nl.w(k) exactly as without the cap.
void number_density(const NeighbourList& nl, std::span<double> n, double r_cap = 0.0);

// Eq. (8): (lap f)_i = sum_j 2d (f_j - f_i)/r_ij^2 w_ij / n.
void laplacian(const NeighbourList& nl, std::span<const double> f, Normalisation n,
               std::span<double> out);

// Koshizuka & Oka (1996) Laplacian with lambda0 (used by the fluid):
// (lap f)_i = 2d/(lambda0 n0) sum_j (f_j - f_i) w_ij.  lambda0 in m^2.
void laplacian_lambda(const NeighbourList& nl, std::span<const double> f, double n0,
                      double lambda0, std::span<double> out);
// The same for a vector field, component by component.
void laplacian_lambda(const NeighbourList& nl, std::span<const Vec2> f, double n0,
                      double lambda0, std::span<Vec2> out);

// Eq. (9): (div f)_i = sum_j (f_j - f_i).t_ij / r_ij * d/n * w_ij.
void divergence(const NeighbourList& nl, std::span<const Vec2> pos, std::span<const Vec2> f,
                Normalisation n, std::span<double> out);

// Eq. (10): (rot f)_i = sum_j (f_j - f_i).s_ij / r_ij * d/n * w_ij.
// For a rigid rotation f = omega x r this gives 2 omega, the curl.
void rotation(const NeighbourList& nl, std::span<const Vec2> pos, std::span<const Vec2> f,
              Normalisation n, std::span<double> out);

// Eq. (11): (grad f)_i = sum_j (f_j - f_i)/r_ij t_ij * d/n * w_ij.
void gradient(const NeighbourList& nl, std::span<const Vec2> pos, std::span<const double> f,
              Normalisation n, std::span<Vec2> out);

// Eq. (12), the SPH-type gradient: sum_j (f_j + f_i)/r_ij t_ij * d/n * w_ij.
// The paper prints (f_j + f_i)/(2 r_ij); Eq. (17) applies that form with the
// prefactor 2d/n0, i.e. net d/n0 * (f_j + f_i)/r_ij, which is what is coded
// here. On a full lattice sum_j t_ij w_ij / r_ij = 0, so for a linear field an
// interior particle gets grad f exactly (the printed form would give half).
void gradient_sph(const NeighbourList& nl, std::span<const Vec2> pos, std::span<const double> f,
                  Normalisation n, std::span<Vec2> out);

// Eq. (13), the SPH-type rotation: sum_j (f_j + f_i).s_ij / r_ij * d/n * w_ij,
// with the same reading of the printed factor 1/2 as gradient_sph().
void rotation_sph(const NeighbourList& nl, std::span<const Vec2> pos, std::span<const Vec2> f,
                  Normalisation n, std::span<double> out);

}  // namespace mpsfsi
