#include "fluid/surface_pressure.hpp"

#include <algorithm>
#include <cmath>

#include "common/parallel.hpp"

namespace mpsfsi {

void extrapolated_surface_pressure(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                                   std::span<const std::uint8_t> surface, Vec2 g, double rho, double depth,
                                   double min_moment, std::span<double> q) {
  for_particles(nd.particles(), [&](std::size_t i) {
    q[i] = 0.0;
    if (role[i] != Role::fluid || !surface[i]) return;
    Vec2 s{};
    for (std::size_t k = nd.begin(i); k < nd.end(i); ++k) s += nd.w(k) * (pos[nd.index[k]] - pos[i]);
    const double m = std::sqrt(s.x * s.x + s.y * s.y);
    if (!(m >= min_moment)) return;
    const Vec2 n{-s.x / m, -s.y / m};  // outward: away from the neighbours
    q[i] = rho * std::max(0.0, -(g.x * n.x + g.y * n.y)) * depth;
  });
}

}  // namespace mpsfsi
