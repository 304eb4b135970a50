// NeighbourSearch: one cell grid and one NeighbourList per interaction radius
// that the run's physics use (e.g. 2.1 l0 for number density and gradient,
// 4.0 l0 for the Laplacian, 3.0 l0 for solid bonds).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "common/cell_grid.hpp"
#include "common/neighbour_list.hpp"

namespace mpsfsi {

class NeighbourSearch {
 public:
  // Registers a radius (m) and returns its handle; an equal radius (to 1e-12
  // relative) returns the existing handle. Call before rebuild().
  int add_radius(double re);
  std::size_t radii() const { return lists_.size(); }

  // Rebuilds every list for the given positions: the grid's cell size is half
  // the largest radius, that list is searched, the smaller ones filtered from it.
  void rebuild(std::span<const Vec2> pos);

  const NeighbourList& list(int handle) const { return lists_.at(static_cast<std::size_t>(handle)); }
  const CellGrid& grid() const { return grid_; }
  std::size_t bytes() const;

 private:
  CellGrid grid_;
  std::vector<NeighbourList> lists_;
};

}  // namespace mpsfsi
