#include "solid/spring_model.hpp"

#include <cmath>

namespace mpsfsi {

double p_wave_speed(const Lame& l, double density) {
  return std::sqrt((l.lambda + 2.0 * l.mu) / density);
}

void divergence_rotation(const Bonds& b, std::span<const Vec2> u, std::span<double> D,
                         std::span<double> R) {
  const std::size_t n = b.size();
#pragma omp parallel for schedule(static) if (n > 20000)
  for (std::size_t i = 0; i < n; ++i) {
    double d = 0.0, r = 0.0;
    for (std::size_t e = b.offset[i]; e < b.offset[i + 1]; ++e) {
      if (!b.alive[e]) continue;
      const Vec2 du = u[b.j[e]] - u[i];
      const double c = b.w[e] / b.r[e];
      d += dot(du, b.t[e]) * c;
      r += dot(du, perp(b.t[e])) * c;
    }
    const double scale = b.n[i] > 0.0 ? kDim / b.n[i] : 0.0;
    D[i] = d * scale;
    R[i] = r * scale;
  }
}

PairStress pair_stress(const Bonds& b, std::span<const Lame> lame, std::span<const Vec2> u,
                       std::span<const double> D, std::span<const double> R,
                       std::span<const Sym2> eig, std::size_t i, std::size_t e) {
  const std::size_t j = b.j[e];
  const Vec2 t = b.t[e];
  const Vec2 du = u[j] - u[i];
  const double two_mu = lame[i].mu + lame[j].mu;
  double en = 0.0, es = 0.0, tri = 0.0, trj = 0.0;
  if (!eig.empty()) {
    const Sym2 m{0.5 * (eig[i].xx + eig[j].xx), 0.5 * (eig[i].yy + eig[j].yy),
                 0.5 * (eig[i].xy + eig[j].xy)};
    en = m.nn(t);
    es = m.sn(t);
    tri = eig[i].trace();
    trj = eig[j].trace();
  }
  PairStress p;
  p.sigma = two_mu * (dot(du, t) / b.r[e] - en) +
            0.5 * (lame[i].lambda * (D[i] - tri) + lame[j].lambda * (D[j] - trj));
  p.tau = two_mu * (dot(du, perp(t)) / b.r[e] - es) - 0.5 * (lame[i].mu * R[i] + lame[j].mu * R[j]);
  return p;
}

void internal_force(const Bonds& b, std::span<const Lame> lame, std::span<const Vec2> u,
                    std::span<const double> D, std::span<const double> R,
                    std::span<const Sym2> eig, std::span<Vec2> F) {
  const std::size_t n = b.size();
  const double c0 = 2.0 * kDim / b.n0;
#pragma omp parallel for schedule(static) if (n > 20000)
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 f{};
    for (std::size_t e = b.offset[i]; e < b.offset[i + 1]; ++e) {
      if (!b.alive[e]) continue;
      const PairStress p = pair_stress(b, lame, u, D, R, eig, i, e);
      f += (p.sigma * b.t[e] + p.tau * perp(b.t[e])) * (c0 * b.w[e] / b.r[e]);
    }
    F[i] = f;
  }
}

void particle_stress(const Bonds& b, std::span<const Lame> lame, std::span<const Vec2> u,
                     std::span<const double> D, std::span<const double> R,
                     std::span<const Sym2> eig, std::span<Sym2> stress) {
  const std::size_t n = b.size();
#pragma omp parallel for schedule(static) if (n > 20000)
  for (std::size_t i = 0; i < n; ++i) {
    // Unknowns (σx, σy, τxy); rows [tx, 0, ty] -> g.x and [0, ty, tx] -> g.y.
    double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    double rhs[3] = {0, 0, 0};
    for (std::size_t e = b.offset[i]; e < b.offset[i + 1]; ++e) {
      if (!b.alive[e]) continue;
      const PairStress p = pair_stress(b, lame, u, D, R, eig, i, e);
      const Vec2 t = b.t[e];
      const Vec2 g = p.sigma * t + p.tau * perp(t);
      const double w = b.w[e];
      const double r1[3] = {t.x, 0.0, t.y};
      const double r2[3] = {0.0, t.y, t.x};
      for (int a = 0; a < 3; ++a) {
        for (int c = 0; c < 3; ++c) m[a][c] += w * (r1[a] * r1[c] + r2[a] * r2[c]);
        rhs[a] += w * (r1[a] * g.x + r2[a] * g.y);
      }
    }
    // Solve the 3x3 system by Cramer's rule; a degenerate neighbourhood gives zero.
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (!(std::abs(det) > 1e-12)) {
      stress[i] = Sym2{};
      continue;
    }
    double x[3];
    for (int k = 0; k < 3; ++k) {
      double mk[3][3];
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) mk[a][c] = (c == k) ? rhs[a] : m[a][c];
      x[k] = (mk[0][0] * (mk[1][1] * mk[2][2] - mk[1][2] * mk[2][1]) -
              mk[0][1] * (mk[1][0] * mk[2][2] - mk[1][2] * mk[2][0]) +
              mk[0][2] * (mk[1][0] * mk[2][1] - mk[1][1] * mk[2][0])) /
             det;
    }
    stress[i] = Sym2{x[0], x[1], x[2]};
  }
}

double von_mises(const Sym2& s, Plane plane, double nu_z) {
  const double sz = plane == Plane::strain ? nu_z * (s.xx + s.yy) : 0.0;
  const double a = s.xx - s.yy, bb = s.yy - sz, c = sz - s.xx;
  return std::sqrt(0.5 * (a * a + bb * bb + c * c) + 3.0 * s.xy * s.xy);
}

}  // namespace mpsfsi
