// Closed-form references the solid cases check against (refdata/README.md).
#pragma once

#include "common/vec.hpp"
#include "solid/lame.hpp"

namespace mpsfsi {

// Timoshenko & Goodier cantilever (refdata README): length L, depth h, unit thickness,
// end load P in +y at x = L as a parabolic shear traction, x from the support, y from
// the neutral axis. Plane stress with (E, ν); plane strain uses E/(1−ν²), ν/(1−ν).
// The support of Eq. (31) is this field at x = 0 (with P in −y the paper's signs).
struct TimoshenkoBeam {
  double P = 0.0, L = 0.0, h = 0.0, E = 0.0, nu = 0.0;
  Plane plane = Plane::stress;
  double inertia() const { return h * h * h / 12.0; }
  double e_eff() const { return plane == Plane::stress ? E : E / (1.0 - nu * nu); }
  double nu_eff() const { return plane == Plane::stress ? nu : nu / (1.0 - nu); }
  // u(x, y) = −(P y/(6EI)) [(6L − 3x) x + (2+ν) y²],
  // v(x, y) = (P/(6EI)) [3ν y² (L − x) + (3L − x) x²] + (1+ν) P h² x/(4EI).
  Vec2 displacement(double x, double y) const;
  double tip_deflection() const;  // v(L, 0) = PL³/(3EI) + (1+ν)PLh²/(4EI)
  double sigma_xx(double x, double y) const { return -P * (L - x) * y / inertia(); }
  double tau_xy(double y) const { return P * (h * h / 4.0 - y * y) / (2.0 * inertia()); }
};

}  // namespace mpsfsi
