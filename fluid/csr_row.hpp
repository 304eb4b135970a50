// csr_row_dot: the inner loop of every sparse matrix-vector product of the
// PPE (fluid/pcg.cpp, fluid/amg_hierarchy.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace mpsfsi {

// sum_k val[k] x[col[k]] over k in [lo, hi), in four interleaved partial sums
// added as (s0 + s1) + (s2 + s3). A single running sum waits on the latency
// of each addition; four hide it: 10-20 % less time per product on the dam
// break's PPE (45 entries per row; session 7, bench_fluid_ppe). The order is
// fixed, so the result is the same on any number of threads.
inline double csr_row_dot(std::size_t lo, std::size_t hi, const std::int32_t* col, const double* val,
                          const double* x) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  std::size_t k = lo;
  for (; k + 4 <= hi; k += 4) {
    s0 += val[k] * x[static_cast<std::size_t>(col[k])];
    s1 += val[k + 1] * x[static_cast<std::size_t>(col[k + 1])];
    s2 += val[k + 2] * x[static_cast<std::size_t>(col[k + 2])];
    s3 += val[k + 3] * x[static_cast<std::size_t>(col[k + 3])];
  }
  for (; k < hi; ++k) s0 += val[k] * x[static_cast<std::size_t>(col[k])];
  return (s0 + s1) + (s2 + s3);
}

}  // namespace mpsfsi
