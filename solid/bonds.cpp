#include "solid/bonds.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/kernel.hpp"
#include "common/neighbour_search.hpp"

namespace mpsfsi {

bool segments_cross(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const double d1 = cross(q - p, a - p);
  const double d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a);
  const double d4 = cross(b - a, q - a);
  // Proper crossing, or a crack end point lying on the bond (touching counts as cut).
  const bool straddle_pq = (d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0) || d1 == 0.0 || d2 == 0.0;
  const bool straddle_ab = (d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0);
  if (!(straddle_pq && straddle_ab)) return false;
  if (d1 == 0.0 && d2 == 0.0) return false;  // collinear: the bond runs along the crack
  return true;
}

Bonds build_bonds(std::span<const Vec2> pos, std::span<const std::uint32_t> members, double re,
                  double l0, const std::vector<CrackSegment>& cracks) {
  Bonds b;
  b.re = re;
  b.l0 = l0;
  b.n0 = square_lattice_constants(l0, re).n0;
  b.particle.assign(members.begin(), members.end());
  const std::size_t n = members.size();
  b.x0.resize(n);
  for (std::size_t k = 0; k < n; ++k) b.x0[k] = pos[members[k]];
  b.offset.assign(n + 1, 0);
  if (n == 0) return b;

  NeighbourSearch search;
  const int h = search.add_radius(re);
  search.rebuild(b.x0);
  const NeighbourList& list = search.list(h);
  // Keep the list's order but sort each particle's partners by index, so that
  // mates are found by binary search.
  std::vector<std::pair<std::uint32_t, double>> row;
  for (std::size_t k = 0; k < n; ++k) {
    row.clear();
    for (std::size_t e = list.begin(k); e < list.end(k); ++e) {
      if (list.distance[e] <= 0.0)
        throw std::invalid_argument("solid particles " + std::to_string(b.particle[k]) + " and " +
                                    std::to_string(b.particle[list.index[e]]) + " coincide");
      if (list.w(e) <= 0.0) continue;
      row.emplace_back(list.index[e], list.distance[e]);
    }
    std::sort(row.begin(), row.end());
    for (const auto& [jj, r] : row) {
      b.j.push_back(jj);
      b.r.push_back(r);
      b.w.push_back(weight(r, re));
      b.t.push_back((b.x0[jj] - b.x0[k]) / r);
      bool cut = false;
      for (const auto& c : cracks)
        if (segments_cross(b.x0[k], b.x0[jj], c.a, c.b)) { cut = true; break; }
      b.alive.push_back(cut ? 0 : 1);
    }
    b.offset[k + 1] = b.j.size();
  }
  b.mate.resize(b.j.size());
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t e = b.offset[k]; e < b.offset[k + 1]; ++e) {
      const std::uint32_t jj = b.j[e];
      const auto first = b.j.begin() + static_cast<std::ptrdiff_t>(b.offset[jj]);
      const auto last = b.j.begin() + static_cast<std::ptrdiff_t>(b.offset[jj + 1]);
      const auto it = std::lower_bound(first, last, static_cast<std::uint32_t>(k));
      if (it == last || *it != k) throw std::logic_error("build_bonds: neighbour list not symmetric");
      b.mate[e] = static_cast<std::uint32_t>(it - b.j.begin());
    }
  }
  b.update_number_density();
  return b;
}

void Bonds::update_number_density() {
  n.assign(size(), 0.0);
  for (std::size_t k = 0; k < size(); ++k)
    for (std::size_t e = offset[k]; e < offset[k + 1]; ++e)
      if (alive[e]) n[k] += w[e];
}

void Bonds::break_bond(std::size_t e) {
  alive[e] = 0;
  alive[mate[e]] = 0;
}

std::size_t Bonds::alive_count() const {
  std::size_t c = 0;
  for (auto a : alive) c += a;
  return c;
}

}  // namespace mpsfsi
