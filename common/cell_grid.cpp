#include "common/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mpsfsi {

namespace {
constexpr double kMaxCells = 2.0e8;  // 800 MB of cell starts: a runaway particle
}

void CellGrid::build(std::span<const Vec2> pos, double cell_size) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size))
    throw std::invalid_argument("CellGrid: cell size must be positive and finite");
  h_ = cell_size;
  const auto n = static_cast<std::ptrdiff_t>(pos.size());
  if (pos.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("CellGrid: more than 2^32-1 particles");

  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
  double xmax = -xmin, ymax = -xmin;
  std::ptrdiff_t bad = -1;
#pragma omp parallel for schedule(static) reduction(min : xmin, ymin) reduction(max : xmax, ymax, bad)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const Vec2 p = pos[i];
    if (!is_finite(p)) { bad = std::max(bad, i); continue; }
    xmin = std::min(xmin, p.x); xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y); ymax = std::max(ymax, p.y);
  }
  if (bad >= 0) {
    std::ostringstream m;
    m << "particle " << bad << " has a non-finite position (" << pos[bad].x << ", "
      << pos[bad].y << ")";
    throw std::runtime_error(m.str());
  }
  if (n == 0) { xmin = ymin = 0.0; xmax = ymax = 0.0; }
  origin_ = {xmin, ymin};
  const double cx = std::floor((xmax - xmin) / h_) + 1.0;
  const double cy = std::floor((ymax - ymin) / h_) + 1.0;
  if (cx * cy > kMaxCells) {
    std::ostringstream m;
    m << "particles spread over " << (xmax - xmin) << " x " << (ymax - ymin)
      << " m, " << cx * cy << " cells of " << h_
      << " m: some particle has left the domain (check the time step)";
    throw std::runtime_error(m.str());
  }
  nx_ = static_cast<int>(cx);
  ny_ = static_cast<int>(cy);

  // Counting sort by cell: count, exclusive prefix sum, stable scatter.
  cell_.resize(pos.size());
  start_.assign(cells() + 1, 0);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) cell_[i] = static_cast<std::uint32_t>(cell_of(pos[i]));
  for (std::ptrdiff_t i = 0; i < n; ++i) ++start_[cell_[i] + 1];
  for (std::size_t c = 0; c < cells(); ++c) start_[c + 1] += start_[c];
  sorted_.resize(pos.size());
  sorted_pos_.resize(pos.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::ptrdiff_t i = 0; i < n; ++i) sorted_[fill[cell_[i]]++] = static_cast<std::uint32_t>(i);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) sorted_pos_[k] = pos[sorted_[k]];
}

}  // namespace mpsfsi
