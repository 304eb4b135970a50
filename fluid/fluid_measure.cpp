#include "fluid/fluid_measure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/kernel.hpp"

namespace mpsfsi {

double leading_edge(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                    double floor_y, double band, int min_neighbours, double l0) {
  double x = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pos.size(); ++i) {
    if (role[i] != Role::fluid) continue;
    if (pos[i].y > floor_y + band) continue;
    if (static_cast<int>(nd.count(i)) < min_neighbours) continue;
    x = std::max(x, pos[i].x);
  }
  return x + 0.5 * l0;
}

double pressure_at_point(std::span<const Role> role, std::span<const Vec2> pos, std::span<const double> p,
                         Vec2 x, double radius) {
  double sw = 0.0, swp = 0.0;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    if (role[i] == Role::dummy) continue;
    const double r = norm(pos[i] - x);
    if (r >= radius) continue;
    // A particle exactly at the point would have w = inf: cap r at 1e-3 radius.
    const double w = weight(std::max(r, 1e-3 * radius), radius);
    sw += w;
    swp += w * p[i];
  }
  return sw > 0.0 ? swp / sw : std::numeric_limits<double>::quiet_NaN();
}

double wave_number(double omega, double depth, double g) {
  // Start from the deep-water k = omega^2/g (or the shallow one, whichever is
  // larger), then Newton on f(k) = g k tanh(kh) - omega^2.
  double k = std::max(omega * omega / g, omega / std::sqrt(g * depth));
  for (int it = 0; it < 100; ++it) {
    const double th = std::tanh(k * depth);
    const double f = g * k * th - omega * omega;
    const double df = g * th + g * k * depth * (1.0 - th * th);
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) < 1e-14 * k) break;
  }
  return k;
}

double piston_wave_height(double stroke, double omega, double depth, double g) {
  const double kh = wave_number(omega, depth, g) * depth;
  return stroke * 2.0 * (std::cosh(2.0 * kh) - 1.0) / (std::sinh(2.0 * kh) + 2.0 * kh);
}

double front_rms(const std::vector<std::pair<double, double>>& front, const Curve& ref, const FrontGeometry& geo,
                 double stretch, int& points) {
  const double tscale = std::sqrt(2.0 * geo.g / geo.column_width);
  double se = 0.0, sr = 0.0;
  points = 0;
  if (front.empty()) return std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < ref.x.size(); ++k) {
    const double T = ref.x[k];
    if (T > geo.t_max || T <= 0.0) continue;
    const double t = T / (stretch * tscale);
    if (t > front.back().first) continue;
    // Front at time t: linear interpolation in the recorded history.
    auto it = std::lower_bound(front.begin(), front.end(), t, [](const auto& a, double v) { return a.first < v; });
    double x = it->second;
    if (it != front.begin()) {
      const auto& a = *(it - 1);
      const double s = (t - a.first) / (it->first - a.first);
      x = a.second + s * (it->second - a.second);
    }
    const double z = (x - geo.wall_x) / geo.column_width;
    se += (z - ref.y[k]) * (z - ref.y[k]);
    sr += ref.y[k] * ref.y[k];
    ++points;
  }
  return points > 0 ? std::sqrt(se / sr) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace mpsfsi
