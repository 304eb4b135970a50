#include "app/cli.hpp"
#include "common/allocator_tuning.hpp"

int main(int argc, char** argv) {
  mpsfsi::tune_allocator_for_large_arrays();
  return mpsfsi::run_cli(argc, argv);
}
