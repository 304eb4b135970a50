// for_particles: the one OpenMP loop over particles. Static schedule, each
// iteration writes only its own particle (gather style), so results do not
// depend on the number of threads.
#pragma once

#include <cstddef>

namespace mpsfsi {

template <class F>
inline void for_particles(std::size_t n, F&& body) {
  const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < m; ++i) body(static_cast<std::size_t>(i));
}

}  // namespace mpsfsi
