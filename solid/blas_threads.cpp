#include "solid/blas_threads.hpp"

// OpenBLAS's own entry points; null when the process's BLAS is another one.
extern "C" {
void openblas_set_num_threads(int) __attribute__((weak));
int openblas_get_num_threads() __attribute__((weak));
}

namespace mpsfsi {

int SingleThreadedBlas::blas_threads() {
  return openblas_get_num_threads != nullptr ? openblas_get_num_threads() : 0;
}

SingleThreadedBlas::SingleThreadedBlas() {
  if (openblas_set_num_threads == nullptr || openblas_get_num_threads == nullptr) return;
  const int n = openblas_get_num_threads();
  if (n <= 1) return;
  saved_ = n;
  openblas_set_num_threads(1);
}

SingleThreadedBlas::~SingleThreadedBlas() {
  if (saved_ > 0) openblas_set_num_threads(saved_);
}

}  // namespace mpsfsi
