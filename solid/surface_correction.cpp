#include "solid/surface_correction.hpp"

#include <cmath>
#include <cstdint>

namespace mpsfsi {

namespace {

// For one axis: +1 if only the + neighbour is missing, -1 if only the - one, 0 if
// both are there (inside) or both are missing (a one-particle-thick strip).
int missing_side(bool plus, bool minus) {
  if (plus == minus) return 0;
  return plus ? -1 : +1;
}

}  // namespace

std::vector<double> apply_trapezoid_surface(Bonds& b) {
  const std::size_t n = b.size();
  const double tol = 1e-6;
  std::vector<std::int8_t> mx(n, 0), my(n, 0);
  std::vector<double> phi(n, 1.0);
  for (std::size_t k = 0; k < n; ++k) {
    bool px = false, nx = false, py = false, ny = false;
    for (std::size_t e = b.offset[k]; e < b.offset[k + 1]; ++e) {
      if (std::abs(b.r[e] - b.l0) > tol * b.l0) continue;
      const Vec2 t = b.t[e];
      if (t.x > 1.0 - tol) px = true;
      if (t.x < -1.0 + tol) nx = true;
      if (t.y > 1.0 - tol) py = true;
      if (t.y < -1.0 + tol) ny = true;
    }
    mx[k] = static_cast<std::int8_t>(missing_side(px, nx));
    my[k] = static_cast<std::int8_t>(missing_side(py, ny));
    phi[k] = (mx[k] != 0 ? 0.5 : 1.0) * (my[k] != 0 ? 0.5 : 1.0);
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t e = b.offset[k]; e < b.offset[k + 1]; ++e) {
      const std::size_t j = b.j[e];
      const Vec2 t = b.t[e];
      const bool along_y_edge = std::abs(t.y) < tol && my[k] != 0 && my[k] == my[j];
      const bool along_x_edge = std::abs(t.x) < tol && mx[k] != 0 && mx[k] == mx[j];
      if (along_y_edge || along_x_edge) b.w[e] *= 0.5;
    }
  }
  b.update_number_density();
  return phi;
}

}  // namespace mpsfsi
