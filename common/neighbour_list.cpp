#include "common/neighbour_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/candidate_filter.hpp"

namespace mpsfsi {

std::size_t NeighbourList::bytes() const {
  return offset.capacity() * sizeof(std::size_t) + length.capacity() * sizeof(std::uint32_t) +
         index.capacity() * sizeof(std::uint32_t) + distance.capacity() * sizeof(double) +
         block_start.capacity() * sizeof(std::size_t);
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
  const double h = g.cell_size(), inv_h = 1.0 / h;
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
    f(g.start(row + static_cast<std::size_t>(g.cell_x_scan(xi.x - w, inv_h))),
      g.start(row + static_cast<std::size_t>(g.cell_x_scan(xi.x + w, inv_h)) + 1));
  }
}

// Particles of block b of `blocks`: [n b / blocks, n (b + 1) / blocks).
std::size_t block_first(std::size_t n, std::size_t blocks, std::size_t b) { return n * b / blocks; }

// One pass over the blocks (block b on thread b mod threads): row(i, sj, sr)
// puts particle i's neighbours (index, distance, in list order) into the
// scratch vectors, growing them as needed, and returns how many; they are
// copied to the block's room out.block_start[b] .. [b + 1]. needed[b] gets
// the block's pairs. Returns false if a block did not fit (its rows are then
// incomplete; needed is right either way).
template <class Row>
bool fill_blocks(NeighbourList& out, std::size_t n, std::vector<std::size_t>& needed, Row&& row) {
  const std::size_t blocks = needed.size();
  bool fits = true;
#pragma omp parallel reduction(&& : fits)
  {
    std::vector<std::uint32_t> sj;
    std::vector<double> sr;
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    for (auto b = static_cast<std::size_t>(omp_get_thread_num()); b < blocks; b += threads) {
      std::size_t at = out.block_start[b];
      const std::size_t limit = out.block_start[b + 1];
      for (std::size_t i = block_first(n, blocks, b); i < block_first(n, blocks, b + 1); ++i) {
        const std::size_t m = row(i, sj, sr);
        out.offset[i] = at;
        out.length[i] = static_cast<std::uint32_t>(m);
        if (at + m <= limit) {
          std::copy_n(sj.data(), m, out.index.data() + at);
          std::copy_n(sr.data(), m, out.distance.data() + at);
        } else {
          fits = false;
        }
        at += m;
      }
      needed[b] = at - out.block_start[b];
    }
  }
  return fits;
}

// Fills `out` for n particles: in one pass if its blocks (one per thread)
// have room from an earlier build, else (first build, other sizes, or a
// block that outgrew its room) after sizing each block's room to its pairs
// plus 1/64 plus 256 slots. The rows are the same either way.
template <class Row>
void fill_rows(NeighbourList& out, std::size_t n, Row&& row) {
  const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  const std::size_t blocks = std::max<std::size_t>(1, std::min(threads, n));
  const bool laid_out = out.block_start.size() == blocks + 1 && out.offset.size() == n + 1 && out.length.size() == n;
  if (!laid_out) {
    out.offset.assign(n + 1, 0);
    out.length.assign(n, 0);
    out.block_start.assign(blocks + 1, 0);  // no room: the first pass only counts
  }
  std::vector<std::size_t> needed(blocks, 0);
  if (!fill_blocks(out, n, needed, row)) {
    for (std::size_t b = 0; b < blocks; ++b)
      out.block_start[b + 1] = out.block_start[b] + needed[b] + needed[b] / 64 + 256;
    const std::size_t slots = out.block_start[blocks];
    if (slots > out.index.capacity()) {
      // Grown (or the first layout): the old rows are refilled anyway, so they
      // are dropped rather than copied, and 1/16 more is reserved, so that
      // later layouts (rows that gained neighbours) stay in place. Reserved
      // but untouched capacity costs no resident memory.
      out.index.clear();
      out.distance.clear();
      out.index.reserve(slots + slots / 16);
      out.distance.reserve(slots + slots / 16);
    }
    out.index.resize(slots);
    out.distance.resize(slots);
    fill_blocks(out, n, needed, row);  // fits now: the rows are the same
  }
  out.offset[n] = out.block_start[blocks];
  out.pair_count = 0;
  for (std::size_t v : needed) out.pair_count += v;
}

}  // namespace

void build_neighbour_list(const CellGrid& grid, std::span<const Vec2> pos, double re,
                          NeighbourList& out) {
  if (!(re > 0.0) || !std::isfinite(re)) throw std::invalid_argument("build_neighbour_list: radius must be positive");
  const double re2 = re * re;
  out.re = re;
  const auto sorted = grid.sorted();
  const auto spos = grid.sorted_positions();
  // Candidates are compacted into the scratch (common/candidate_filter.hpp),
  // then the distances taken.
  fill_rows(out, pos.size(), [&](std::size_t i, std::vector<std::uint32_t>& sj, std::vector<double>& sr) {
    const Vec2 xi = pos[i];
    const auto self = static_cast<std::uint32_t>(i);
    std::size_t m = 0;
    for_candidate_ranges(grid, xi, re, re2, [&](std::uint32_t a, std::uint32_t b) {
      if (sj.size() < m + (b - a)) {
        sj.resize(2 * (m + (b - a)));
        sr.resize(sj.size());
      }
      m = filter_candidates(spos.data(), sorted.data(), a, b, xi, re2, self, sj.data(), sr.data(), m);
    });
    for (std::size_t q = 0; q < m; ++q) sr[q] = std::sqrt(sr[q]);
    return m;
  });
}

void restrict_neighbour_list(const NeighbourList& big, double re, NeighbourList& out) {
  if (re > big.re) throw std::invalid_argument("restrict_neighbour_list: radius grows");
  out.re = re;
  fill_rows(out, big.particles(), [&](std::size_t i, std::vector<std::uint32_t>& sj, std::vector<double>& sr) {
    const std::size_t len = big.count(i);
    if (sj.size() < len) {
      sj.resize(2 * len);
      sr.resize(sj.size());
    }
    return restrict_kept(big.index.data() + big.begin(i), big.distance.data() + big.begin(i), len, re, sj.data(),
                         sr.data());
  });
}

void brute_force_neighbour_list(std::span<const Vec2> pos, double re, NeighbourList& out) {
  const double re2 = re * re;
  out.re = re;
  out.offset.assign(1, 0);
  out.length.clear();
  out.index.clear();
  out.distance.clear();
  out.block_start.clear();
  for (std::size_t i = 0; i < pos.size(); ++i) {
    for (std::size_t j = 0; j < pos.size(); ++j) {
      if (i == j) continue;
      const double r2 = squared_distance(pos[j] - pos[i]);  // the search's arithmetic
      if (r2 < re2) {
        const double r = std::sqrt(r2);
        out.index.push_back(static_cast<std::uint32_t>(j));
        out.distance.push_back(r);
      }
    }
    out.length.push_back(static_cast<std::uint32_t>(out.index.size() - out.offset.back()));
    out.offset.push_back(out.index.size());
  }
  out.pair_count = out.index.size();
}

}  // namespace mpsfsi
