// Helpers of the fluid tests: square lattices built programmatically.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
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

// An nx x nx lattice moved off its points by up to 0.1 l0 (so that the
// weights differ from pair to pair), its bottom two rows wall particles and
// its top row free surface: the pressure set-up of the PPE tests.
struct LatticeTank {
  std::vector<Vec2> pos;
  std::vector<Role> role;
  std::vector<std::uint8_t> surface;
};
inline LatticeTank lattice_tank(int nx, double l0) {
  LatticeTank t;
  t.pos = lattice(nx, nx, l0);
  for (std::size_t i = 0; i < t.pos.size(); ++i)
    t.pos[i] += Vec2{0.1 * l0 * std::sin(0.7 * static_cast<double>(i)), 0.1 * l0 * std::cos(1.3 * static_cast<double>(i))};
  t.role.assign(t.pos.size(), Role::fluid);
  std::fill(t.role.begin(), t.role.begin() + 2 * nx, Role::wall);
  t.surface.assign(t.pos.size(), 0);
  std::fill(t.surface.end() - nx, t.surface.end(), std::uint8_t{1});
  return t;
}

// max_i |a_i - ref_i| / max_i |ref_i|.
inline double relative_max_difference(std::span<const double> a, std::span<const double> ref) {
  double d = 0.0, r = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    d = std::max(d, std::abs(a[i] - ref[i]));
    r = std::max(r, std::abs(ref[i]));
  }
  return d / r;
}

}  // namespace mpsfsi::test
