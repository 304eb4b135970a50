// The MPS weight function and the lattice constants n0 and lambda0.
#pragma once

#include <limits>

namespace mpsfsi {

// Eq. (6): w(r) = re/r - 1 for r <= re, 0 beyond.
//   r  = r_ij, the distance between particles i and j
//   re = r_e, the radius of the weight function
// w(re) = 0, so a pair at exactly r = re contributes nothing; the neighbour
// lists leave such pairs out (they hold only pairs with r < re). At r = 0 the
// weight is +inf: coincident particles are an error the run must report.
inline double weight(double r, double re) {
  if (r >= re) return 0.0;
  if (r <= 0.0) return std::numeric_limits<double>::infinity();
  return re / r - 1.0;
}

struct LatticeConstants {
  double n0 = 0.0;       // Eq. (7) at an interior particle of the full lattice
  double lambda0 = 0.0;  // sum r^2 w / sum w (Koshizuka & Oka 1996), in m^2
  int neighbours = 0;    // pairs with w > 0, i.e. 0 < r < re
};

// n0 and lambda0 of an interior particle of the square lattice of spacing l0
// (the initial arrangement of every scene), for weight radius re.
LatticeConstants square_lattice_constants(double l0, double re);

}  // namespace mpsfsi
