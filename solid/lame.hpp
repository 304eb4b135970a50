// Lamé constants of the spring model, Eqs. (2)-(3).
#pragma once

#include <string_view>

namespace mpsfsi {

enum class Plane { stress, strain };

struct Lame {
  double lambda = 0.0;  // λ of Eq. (2) (plane stress) or the 3D λ (plane strain)
  double mu = 0.0;      // μ of Eq. (3), the shear modulus
};

// Eq. (2)-(3): E = Young's modulus `young`, ν = Poisson's ratio `poisson`.
// Plane stress (the paper's choice): λ = νE / ((1+ν)(1−ν)).
// Plane strain: λ = νE / ((1+ν)(1−2ν)). μ = E / (2(1+ν)) in both.
inline Lame lame_constants(double young, double poisson, Plane plane) {
  Lame l;
  l.mu = young / (2.0 * (1.0 + poisson));
  l.lambda = plane == Plane::stress ? poisson * young / ((1.0 + poisson) * (1.0 - poisson))
                                    : poisson * young / ((1.0 + poisson) * (1.0 - 2.0 * poisson));
  return l;
}

// P-wave speed of the 2D model, sqrt((λ + 2μ)/ρ), m/s.
double p_wave_speed(const Lame& l, double density);

}  // namespace mpsfsi
