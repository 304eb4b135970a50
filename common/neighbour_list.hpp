// NeighbourList: flat CSR lists of neighbours for one interaction radius.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/cell_grid.hpp"
#include "common/vec.hpp"

namespace mpsfsi {

// For particle i, entries offset[i] .. offset[i+1] hold every j != i with
// 0 <= r_ij < re: its index and the distance r_ij; w(k) is the weight
// w(r_ij) of Eq. (6), computed from the distance when asked (the same
// expression as weight(r, re), so bitwise the same; storing it cost 8 bytes
// per pair, ~450 bytes per fluid particle: issue 4's memory target). Pairs at
// exactly r = re have w = 0 and are left out. Within a list, neighbours come
// in a fixed order (cell by cell, then by index, for the cells of the grid it
// was built from), the same for any number of threads, so every gather loop
// over a list is deterministic.
struct NeighbourList {
  double re = 0.0;
  std::vector<std::size_t> offset{0};
  std::vector<std::uint32_t> index;
  std::vector<double> distance;

  // w(r) = re / r - 1 (Eq. 6) of entry k; r < re for every entry.
  double w(std::size_t k) const { return re / distance[k] - 1.0; }

  std::size_t particles() const { return offset.size() - 1; }
  std::size_t pairs() const { return index.size(); }
  std::size_t begin(std::size_t i) const { return offset[i]; }
  std::size_t end(std::size_t i) const { return offset[i + 1]; }
  std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i]; }
  std::span<const std::uint32_t> neighbours(std::size_t i) const {
    return {index.data() + offset[i], count(i)};
  }
  // Bytes held by the list's arrays.
  std::size_t bytes() const;
};

// Builds the list for radius re from a grid of any cell size (the cells that
// the circle of radius re covers are scanned). OpenMP over particles: a
// counting pass, a prefix sum, a filling pass.
void build_neighbour_list(const CellGrid& grid, std::span<const Vec2> pos, double re,
                          NeighbourList& out);

// Derives the list for a smaller radius re <= big.re by filtering `big`
// (cheaper than a second grid search; same order as `big`).
void restrict_neighbour_list(const NeighbourList& big, double re, NeighbourList& out);

// The O(N^2) reference: same predicate (r < re), j in increasing order. Tests only.
void brute_force_neighbour_list(std::span<const Vec2> pos, double re, NeighbourList& out);

}  // namespace mpsfsi
