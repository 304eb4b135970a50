#include "common/blas_spin.hpp"

#include <cstdlib>

// OpenBLAS's own entry points (exported by libopenblas); null for another BLAS.
extern "C" {
void openblas_read_env() __attribute__((weak));
int openblas_thread_timeout() __attribute__((weak));
int blas_thread_shutdown_() __attribute__((weak));
}

namespace mpsfsi {

bool shorten_blas_thread_spin() {
  if (openblas_read_env == nullptr || blas_thread_shutdown_ == nullptr || openblas_thread_timeout == nullptr)
    return false;
  if (std::getenv("OPENBLAS_THREAD_TIMEOUT") != nullptr || std::getenv("GOTO_THREAD_TIMEOUT") != nullptr)
    return false;
  if (setenv("OPENBLAS_THREAD_TIMEOUT", "4", 0) != 0) return false;
  openblas_read_env();
  if (openblas_thread_timeout() != 4) return false;  // this OpenBLAS does not read the key
  blas_thread_shutdown_();
  return true;
}

}  // namespace mpsfsi
