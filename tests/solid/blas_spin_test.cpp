// Unit test of shorten_blas_thread_spin (common/blas_spin.hpp), in a process whose BLAS is
// OpenBLAS (the solid tests link the BLAS): the idle workers' spin becomes the shortest (4)
// unless the user chose one, and threaded BLAS calls after the workers were stopped still
// give the exact product.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "common/blas_spin.hpp"

extern "C" {
int openblas_thread_timeout() __attribute__((weak));
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* b, const int* ldb, const double* beta, double* c,
            const int* ldc, std::size_t, std::size_t);
}

namespace mpsfsi {
namespace {

// The variable's value now (nullopt: unset), and set back at the end of the scope.
class SavedEnv {
 public:
  explicit SavedEnv(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) value_ = v;
  }
  ~SavedEnv() {
    if (value_) setenv(name_, value_->c_str(), 1);
    else unsetenv(name_);
  }
  SavedEnv(const SavedEnv&) = delete;
  SavedEnv& operator=(const SavedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> value_;
};

TEST(BlasSpin, ShortestSpinUnlessTheUserChoseOneAndTheBlasStillWorks) {
  if (openblas_thread_timeout == nullptr) GTEST_SKIP() << "the process's BLAS is not OpenBLAS";
  const SavedEnv timeout("OPENBLAS_THREAD_TIMEOUT"), goto_timeout("GOTO_THREAD_TIMEOUT");
  // The user's choice is kept.
  setenv("OPENBLAS_THREAD_TIMEOUT", "12", 1);
  EXPECT_FALSE(shorten_blas_thread_spin());
  EXPECT_STREQ(std::getenv("OPENBLAS_THREAD_TIMEOUT"), "12");
  unsetenv("OPENBLAS_THREAD_TIMEOUT");
  setenv("GOTO_THREAD_TIMEOUT", "12", 1);
  EXPECT_FALSE(shorten_blas_thread_spin());
  EXPECT_EQ(std::getenv("OPENBLAS_THREAD_TIMEOUT"), nullptr);
  unsetenv("GOTO_THREAD_TIMEOUT");
  // Otherwise the shortest spin, read by OpenBLAS.
  EXPECT_TRUE(shorten_blas_thread_spin());
  EXPECT_EQ(openblas_thread_timeout(), 4);
  // The workers restart at the next threaded call: C = A B for A of ones and
  // B_kj = k + j (n x n, large enough for OpenBLAS to use its threads), so
  // C_ij = n (n - 1) / 2 + n j exactly (integers below 2^53). Twice, so that the
  // second call finds workers that went to sleep after the first.
  const int n = 400;
  std::vector<double> a(static_cast<std::size_t>(n) * n, 1.0), b(a.size()), c(a.size());
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) b[static_cast<std::size_t>(j) * n + k] = k + j;  // column-major B(k, j)
  const double one = 1.0, zero = 0.0;
  for (int round = 0; round < 2; ++round) {
    dgemm_("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n, 1, 1);
    for (int j = 0; j < n; j += 37)
      for (int i = 0; i < n; i += 41)
        ASSERT_EQ(c[static_cast<std::size_t>(j) * n + i], n * (n - 1) / 2.0 + static_cast<double>(n) * j)
            << "round " << round << ", C(" << i << ", " << j << ")";
  }
}

}  // namespace
}  // namespace mpsfsi
