#include "solid/analytic.hpp"

namespace mpsfsi {

Vec2 TimoshenkoBeam::displacement(double x, double y) const {
  const double E_ = e_eff(), n = nu_eff(), I = inertia();
  const double ux = -(P * y / (6.0 * E_ * I)) * ((6.0 * L - 3.0 * x) * x + (2.0 + n) * y * y);
  const double uy = (P / (6.0 * E_ * I)) * (3.0 * n * y * y * (L - x) + (3.0 * L - x) * x * x) +
                    (1.0 + n) * P * h * h * x / (4.0 * E_ * I);
  return {ux, uy};
}

double TimoshenkoBeam::tip_deflection() const { return displacement(L, 0.0).y; }

}  // namespace mpsfsi
