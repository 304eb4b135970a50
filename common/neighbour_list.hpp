// NeighbourList: flat lists of neighbours for one interaction radius.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/cell_grid.hpp"
#include "common/vec.hpp"

namespace mpsfsi {

// For particle i, entries begin(i) .. end(i) hold every j != i with
// 0 <= r_ij < re: its index and the distance r_ij; w(k) is the weight
// w(r_ij) of Eq. (6), computed from the distance when asked (the same
// expression as weight(r, re), so bitwise the same; storing it cost 8 bytes
// per pair, ~450 bytes per fluid particle: issue 4's memory target). Pairs at
// exactly r = re have w = 0 and are left out. Within a list, neighbours come
// in a fixed order (cell by cell, then by index, for the cells of the grid it
// was built from), the same for any number of threads, so every gather loop
// over a list is deterministic.
//
// Layout: rows lie in particle order, row i at offset[i] with length[i]
// entries. The rows of one thread's block of particles are contiguous; after
// each block the arrays may hold a few unused slots (the room that lets
// build_neighbour_list fill the list in one pass, see there), so end(i) is
// offset[i] + length[i], not offset[i + 1]. Loops go through begin/end.
struct NeighbourList {
  double re = 0.0;
  std::vector<std::size_t> offset{0};  // particles() + 1; offset.back() = the slots in use or reserved
  std::vector<std::uint32_t> length;   // entries of each row
  std::vector<std::uint32_t> index;
  std::vector<double> distance;
  std::size_t pair_count = 0;          // sum of length
  // build_neighbour_list's room per block of particles (block b: slots
  // block_start[b] .. block_start[b + 1]); empty until the first build.
  std::vector<std::size_t> block_start;

  // w(r) = re / r - 1 (Eq. 6) of entry k; r < re for every entry.
  double w(std::size_t k) const { return re / distance[k] - 1.0; }

  std::size_t particles() const { return offset.size() - 1; }
  std::size_t pairs() const { return pair_count; }
  std::size_t begin(std::size_t i) const { return offset[i]; }
  std::size_t end(std::size_t i) const { return offset[i] + length[i]; }
  std::size_t count(std::size_t i) const { return length[i]; }
  std::span<const std::uint32_t> neighbours(std::size_t i) const {
    return {index.data() + offset[i], count(i)};
  }
  // Bytes held by the list's arrays.
  std::size_t bytes() const;
};

// Builds the list for radius re from a grid of any cell size (the cells that
// the circle of radius re covers are scanned). OpenMP over contiguous blocks
// of particles, one per thread. A list built before for as many particles and
// threads is refilled in one pass into the room it has per block (its rows
// change little from step to step). A first build, or a block that no
// longer fits, costs a second pass: the first one counts each block's pairs,
// the blocks' room is sized to them plus 1/64 (plus 256 slots), and the
// second one fills.
void build_neighbour_list(const CellGrid& grid, std::span<const Vec2> pos, double re,
                          NeighbourList& out);

// Derives the list for a smaller radius re <= big.re by filtering `big`
// (cheaper than a second grid search; same order as `big`; same one-pass
// refill as build_neighbour_list).
void restrict_neighbour_list(const NeighbourList& big, double re, NeighbourList& out);

// The O(N^2) reference: same predicate (r < re), j in increasing order. Tests only.
void brute_force_neighbour_list(std::span<const Vec2> pos, double re, NeighbourList& out);

}  // namespace mpsfsi
