#include "common/neighbour_search.hpp"

#include <cmath>
#include <stdexcept>

namespace mpsfsi {

int NeighbourSearch::add_radius(double re) {
  if (!(re > 0.0) || !std::isfinite(re))
    throw std::invalid_argument("NeighbourSearch: radius must be positive and finite");
  for (std::size_t k = 0; k < lists_.size(); ++k)
    if (std::abs(lists_[k].re - re) <= 1e-12 * re) return static_cast<int>(k);
  NeighbourList l;
  l.re = re;
  lists_.push_back(std::move(l));
  return static_cast<int>(lists_.size() - 1);
}

void NeighbourSearch::rebuild(std::span<const Vec2> pos) {
  if (lists_.empty()) return;
  std::size_t big = 0;
  for (std::size_t k = 1; k < lists_.size(); ++k)
    if (lists_[k].re > lists_[big].re) big = k;
  // Cells of half the largest radius: the pruned scan of build_neighbour_list
  // then looks at ~1.6x fewer candidates than cells of the full radius
  // (bench/neighbour_search).
  grid_.build(pos, 0.5 * lists_[big].re);
  build_neighbour_list(grid_, pos, lists_[big].re, lists_[big]);
  for (std::size_t k = 0; k < lists_.size(); ++k)
    if (k != big) restrict_neighbour_list(lists_[big], lists_[k].re, lists_[k]);
}

std::size_t NeighbourSearch::bytes() const {
  std::size_t b = 0;
  for (const auto& l : lists_) b += l.bytes();
  return b;
}

}  // namespace mpsfsi
