// Unit test of SingleThreadedBlas (solid/blas_threads.hpp): the BLAS runs on one thread
// inside the scope, and its thread count is what it was after, nested scopes included.
#include <gtest/gtest.h>

#include "solid/blas_threads.hpp"

namespace mpsfsi {
namespace {

TEST(SingleThreadedBlas, OneThreadInsideTheScopeAndTheCountRestoredAfter) {
  const int before = SingleThreadedBlas::blas_threads();
  if (before == 0) GTEST_SKIP() << "the process's BLAS is not OpenBLAS: there is no thread count to set";
  {
    const SingleThreadedBlas outer;
    EXPECT_EQ(SingleThreadedBlas::blas_threads(), 1);
    {
      const SingleThreadedBlas inner;  // already one: leaves it alone
      EXPECT_EQ(SingleThreadedBlas::blas_threads(), 1);
    }
    EXPECT_EQ(SingleThreadedBlas::blas_threads(), 1);
  }
  EXPECT_EQ(SingleThreadedBlas::blas_threads(), before);
}

}  // namespace
}  // namespace mpsfsi
