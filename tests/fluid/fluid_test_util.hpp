// Helpers of the fluid tests: square lattices built programmatically.
#pragma once

#include <vector>

#include "common/neighbour_list.hpp"
#include "common/neighbour_search.hpp"
#include "common/vec.hpp"
#include "fluid/mps_kernels.hpp"

namespace mpsfsi::test {

// Index of the lattice point (a, b) of an nx-wide lattice built by lattice().
inline std::size_t at(int a, int b, int nx) { return static_cast<std::size_t>(b * nx + a); }

// nx x ny lattice points of spacing l0 from (0,0), row by row.
inline std::vector<Vec2> lattice(int nx, int ny, double l0) {
  std::vector<Vec2> p;
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) p.push_back({a * l0, b * l0});
  return p;
}

inline NeighbourList list_for(const std::vector<Vec2>& pos, double re) {
  NeighbourSearch s;
  s.add_radius(re);
  s.rebuild(pos);
  return s.list(0);
}

}  // namespace mpsfsi::test
