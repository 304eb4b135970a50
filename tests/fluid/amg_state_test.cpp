// fluid/amg_state.hpp: amg_hypre's kept hierarchy and rebuild count written
// to a checkpoint stream and read back. The hierarchy read back must give the
// same V-cycle bit for bit (a restarted run takes it for its next solves), and
// a record that does not fit must be refused, not half read.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "fluid/amg_state.hpp"
#include "tests/fluid/amg_test_util.hpp"

namespace mpsfsi {
namespace {

// The two-level hierarchy of the 1D Laplacian (tests/fluid/amg_test_util.hpp).
AmgHierarchy two_level_hierarchy(const PpeSystem& a) {
  AmgCsr p, ac;
  test::two_level(a, p, ac);
  AmgHierarchy h(1.6);
  h.set({ac}, {p}, a.rows());
  return h;
}

std::vector<double> cycle(AmgHierarchy& h, const PpeSystem& a) {
  std::vector<double> r(a.rows()), z;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = std::sin(0.7 * static_cast<double>(i)) + 0.1;
  h.set_fine(a);
  h.apply(a, r, z);
  return z;
}

TEST(AmgState, TheHierarchyReadBackGivesTheSameCycleBitForBit) {
  const PpeSystem a = test::laplacian_1d(31);
  AmgHierarchy h = two_level_hierarchy(a);
  StateWriter w;
  save_amg_hierarchy(w, h);
  AmgHierarchy back(1.6);
  StateReader r(w.data(), "test");
  load_amg_hierarchy(r, back);
  EXPECT_TRUE(r.at_end());
  ASSERT_EQ(back.levels(), 2u);
  ASSERT_EQ(back.fine_rows(), 31u);
  const std::vector<double> z0 = cycle(h, a), z1 = cycle(back, a);
  ASSERT_EQ(z0.size(), z1.size());
  // Bitwise: a restart is exact or wrong (no tolerance).
  EXPECT_EQ(std::memcmp(z0.data(), z1.data(), z0.size() * sizeof(double)), 0);
  double norm = 0.0;
  for (double v : z0) norm += v * v;
  EXPECT_GT(norm, 1.0);  // the cycle did something (M^-1 of an O(1) vector is O(n^2))
}

TEST(AmgState, AnEmptyHierarchyIsOneByteAndReadsBackEmpty) {
  StateWriter w;
  save_amg_hierarchy(w, AmgHierarchy(1.6));
  EXPECT_EQ(w.data().size(), 1u);
  AmgHierarchy back = two_level_hierarchy(test::laplacian_1d(15));  // whatever it held is dropped
  StateReader r(w.data(), "test");
  load_amg_hierarchy(r, back);
  EXPECT_TRUE(back.empty());
  EXPECT_DOUBLE_EQ(back.relax_weight(), 1.6);
}

TEST(AmgState, ATruncatedOrInconsistentHierarchyIsRefused) {
  StateWriter w;
  save_amg_hierarchy(w, two_level_hierarchy(test::laplacian_1d(31)));
  const std::string full = w.data();
  for (std::size_t cut : {full.size() - 1, full.size() / 2, std::size_t{5}}) {
    AmgHierarchy back(1.6);
    StateReader r(std::string_view(full).substr(0, cut), "test");
    EXPECT_THROW(load_amg_hierarchy(r, back), CheckpointError) << cut;
    EXPECT_TRUE(back.empty()) << cut;
  }
  // The fine-row count (bytes 1-8) changed: the interpolation no longer fits.
  std::string bad = full;
  const std::uint64_t rows = 30;
  std::memcpy(bad.data() + 1, &rows, sizeof rows);
  AmgHierarchy back(1.6);
  StateReader r(bad, "test");
  try {
    load_amg_hierarchy(r, back);
    FAIL() << "a hierarchy whose interpolation has 31 rows for 30 fine rows was read";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("does not fit together"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(back.empty());
}

TEST(AmgState, TheRebuildCountReadBackDecidesTheSame) {
  AmgRebuildPolicy p(10, 32);
  p.built(12);
  p.kept(15);
  p.kept(20);  // 3 + 8 = 11 extra iterations, 3 solves
  StateWriter w;
  save_rebuild_count(w, p);
  AmgRebuildPolicy q(10, 32);
  StateReader r(w.data(), "test");
  load_rebuild_count(r, q);
  EXPECT_EQ(q.solves_since_setup(), 3);
  EXPECT_EQ(q.extra_iterations(), 11);
  EXPECT_FALSE(q.rebuild_due());
  q.kept(33);  // +21: 32 extra, the budget
  EXPECT_TRUE(q.rebuild_due());
  // A fresh policy is due at once; its count read back too.
  StateWriter w2;
  save_rebuild_count(w2, AmgRebuildPolicy(10, 32));
  StateReader r2(w2.data(), "test");
  load_rebuild_count(r2, q);
  EXPECT_TRUE(q.rebuild_due());
  EXPECT_EQ(q.solves_since_setup(), 0);
}

TEST(AmgState, ANegativeRebuildCountIsRefused) {
  StateWriter w;
  w.put<std::uint8_t>(1);
  w.put<std::int32_t>(12);
  w.put<std::int32_t>(-1);
  w.put<std::int32_t>(0);
  AmgRebuildPolicy q(10, 32);
  StateReader r(w.data(), "test");
  EXPECT_THROW(load_rebuild_count(r, q), CheckpointError);
}

}  // namespace
}  // namespace mpsfsi
