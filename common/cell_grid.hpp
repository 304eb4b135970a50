// CellGrid: a cell-linked list built by counting sort of particles by cell.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/vec.hpp"

namespace mpsfsi {

class CellGrid {
 public:
  // Bins positions into square cells of side cell_size (any size: the
  // neighbour search uses half its largest radius and scans the cells that
  // the circle covers; a cell of the full radius puts every pair within the
  // 3x3 block of cells around a particle). Counting sort, stable: within a cell
  // particles keep increasing index order, so the result is deterministic.
  // Throws std::runtime_error naming the particle if a position is not finite
  // or the particles spread over more cells than memory allows.
  void build(std::span<const Vec2> pos, double cell_size);

  double cell_size() const { return h_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  std::size_t cells() const { return static_cast<std::size_t>(nx_) * ny_; }
  Vec2 origin() const { return origin_; }

  // Cell coordinates of a point (clamped to the grid). clamp_cell truncates
  // inside [0, n - 1) and clamps outside it, which is floor's result there, so
  // no floor is taken.
  int cell_x(double x) const { return clamp_cell((x - origin_.x) / h_, nx_); }
  int cell_y(double y) const { return clamp_cell((y - origin_.y) / h_, ny_); }
  // cell_x with the division replaced by a product with inv_h = 1 / cell_size():
  // it may differ from cell_x within an ulp of a cell boundary, so it is only
  // for scan ranges that are widened by a slack far above that (the neighbour search).
  int cell_x_scan(double x, double inv_h) const { return clamp_cell((x - origin_.x) * inv_h, nx_); }
  std::size_t cell_of(const Vec2& p) const {
    return static_cast<std::size_t>(cell_y(p.y)) * nx_ + cell_x(p.x);
  }

  // Particles of cell c, in increasing index order: sorted()[start(c) .. start(c+1)).
  std::uint32_t start(std::size_t c) const { return start_[c]; }
  std::span<const std::uint32_t> sorted() const { return sorted_; }
  // Positions in sorted order (a copy, for cache-friendly candidate loops).
  std::span<const Vec2> sorted_positions() const { return sorted_pos_; }

  // The permutation that sorts particles by cell (new index -> old index), for
  // ParticleStore::permute().
  std::vector<std::uint32_t> cell_order() const { return sorted_; }

 private:
  static int clamp_cell(double c, int n) { return c < 0.0 ? 0 : (c >= n - 1 ? n - 1 : static_cast<int>(c)); }
  double h_ = 1.0;
  Vec2 origin_{};
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;     // cells() + 1
  std::vector<std::uint32_t> sorted_;    // particle indices by cell
  std::vector<Vec2> sorted_pos_;
  std::vector<std::uint32_t> cell_;      // cell of each particle (scratch)
};

}  // namespace mpsfsi
