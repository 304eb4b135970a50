// Helpers for the solid tests: lattice blocks built programmatically.
#pragma once

#include <cstdint>
#include <numeric>
#include <vector>

#include "common/vec.hpp"
#include "solid/bonds.hpp"

namespace mpsfsi::test {

// nx x ny lattice points (x0 + a l0, y0 + b l0), row-major in a.
inline std::vector<Vec2> lattice(int nx, int ny, double l0, Vec2 origin = {}) {
  std::vector<Vec2> p;
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) p.push_back(origin + Vec2{a * l0, b * l0});
  return p;
}

inline Bonds lattice_bonds(const std::vector<Vec2>& p, double l0, double re_over_l0,
                           const std::vector<CrackSegment>& cracks = {}) {
  std::vector<std::uint32_t> m(p.size());
  std::iota(m.begin(), m.end(), 0u);
  return build_bonds(p, m, re_over_l0 * l0, l0, cracks);
}

}  // namespace mpsfsi::test
