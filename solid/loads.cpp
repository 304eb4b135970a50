#include "solid/loads.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mpsfsi {

std::vector<Vec2> edge_forces(std::span<const Vec2> x, const std::function<Vec2(const Vec2&)>& traction,
                              double fallback_length, std::optional<Vec2> resultant) {
  const std::size_t n = x.size();
  std::vector<Vec2> F(n);
  if (n == 0) return F;
  std::vector<double> len(n, fallback_length);
  if (n >= 2) {
    // Direction of the edge: from the first to the farthest particle.
    Vec2 dir{};
    double best = 0.0;
    for (std::size_t k = 1; k < n; ++k)
      if (norm2(x[k] - x[0]) > best) { best = norm2(x[k] - x[0]); dir = x[k] - x[0]; }
    dir = dir / std::sqrt(best);
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return dot(x[a], dir) < dot(x[b], dir); });
    for (std::size_t q = 0; q < n; ++q) {
      const double s = dot(x[order[q]], dir);
      const double lo = q > 0 ? dot(x[order[q - 1]], dir) : s;
      const double hi = q + 1 < n ? dot(x[order[q + 1]], dir) : s;
      len[order[q]] = 0.5 * (hi - lo);
    }
  }
  for (std::size_t k = 0; k < n; ++k) F[k] = traction(x[k]) * len[k];
  if (resultant) scale_to_resultant(F, *resultant);
  return F;
}

std::function<Vec2(const Vec2&)> traction_profile(const Vec2& value, bool parabolic, std::span<const Vec2> x,
                                                  bool clip) {
  Vec2 lo = x.empty() ? Vec2{} : x[0], hi = lo;
  for (const auto& p : x) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const bool along_y = (hi.y - lo.y) >= (hi.x - lo.x);
  const double mid = along_y ? 0.5 * (lo.y + hi.y) : 0.5 * (lo.x + hi.x);
  const double half = std::max(1e-300, 0.5 * (along_y ? hi.y - lo.y : hi.x - lo.x));
  return [=](const Vec2& p) {
    const double s = ((along_y ? p.y : p.x) - mid) / half;
    if (clip && std::abs(s) > 1.0 + 1e-9) return Vec2{};
    return parabolic ? value * (1.0 - s * s) : value;
  };
}

void scale_to_resultant(std::span<Vec2> F, const Vec2& resultant) {
  Vec2 sum{};
  for (const auto& f : F) sum += f;
  const bool use_x = std::abs(resultant.x) >= std::abs(resultant.y);
  const double have = use_x ? sum.x : sum.y, want = use_x ? resultant.x : resultant.y;
  if (have != 0.0)
    for (auto& f : F) f *= want / have;
}

}  // namespace mpsfsi
