#include "common/kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace mpsfsi {
namespace {

TEST(Kernel, WeightEq6) {
  EXPECT_DOUBLE_EQ(weight(1.0, 2.1), 1.1);
  EXPECT_EQ(weight(2.1, 2.1), 0.0);  // w(re) = 0 exactly
  EXPECT_EQ(weight(3.0, 2.1), 0.0);
  EXPECT_TRUE(std::isinf(weight(0.0, 2.1)));
}

// Lattice constants from ../shared/refdata/README.md, asserted to 1e-5 (the
// table's printed precision is 6 significant digits).
struct LatticeCase {
  double re, n0, lambda0;
  int neighbours;
};

class LatticeConstantsTest : public ::testing::TestWithParam<LatticeCase> {};

TEST_P(LatticeConstantsTest, MatchesRefdata) {
  const auto& c = GetParam();
  for (double l0 : {1.0, 0.01}) {
    const auto k = square_lattice_constants(l0, c.re * l0);
    EXPECT_NEAR(k.n0, c.n0, 1e-5) << "re = " << c.re << " l0, l0 = " << l0;
    EXPECT_NEAR(k.lambda0 / (l0 * l0), c.lambda0, 1e-5);
    EXPECT_EQ(k.neighbours, c.neighbours);
  }
}

INSTANTIATE_TEST_SUITE_P(Refdata, LatticeConstantsTest,
                         ::testing::Values(LatticeCase{2.1, 6.53970, 1.38835, 12},
                                           LatticeCase{3.1, 18.97642, 2.44847, 28},
                                           LatticeCase{4.0, 35.60922, 3.70710, 44}));

TEST(Kernel, PaperSolidRadius) {
  // re = 3.0 l0. Pairs with w > 0 (0 < r < re): 4 at l0, 4 at sqrt2 l0, 4 at
  // 2 l0, 8 at sqrt5 l0 and 4 at 2 sqrt2 l0 = 24. The refdata table says "28
  // neighbours up to r = 2 sqrt2 l0": that 28 also counts the 4 lattice points
  // at exactly r = re = 3 l0, whose weight is 0 (Eq. 6); its 44 for re = 4 l0
  // does not count the 4 at r = 4 l0. We count pairs with w > 0 throughout.
  // n0 by hand: 4(3 - 1) + 4(3/sqrt2 - 1) + 4(3/2 - 1) + 8(3/sqrt5 - 1) + 4(3/sqrt8 - 1).
  const auto k = square_lattice_constants(1.0, 3.0);
  const double n0 = 4 * 2.0 + 4 * (3 / std::sqrt(2.0) - 1) + 4 * 0.5 + 8 * (3 / std::sqrt(5.0) - 1) +
                    4 * (3 / std::sqrt(8.0) - 1);
  EXPECT_EQ(k.neighbours, 24);
  EXPECT_NEAR(k.n0, n0, 1e-12);  // same sum, different order: round-off only
  std::cout << "[ report ] re = 3.0 l0: n0 = " << k.n0 << ", lambda0 = " << k.lambda0 << " l0^2\n";
}

}  // namespace
}  // namespace mpsfsi
