#include "common/kernel.hpp"

#include <cmath>

namespace mpsfsi {

LatticeConstants square_lattice_constants(double l0, double re) {
  LatticeConstants c;
  const int m = static_cast<int>(std::ceil(re / l0)) + 1;
  double sum_w = 0.0, sum_r2w = 0.0;
  for (int a = -m; a <= m; ++a) {
    for (int b = -m; b <= m; ++b) {
      if (a == 0 && b == 0) continue;
      const double r = l0 * std::sqrt(static_cast<double>(a * a + b * b));
      const double w = weight(r, re);
      if (w <= 0.0) continue;
      sum_w += w;
      sum_r2w += r * r * w;
      ++c.neighbours;
    }
  }
  c.n0 = sum_w;
  c.lambda0 = sum_w > 0.0 ? sum_r2w / sum_w : 0.0;
  return c;
}

}  // namespace mpsfsi
