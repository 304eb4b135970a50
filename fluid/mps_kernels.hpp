// The pieces of one semi-implicit MPS step (Koshizuka & Oka 1996; paper §6),
// as free functions over neighbour lists and spans, so that each has a unit
// test with a known answer. MpsFluid (fluid/mps_fluid.hpp) strings them together.
//
// Roles: a particle is fluid, wall (Kind::wall or Kind::solid: in the PPE, with
// a prescribed velocity) or dummy (only in the number density).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/neighbour_list.hpp"
#include "common/particle_store.hpp"
#include "common/vec.hpp"
#include "fluid/ppe_solver.hpp"

namespace mpsfsi {

enum class Role : std::uint8_t { fluid = 0, wall = 1, dummy = 2 };
inline Role role_of(Kind k) {
  switch (k) {
    case Kind::fluid: return Role::fluid;
    case Kind::dummy: return Role::dummy;
    default: return Role::wall;  // wall, and wetted solid particles
  }
}
void roles_from_kinds(std::span<const Kind> kinds, std::span<Role> roles);

// Explicit part (Koshizuka & Oka 1996, the viscous and body-force terms):
//   u*_i = u_i + dt (nu <lap u>_i + g),  <lap u>_i = 2d/(lambda0 n0) sum_j (u_j - u_i) w_ij
// for fluid particles i; j runs over fluid and wall neighbours in `lap` (the
// Laplacian radius), dummies left out. A wall's velocity (moving walls) enters.
// Symbols: nu = nu (m^2/s), g = g (m/s^2), n0 = n0 and lambda0 = lambda0 (m^2)
// of the Laplacian radius. Non-fluid entries of out are copies of u.
void explicit_velocity(const NeighbourList& lap, std::span<const Role> role, std::span<const Vec2> u,
                       double nu, Vec2 g, double n0, double lambda0, double dt, std::span<Vec2> out);

// Hyperviscosity (a fourth-order artificial dissipation, as used against
// grid-scale noise since Boris & Book 1973 / spectral "hyperviscosity"):
//   u*_i -= dt nu4 <lap <lap u>>_i,
// both Laplacians the lambda0 form over FLUID neighbours only (a free-slip,
// zero-flux closure at walls and the surface, so that it does not act as wall
// friction), <lap f>_i = 2d/(lambda0 n0) sum_j (f_j - f_i) w_ij. For a wave of
// wavenumber k it damps at the rate nu4 k^4 (continuum): 2-spacing noise
// (k = pi/l0) ~ (wavelength/(2 l0))^4 times faster than a wave of that length.
// Symbols: nu4 = nu4 (m^4/s); n0, lambda0 of `lap`. lap_u is scratch (size
// of u). Only fluid entries of ustar change.
void hyperviscosity(const NeighbourList& lap, std::span<const Role> role, std::span<const Vec2> u, double nu4,
                    double n0, double lambda0, double dt, std::span<Vec2> lap_u, std::span<Vec2> ustar);

// Free surface: particle i (fluid or wall) is on the surface when its number
// density n*_i < beta n0 (Koshizuka & Oka 1996) or it has fewer than
// min_count neighbours in `nd` (the number-density radius): a
// neighbour-count test that also catches splashed particles whose n* is
// raised by a single close neighbour. A wall particle without any fluid
// neighbour in `nd` is "dry" and also gets p = 0: otherwise the walls above the
// water line would take part in the PPE with the negative source of their
// incomplete neighbourhoods and pull the pressure of the fluid beside them
// down (a spurious flow at the corners of the free surface). Dummies get 0.
// Writes 1/0 to surface.
void detect_free_surface(const NeighbourList& nd, std::span<const Role> role, std::span<const double> n,
                         double beta, double n0, double min_count, std::span<std::uint8_t> surface);

// Classic PPE source (Koshizuka & Oka 1996): the value of -<lap p>_i,
//   s_i = relaxation * rho/dt^2 * (n*_i - n0)/n0.
void classic_source(std::span<const double> n, double n0, double rho, double dt, double relaxation,
                    std::span<double> source);

// Mixed source (Tanaka & Masunaga 2010, "quasi-compressibility"):
//   s_i = -(rho/dt) <div u*>_i + gamma rho/dt^2 (n*_i - n0)/n0,
// <div u*>_i by Eq. (9) over fluid and wall neighbours in `nd`, normalised by n0.
void mixed_source(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                  std::span<const Vec2> u, std::span<const double> n, double n0, double rho, double dt,
                  double gamma, std::span<double> source);

// Higher-order source (Khayyer & Gotoh 2009, "HS"), optionally with the
// error-compensating source (Khayyer & Gotoh 2011, "ECS") and a fixed
// number-density term: the value of -<lap p>_i,
//   s_i = rho/(n0 dt) (Dn/Dt)_i                                   [HS]
//       + ecs * ( |(n*_i - n0)/n0| rho/(n0 dt) (Dn/Dt)_i
//               + |dt (Dn/Dt)_i / n0| rho/(n0 dt^2) (n*_i - n0) ) [ECS]
//       + gamma rho/dt^2 (n*_i - n0)/n0,
// with the exact rate of change of the number density of w = re/r - 1,
//   (Dn/Dt)_i = sum_j dw/dr (x_ij . u_ij)/r_ij = -sum_j re/r_ij^3 (x_ij . u_ij),
// x_ij = x_j - x_i, u_ij = u*_j - u*_i, over all neighbours in `nd` (dummies
// too, as in the number density of Eq. 7). Positive when compressed.
// Symbols: n0 = n0 and re = re (m) of `nd`, rho = rho, dt = dt.
// dndt (optional, size of n) receives (Dn/Dt)_i.
void hs_source(const NeighbourList& nd, std::span<const Vec2> pos, std::span<const Vec2> u,
               std::span<const double> n, double n0, double re, double rho, double dt, bool ecs, double gamma,
               std::span<double> source);

// Assembles the PPE  -<lap p>_i = s_i  with the Laplacian of Koshizuka & Oka
// (1996) over `lap`, scaled by lambda0 n0/(2d) so that the matrix entries are
// the weights: for unknown i (fluid or wall, not on the surface)
//   A_ii = sum_j w_ij (j fluid or wall),  A_ij = -w_ij (j unknown),
//   b_i  = lambda0 n0/(2d) s_i.
// Surface particles are Dirichlet p = 0 (their columns drop out); dummies do
// not take part. unknown[i] gets the row of particle i or -1. With
// surface_value (size of the particles; empty = all zero) a surface particle j
// is Dirichlet p_j = surface_value[j] instead: b_i += w_ij surface_value[j].
// compress (1/m^2) is the artificial compressibility term rho*kappa/dt^2 of
// the equation  -<lap p>_i + compress p_i = s_i  (kappa in 1/Pa; public MPS
// code of Koshizuka's group): A_ii gets lambda0 n0/(2d) compress in addition.
// sort_columns: sort each row by column (sys.columns_sorted = true); false
// leaves the neighbour list's order with the diagonal last, for a solver
// that takes any order (PpeSolver::needs_sorted_columns).
// upper_from_rows: with at least this many rows the matrix is stored once
// instead of in rows (sys.upper_only, sys.upper: fluid/symmetric_csr.hpp;
// for a solver whose upper_triangle_from_rows() asks for it), unless its rows
// reach too far beyond their blocks for it (SymmetricCsr::finish): then it is
// assembled in rows as usual.
void assemble_ppe(const NeighbourList& lap, std::span<const Role> role, std::span<const std::uint8_t> surface,
                  std::span<const double> source, double n0, double lambda0, PpeSystem& sys,
                  std::vector<std::int32_t>& unknown, double compress = 0.0,
                  std::span<const double> surface_value = {}, bool sort_columns = true,
                  std::size_t upper_from_rows = static_cast<std::size_t>(-1));

// Eq. (11) with the neighbourhood minimum pressure (Koshizuka & Oka 1996):
//   <grad p>_i = d/n0 sum_j (p_j - p^_i)/r_ij^2 (x_j - x_i) w_ij,
//   p^_i = min(p_i, min_j p_j),
// for fluid particles over fluid and wall neighbours in `nd` (dummies left
// out). Other entries of out are zero. With r_cap > 0 (m), a pair nearer than
// r_cap is evaluated as if at r_cap along the same direction, i.e. its term is
// (p_j - p^_i) w(r_cap)/r_cap t_ij: without it the term grows as 1/r^2 and one
// near-overlapping pair gets an acceleration of 1e5-1e6 m/s^2 in a single
// step (docs/fluid.md, "Robustness through impacts"). Pairs at r >= r_cap
// give the same bits as without the cap.
void pressure_gradient(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                       std::span<const double> p, double n0, std::span<Vec2> out, double r_cap = 0.0);

// Gradient-corrected Eq. (11) (Khayyer & Gotoh 2011, "GC"; the corrective
// matrix of Randles & Libersky 1996 in MPS form):
//   <grad p>_i = C_i d/n0 sum_j (p_j - q_i)/r_ij^2 (x_j - x_i) w_ij,
//   C_i = [ d/n0 sum_j (x_ij (x) x_ij)/r_ij^2 w_ij ]^-1,
// q_i = p_i (use_minimum false: exact for every linear field on any particle
// arrangement, so a hydrostatic field exerts no lattice-scale force) or
// q_i = p^_i of Eq. (11) (use_minimum true). Where the matrix is near singular
// (det below 0.25 of the lattice value: free surface, splashes), C_i = I.
// Same roles and the same r_cap as pressure_gradient; a capped pair enters C_i
// with the same factor as its term, so the gradient stays exact for linear
// fields.
void pressure_gradient_corrected(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                                 std::span<const double> p, double n0, bool use_minimum, std::span<Vec2> out,
                                 double r_cap = 0.0);

// Force of the fluid's pressure on each wall particle, per unit depth (N/m),
// as the pair form of Eq. (12) with the sum of the pair's pressures:
//   F_j = A d/n0 sum_{i fluid, r_ij < re} (p_i + p_j) w_ij / r_ij^2 (x_j - x_i),
// A = `area` (m^2 per unit depth: the particle's l0^2), w_ij/r_ij^2 with the
// same r_cap as the pressure gradient. Each pair's term is antisymmetric, so
// the sum over a wall region is the pressure force across the region's
// interface with the fluid: on the square lattice, a straight wall of at
// least two layers (re <= 2.5 l0) under a uniform pressure p gets p per unit
// length of wall (sum_{b >= 1} b^2 w / r^2 = n0 / (2d) per column, times the
// pair's 2p), and a linear p gives its integral at the interface. This is not
// the reaction to Eq. (11)'s wall terms: with p^_i those carry only
// p_j - p^_i (about 3 rho g l0 next to a floor) and the fluid's own terms,
// which do not cancel in pairs, carry most of its weight (measured: 10 % of
// the hydrostatic force). Zero on fluid and dummy particles. Gather-style
// (each wall particle sums over its own fluid neighbours in `nd`).
void wall_pressure_force(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                         std::span<const double> p, double n0, double r_cap, double area, std::span<Vec2> out);

// Collision model (as in the public MPS code of Koshizuka's group): a fluid
// particle i closer than `distance` (m) to a fluid or wall particle j that it
// approaches, (u_i - u_j).e_ij > 0 with e_ij = (x_j - x_i)/r_ij, loses
//   du_i = -(1 + e)/2 ((u_i - u_j).e_ij) e_ij     (equal masses, restitution e).
// Gather form over the pre-collision velocities: the result does not depend
// on the order of particles or threads. Returns the number of colliding pairs.
// `nd` must contain every pair closer than `distance`.
std::size_t collide(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                    std::span<const Vec2> u, double distance, double restitution, std::span<Vec2> out);

}  // namespace mpsfsi
