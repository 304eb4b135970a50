#include "common/operators.hpp"

#include "common/kernel.hpp"
#include "common/parallel.hpp"

#include <cstddef>

namespace mpsfsi {

namespace {

constexpr double kD = static_cast<double>(kDim);

}  // namespace

void number_density(const NeighbourList& nl, std::span<double> n, double r_cap) {
  const double w_cap = r_cap > 0.0 ? weight(r_cap, nl.re) : 0.0;  // unused without a cap
  for_particles(nl.particles(), [&](std::size_t i) {
    double s = 0.0;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) s += nl.distance[k] < r_cap ? w_cap : nl.w(k);
    n[i] = s;
  });
}

void laplacian(const NeighbourList& nl, std::span<const double> f, Normalisation n,
               std::span<double> out) {
  for_particles(nl.particles(), [&](std::size_t i) {
    double s = 0.0;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
      const double r = nl.distance[k];
      s += (f[nl.index[k]] - f[i]) / (r * r) * nl.w(k);
    }
    out[i] = 2.0 * kD * s / n.at(i);
  });
}

void laplacian_lambda(const NeighbourList& nl, std::span<const double> f, double n0,
                      double lambda0, std::span<double> out) {
  const double c = 2.0 * kD / (lambda0 * n0);
  for_particles(nl.particles(), [&](std::size_t i) {
    double s = 0.0;
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) s += (f[nl.index[k]] - f[i]) * nl.w(k);
    out[i] = c * s;
  });
}

void laplacian_lambda(const NeighbourList& nl, std::span<const Vec2> f, double n0,
                      double lambda0, std::span<Vec2> out) {
  const double c = 2.0 * kD / (lambda0 * n0);
  for_particles(nl.particles(), [&](std::size_t i) {
    Vec2 s{};
    for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) s += (f[nl.index[k]] - f[i]) * nl.w(k);
    out[i] = c * s;
  });
}

namespace {

// Sum over the neighbours of i of term(j, r_ij, t_ij, w_ij), where t_ij is the
// unit vector from i to j: the shared loop of Eqs. (9)-(13).
template <class T, class Term>
inline T pair_sum(const NeighbourList& nl, std::span<const Vec2> pos, std::size_t i, Term&& term) {
  T s{};
  for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
    const std::size_t j = nl.index[k];
    const double r = nl.distance[k];
    s += term(j, r, (pos[j] - pos[i]) / r, nl.w(k));
  }
  return s;
}

}  // namespace

void divergence(const NeighbourList& nl, std::span<const Vec2> pos, std::span<const Vec2> f,
                Normalisation n, std::span<double> out) {
  for_particles(nl.particles(), [&](std::size_t i) {
    const double s = pair_sum<double>(nl, pos, i, [&](std::size_t j, double r, Vec2 t, double w) {
      return dot(f[j] - f[i], t) / r * w;
    });
    out[i] = kD * s / n.at(i);
  });
}

void rotation(const NeighbourList& nl, std::span<const Vec2> pos, std::span<const Vec2> f,
              Normalisation n, std::span<double> out) {
  for_particles(nl.particles(), [&](std::size_t i) {
    const double s = pair_sum<double>(nl, pos, i, [&](std::size_t j, double r, Vec2 t, double w) {
      return dot(f[j] - f[i], perp(t)) / r * w;
    });
    out[i] = kD * s / n.at(i);
  });
}

void gradient(const NeighbourList& nl, std::span<const Vec2> pos, std::span<const double> f,
              Normalisation n, std::span<Vec2> out) {
  for_particles(nl.particles(), [&](std::size_t i) {
    const Vec2 s = pair_sum<Vec2>(nl, pos, i, [&](std::size_t j, double r, Vec2 t, double w) {
      return ((f[j] - f[i]) / r * w) * t;
    });
    out[i] = (kD / n.at(i)) * s;
  });
}

void gradient_sph(const NeighbourList& nl, std::span<const Vec2> pos, std::span<const double> f,
                  Normalisation n, std::span<Vec2> out) {
  for_particles(nl.particles(), [&](std::size_t i) {
    const Vec2 s = pair_sum<Vec2>(nl, pos, i, [&](std::size_t j, double r, Vec2 t, double w) {
      return ((f[j] + f[i]) / r * w) * t;
    });
    out[i] = (kD / n.at(i)) * s;
  });
}

void rotation_sph(const NeighbourList& nl, std::span<const Vec2> pos, std::span<const Vec2> f,
                  Normalisation n, std::span<double> out) {
  for_particles(nl.particles(), [&](std::size_t i) {
    const double s = pair_sum<double>(nl, pos, i, [&](std::size_t j, double r, Vec2 t, double w) {
      return dot(f[j] + f[i], perp(t)) / r * w;
    });
    out[i] = kD * s / n.at(i);
  });
}

}  // namespace mpsfsi
