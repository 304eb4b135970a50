// Free-surface pressure at the particle centres (`surface_pressure: extrapolated`;
// not in the paper, which sets p = 0 on the surface particles).
//
// A surface particle stands for a cell whose outer face, the free surface, lies
// about half a spacing beyond its centre. Eq. (12)'s Dirichlet condition p = 0 at the
// centre therefore puts the zero of pressure l0/2 too deep: a column of N rows at rest
// then carries rho g (N - 1/2) l0 on its bed instead of rho g N l0 (2.3 % at l0 = 1 cm,
// H = 0.2 m). The extrapolated condition keeps p = 0 at the surface and extends it to the
// centre along the outward normal with the gradient of the body force:
//
//   q_i = rho max(0, -g . n_i) depth,    n_i = -S_i / |S_i|,  S_i = sum_j (x_j - x_i) w_ij
//
// for fluid surface particles with |S_i| >= min_moment (a lattice row with its full
// half neighbourhood below has |S| = 2.17 l0 at re = 2.1 l0; an isolated or thinly
// surrounded splash has a small, ill-defined S and keeps q = 0). Other particles get 0.
// The acceleration of the surface is left out (first order in |a|/|g|); its share of
// q is a fraction of rho g l0/2, small beside the dynamic pressure where it matters.
// Symbols: x = pos, w = weight of `nd` (the number-density radius), g = g (m/s^2),
// rho = rho (kg/m^3), depth (m; l0/2 by default), min_moment (m).
#pragma once

#include <cstdint>
#include <span>

#include "common/neighbour_list.hpp"
#include "common/vec.hpp"
#include "fluid/mps_kernels.hpp"

namespace mpsfsi {

void extrapolated_surface_pressure(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                                   std::span<const std::uint8_t> surface, Vec2 g, double rho, double depth,
                                   double min_moment, std::span<double> q);

}  // namespace mpsfsi
