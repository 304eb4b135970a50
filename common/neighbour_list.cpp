#include "common/neighbour_list.hpp"

#include <cmath>
#include <stdexcept>

#include "common/kernel.hpp"

namespace mpsfsi {

std::size_t NeighbourList::bytes() const {
  return offset.capacity() * sizeof(std::size_t) + index.capacity() * sizeof(std::uint32_t) +
         (distance.capacity() + weight.capacity()) * sizeof(double);
}

namespace {

// Calls f(j, r2) for every j != i with r2 = |x_j - x_i|^2 < re2, cell by cell.
template <class F>
inline void for_candidates(const CellGrid& g, const Vec2& xi, std::uint32_t i, double re2, F&& f) {
  const int cx = g.cell_x(xi.x), cy = g.cell_y(xi.y);
  const int x0 = cx > 0 ? cx - 1 : 0, x1 = cx + 1 < g.nx() ? cx + 1 : cx;
  const int y0 = cy > 0 ? cy - 1 : 0, y1 = cy + 1 < g.ny() ? cy + 1 : cy;
  const auto sorted = g.sorted();
  const auto spos = g.sorted_positions();
  for (int y = y0; y <= y1; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * g.nx();
    // Cells x0..x1 of a row are contiguous in sorted order.
    const std::uint32_t a = g.start(row + x0), b = g.start(row + x1 + 1);
    for (std::uint32_t k = a; k < b; ++k) {
      const Vec2 d = spos[k] - xi;
      const double r2 = d.x * d.x + d.y * d.y;
      if (r2 < re2 && sorted[k] != i) f(sorted[k], r2);
    }
  }
}

void resize_pairs(NeighbourList& out, std::size_t pairs) {
  out.index.resize(pairs);
  out.distance.resize(pairs);
  out.weight.resize(pairs);
}

}  // namespace

void build_neighbour_list(const CellGrid& grid, std::span<const Vec2> pos, double re,
                          NeighbourList& out) {
  if (re > grid.cell_size() * (1.0 + 1e-12))
    throw std::invalid_argument("build_neighbour_list: radius exceeds the cell size");
  const double re2 = re * re;
  const auto n = static_cast<std::ptrdiff_t>(pos.size());
  out.re = re;
  out.offset.resize(pos.size() + 1);
  out.offset[0] = 0;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    std::size_t c = 0;
    for_candidates(grid, pos[i], static_cast<std::uint32_t>(i), re2,
                   [&](std::uint32_t, double) { ++c; });
    out.offset[i + 1] = c;
  }
  for (std::ptrdiff_t i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
  resize_pairs(out, out.offset[pos.size()]);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    std::size_t k = out.offset[i];
    for_candidates(grid, pos[i], static_cast<std::uint32_t>(i), re2,
                   [&](std::uint32_t j, double r2) {
                     const double r = std::sqrt(r2);
                     out.index[k] = j;
                     out.distance[k] = r;
                     out.weight[k] = weight(r, re);
                     ++k;
                   });
  }
}

void restrict_neighbour_list(const NeighbourList& big, double re, NeighbourList& out) {
  if (re > big.re) throw std::invalid_argument("restrict_neighbour_list: radius grows");
  const auto n = static_cast<std::ptrdiff_t>(big.particles());
  out.re = re;
  out.offset.resize(big.offset.size());
  out.offset[0] = 0;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    std::size_t c = 0;
    for (std::size_t k = big.begin(i); k < big.end(i); ++k) c += big.distance[k] < re;
    out.offset[i + 1] = c;
  }
  for (std::ptrdiff_t i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
  resize_pairs(out, out.offset[big.particles()]);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    std::size_t o = out.offset[i];
    for (std::size_t k = big.begin(i); k < big.end(i); ++k) {
      const double r = big.distance[k];
      if (r < re) {
        out.index[o] = big.index[k];
        out.distance[o] = r;
        out.weight[o] = weight(r, re);
        ++o;
      }
    }
  }
}

void brute_force_neighbour_list(std::span<const Vec2> pos, double re, NeighbourList& out) {
  const double re2 = re * re;
  out.re = re;
  out.offset.assign(1, 0);
  out.index.clear();
  out.distance.clear();
  out.weight.clear();
  for (std::size_t i = 0; i < pos.size(); ++i) {
    for (std::size_t j = 0; j < pos.size(); ++j) {
      if (i == j) continue;
      const Vec2 d = pos[j] - pos[i];
      const double r2 = d.x * d.x + d.y * d.y;
      if (r2 < re2) {
        const double r = std::sqrt(r2);
        out.index.push_back(static_cast<std::uint32_t>(j));
        out.distance.push_back(r);
        out.weight.push_back(weight(r, re));
      }
    }
    out.offset.push_back(out.index.size());
  }
}

}  // namespace mpsfsi
