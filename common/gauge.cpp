#include "common/gauge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpsfsi {

GaugeReading read_gauge(std::span<const Kind> kind, std::span<const Vec2> pos, double x, double l0) {
  double top = -std::numeric_limits<double>::infinity();
  std::size_t count = 0;
  for (std::size_t i = 0; i < pos.size(); ++i)
    if (kind[i] == Kind::fluid && std::abs(pos[i].x - x) < l0) {
      top = std::max(top, pos[i].y);
      ++count;
    }
  return {top + 0.5 * l0, count};
}

}  // namespace mpsfsi
