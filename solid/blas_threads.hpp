// Single-threaded BLAS for the length of a scope, for code that calls BLAS from several
// OpenMP threads at once (the lookahead of solid/envelope_lu.cpp): OpenBLAS's pthreads
// build would otherwise add its own threads to each call, more threads than cores. Uses
// openblas_set_num_threads when the BLAS in the process has it (a weak symbol), else
// does nothing (the reference BLAS runs on the calling thread anyway).
#pragma once

namespace mpsfsi {

class SingleThreadedBlas {
 public:
  SingleThreadedBlas();
  ~SingleThreadedBlas();
  SingleThreadedBlas(const SingleThreadedBlas&) = delete;
  SingleThreadedBlas& operator=(const SingleThreadedBlas&) = delete;
  // The BLAS's thread count now, or 0 if the BLAS does not tell (not OpenBLAS).
  static int blas_threads();

 private:
  int saved_ = 0;  // the BLAS's thread count before (0: left alone)
};

}  // namespace mpsfsi
