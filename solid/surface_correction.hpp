// Trapezoid surface correction for particles placed on the surfaces of a body
// (docs/solid.md, "Surface correction"). Not part of the paper: an option
// (`surface: trapezoid`) beside the paper's literal model (`surface: literal`).
//
// With particles on the lattice nodes of a body, as the paper's counts imply
// (85 = 17 x 5 for the 4 x 1 cantilever), a particle on a straight edge stands for
// half a cell and one on a corner for a quarter, but the literal model gives it
// the full cell and full-weight bonds along the edge: the body acts about one
// spacing thicker (41.8 % stiff cantilever at 85 particles). The correction gives
//   - each bond that runs along an edge (both ends on the same edge, the bond
//     parallel to it) half its weight w_ij (Eq. 6), so that n_i, the springs of
//     Eq. (14) and the D and R stencils of Eqs. (15)-(17) all see the half cell;
//   - each particle a volume fraction phi_i = 1 (inside), 1/2 (edge), 1/4 (corner)
//     that scales its mass and its body force.
// Bonds come in +/- pairs along an edge, so a uniform strain still gives zero net
// force on an edge particle (the patch test holds), and the matrix stays
// symmetric. Edges are found on the lattice: a particle misses its neighbour at
// distance l0 along +x, -x, +y or -y. Crack faces are not edges (cut bonds still
// count as neighbours here).
#pragma once

#include <vector>

#include "solid/bonds.hpp"

namespace mpsfsi {

// Halves the weight of every edge bond, recomputes n_i and returns phi_i
// (one per local particle).
std::vector<double> apply_trapezoid_surface(Bonds& b);

}  // namespace mpsfsi
