#include "common/neighbour_list.hpp"

#include <cmath>
#include <stdexcept>


namespace mpsfsi {

std::size_t NeighbourList::bytes() const {
  return offset.capacity() * sizeof(std::size_t) + index.capacity() * sizeof(std::uint32_t) +
         distance.capacity() * sizeof(double);
}

namespace {

// Calls f(a, b) for the ranges [a, b) of sorted order (the grid's sorted()
// and sorted_positions()) that may hold a j with |x_j - x_i| < re. The
// grid's cells may be smaller than re: each row of cells within re of x_i in
// y is scanned only over the x-range that the circle of radius re around x_i
// covers at that row's nearest y (cells of a row are contiguous in sorted
// order), so about pi re^2 plus a rim of one cell is scanned instead of
// (3 re)^2. The range is widened by a relative 1e-9 of the cell so that a
// rounding of the band edges never drops a pair; the caller tests every
// candidate exactly (r2 < re2).
template <class F>
inline void for_candidate_ranges(const CellGrid& g, const Vec2& xi, double re, double re2, F&& f) {
  const double h = g.cell_size();
  const double oy = g.origin().y;
  const double slack = 1e-9 * h;
  const int y0 = g.cell_y(xi.y - re), y1 = g.cell_y(xi.y + re);
  for (int y = y0; y <= y1; ++y) {
    const double lo = oy + static_cast<double>(y) * h, hi = lo + h;
    double gy = xi.y < lo ? lo - xi.y : (xi.y > hi ? xi.y - hi : 0.0);
    gy = gy > slack ? gy - slack : 0.0;
    const double w2 = re2 - gy * gy;
    if (w2 <= 0.0) continue;
    const double w = std::sqrt(w2) + slack;
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(g.nx());
    f(g.start(row + static_cast<std::size_t>(g.cell_x(xi.x - w))),
      g.start(row + static_cast<std::size_t>(g.cell_x(xi.x + w)) + 1));
  }
}

void resize_pairs(NeighbourList& out, std::size_t pairs) {
  out.index.resize(pairs);
  out.distance.resize(pairs);
}

}  // namespace

void build_neighbour_list(const CellGrid& grid, std::span<const Vec2> pos, double re,
                          NeighbourList& out) {
  if (!(re > 0.0) || !std::isfinite(re)) throw std::invalid_argument("build_neighbour_list: radius must be positive");
  const double re2 = re * re;
  const auto n = static_cast<std::ptrdiff_t>(pos.size());
  out.re = re;
  out.offset.resize(pos.size() + 1);
  out.offset[0] = 0;
  const auto sorted = grid.sorted();
  const auto spos = grid.sorted_positions();
  // Both passes test candidates without a branch (about half the candidates
  // are neighbours, so a branch would be mispredicted often).
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec2 xi = pos[i];
    const auto self = static_cast<std::uint32_t>(i);
    std::size_t c = 0;
    for_candidate_ranges(grid, xi, re, re2, [&](std::uint32_t a, std::uint32_t b) {
      for (std::uint32_t k = a; k < b; ++k) {
        const Vec2 d = spos[k] - xi;
        c += static_cast<std::size_t>((d.x * d.x + d.y * d.y < re2) & (sorted[k] != self));
      }
    });
    out.offset[i + 1] = c;
  }
  for (std::ptrdiff_t i = 0; i < n; ++i) out.offset[i + 1] += out.offset[i];
  resize_pairs(out, out.offset[pos.size()]);
#pragma omp parallel
  {
    // Candidates are compacted into a per-thread scratch (written whether
    // they pass or not), then the particle's neighbours are copied out.
    std::vector<std::uint32_t> sj;
    std::vector<double> sr2;
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const Vec2 xi = pos[i];
      const auto self = static_cast<std::uint32_t>(i);
      std::size_t m = 0;
      for_candidate_ranges(grid, xi, re, re2, [&](std::uint32_t a, std::uint32_t b) {
        if (sj.size() < m + (b - a)) {
          sj.resize(2 * (m + (b - a)));
          sr2.resize(sj.size());
        }
        for (std::uint32_t k = a; k < b; ++k) {
          const Vec2 d = spos[k] - xi;
          const double r2 = d.x * d.x + d.y * d.y;
          sj[m] = sorted[k];
          sr2[m] = r2;
          m += static_cast<std::size_t>((r2 < re2) & (sorted[k] != self));
        }
      });
      const std::size_t o = out.offset[i];
      for (std::size_t q = 0; q < m; ++q) {
        out.index[o + q] = sj[q];
        out.distance[o + q] = std::sqrt(sr2[q]);
      }
    }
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
  for (std::size_t i = 0; i < pos.size(); ++i) {
    for (std::size_t j = 0; j < pos.size(); ++j) {
      if (i == j) continue;
      const Vec2 d = pos[j] - pos[i];
      const double r2 = d.x * d.x + d.y * d.y;
      if (r2 < re2) {
        const double r = std::sqrt(r2);
        out.index.push_back(static_cast<std::uint32_t>(j));
        out.distance.push_back(r);
      }
    }
    out.offset.push_back(out.index.size());
  }
}

}  // namespace mpsfsi
