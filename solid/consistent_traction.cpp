#include "solid/consistent_traction.hpp"

#include <array>
#include <cmath>

#include "solid/spring_model.hpp"

namespace mpsfsi {

namespace {

constexpr double kTol = 1e-6;

// Which of the lattice directions +x, -x, +y, -y particle k has no partner at distance l0.
std::array<bool, 4> missing_axis_neighbours(const Bonds& b, std::size_t k) {
  std::array<bool, 4> has{false, false, false, false};
  for (std::size_t e = b.offset[k]; e < b.offset[k + 1]; ++e) {
    if (std::abs(b.r[e] - b.l0) > kTol * b.l0) continue;
    const Vec2 t = b.t[e];
    if (t.x > 1.0 - kTol) has[0] = true;
    if (t.x < -1.0 + kTol) has[1] = true;
    if (t.y > 1.0 - kTol) has[2] = true;
    if (t.y < -1.0 + kTol) has[3] = true;
  }
  return {!has[0], !has[1], !has[2], !has[3]};
}

const std::array<Vec2, 4> kAxes{Vec2{1.0, 0.0}, Vec2{-1.0, 0.0}, Vec2{0.0, 1.0}, Vec2{0.0, -1.0}};

// Uniform strain whose stress (σ = λ tr ε I + 2μ ε, the model's λ) is s.
Sym2 strain_of(const Sym2& s, const Lame& l) {
  const double tr_eps = (s.xx + s.yy) / (2.0 * (l.lambda + l.mu));
  return Sym2{(s.xx - l.lambda * tr_eps) / (2.0 * l.mu), (s.yy - l.lambda * tr_eps) / (2.0 * l.mu),
              s.xy / (2.0 * l.mu)};
}

// Consistent external force (per particle, unit thickness) of the uniform stress s:
// minus the internal force of Eq. (17) of its uniform strain, times the volume l0².
std::vector<Vec2> uniform_state_load(const Bonds& b, std::span<const Lame> lame, const Sym2& s,
                                     const Lame& material) {
  const std::size_t n = b.size();
  const Sym2 eps = strain_of(s, material);
  std::vector<Vec2> u(n), F(n);
  std::vector<double> D(n), R(n);
  for (std::size_t k = 0; k < n; ++k)
    u[k] = Vec2{eps.xx * b.x0[k].x + eps.xy * b.x0[k].y, eps.xy * b.x0[k].x + eps.yy * b.x0[k].y};
  divergence_rotation(b, u, D, R);
  internal_force(b, lame, u, D, R, {}, F);
  for (auto& f : F) f = f * (-b.l0 * b.l0);
  return F;
}

}  // namespace

TractionSpread consistent_traction_shares(const Bonds& b, std::span<const Lame> lame,
                                          std::span<const std::size_t> edge) {
  TractionSpread res;
  if (edge.empty() || b.size() == 0) return res;
  // Outward normal: the lattice direction every edge particle misses (the end
  // particles of a straight edge also miss a second one).
  std::array<std::size_t, 4> votes{0, 0, 0, 0};
  for (std::size_t q = 0; q < edge.size(); ++q) {
    const auto miss = missing_axis_neighbours(b, edge[q]);
    for (std::size_t d = 0; d < 4; ++d) votes[d] += miss[d];
  }
  std::size_t dir = 0;
  for (std::size_t d = 1; d < 4; ++d)
    if (votes[d] > votes[dir]) dir = d;
  if (votes[dir] < edge.size()) return res;  // not a straight lattice edge
  const Vec2 n = kAxes[dir], s = perp(n);
  res.straight = true;
  res.n = n;
  res.s = s;
  const std::size_t opposite = dir ^ 1u;  // +x <-> -x, +y <-> -y
  const Lame material = lame[edge[0]];
  const Sym2 normal_state{n.x * n.x, n.y * n.y, n.x * n.y};
  const Sym2 shear_state{2.0 * n.x * s.x, 2.0 * n.y * s.y, n.x * s.y + n.y * s.x};
  const auto Fn = uniform_state_load(b, lame, normal_state, material);
  const auto Fs = uniform_state_load(b, lame, shear_state, material);
  for (std::size_t q = 0; q < edge.size(); ++q) {
    const std::size_t k = edge[q];
    res.shares.push_back({q, k, Fn[k], Fs[k]});
    // The lattice line straight behind k (along −n), one spacing at a time, as deep as
    // the operator reaches (2 r_e: D and R couple second neighbours) or to the far side.
    const auto depth = static_cast<int>(std::floor(2.0 * b.re / b.l0 + kTol));
    std::size_t cur = k;
    for (int m = 1; m <= depth; ++m) {
      std::size_t next = cur;
      for (std::size_t e = b.offset[cur]; e < b.offset[cur + 1]; ++e)
        if (std::abs(b.r[e] - b.l0) <= kTol * b.l0 && norm(b.t[e] + n) < kTol) next = b.j[e];
      if (next == cur) break;
      cur = next;
      res.shares.push_back({q, cur, Fn[cur], Fs[cur]});
      if (missing_axis_neighbours(b, cur)[opposite]) break;  // reached the far side
    }
  }
  return res;
}

}  // namespace mpsfsi
