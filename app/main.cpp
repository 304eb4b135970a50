#include "app/cli.hpp"
#include "common/allocator_tuning.hpp"
#include "common/blas_spin.hpp"
#include "common/io/vtu_writer.hpp"

int main(int argc, char** argv) {
  mpsfsi::tune_allocator_for_large_arrays();
  mpsfsi::shorten_blas_thread_spin();  // OpenBLAS's idle workers sleep at once (common/blas_spin.hpp)
  mpsfsi::silence_vtk_messages();      // write failures are reported once, by IoError
  return mpsfsi::run_cli(argc, argv);
}
