// Wave gauge: the free surface's elevation at x, as the `gauge` probe
// (common/io/probes.hpp) and the fluid's `wave` check read it.
#pragma once

#include <cstddef>
#include <span>

#include "common/particle_store.hpp"
#include "common/vec.hpp"

namespace mpsfsi {

struct GaugeReading {
  double elevation;   // m; -inf when the column is empty
  std::size_t count;  // fluid particles with |x_i - x| < l0
};

// The largest y of the fluid particles with |x_i - x| < l0 (the highest
// particle of the water column at the gauge), plus l0/2: each particle stands
// for the l0 x l0 cell around it, so the water reaches that far above it.
GaugeReading read_gauge(std::span<const Kind> kind, std::span<const Vec2> pos, double x, double l0);

}  // namespace mpsfsi
