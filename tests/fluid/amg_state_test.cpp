// fluid/amg_state.hpp: amg_hypre's kept hierarchy and rebuild count written
// to a checkpoint stream and read back. The hierarchy read back must give the
// same V-cycle bit for bit (a restarted run takes it for its next solves), and
// a record that does not fit must be refused, not half read.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "fluid/amg_state.hpp"

namespace mpsfsi {
namespace {

// tridiag(-1, 2, -1) on n points (Dirichlet ends) as a PpeSystem.
PpeSystem laplacian(std::size_t n) {
  PpeSystem s;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i == 0 ? 0 : i - 1; j <= std::min(n - 1, i + 1); ++j) {
      s.column.push_back(static_cast<std::int32_t>(j));
      s.value.push_back(j == i ? 2.0 : -1.0);
    }
    s.row_start.push_back(static_cast<std::int64_t>(s.column.size()));
  }
  s.rhs.assign(n, 0.0);
  return s;
}

// Two levels: linear interpolation from the (n - 1) / 2 odd points and the
// Galerkin operator P^T A P, formed densely (n is small).
AmgHierarchy two_level(const PpeSystem& a) {
  const std::size_t n = a.rows(), m = (n - 1) / 2;
  std::vector<std::vector<double>> p(n, std::vector<double>(m, 0.0)), ad(n, std::vector<double>(n, 0.0));
  for (std::size_t c = 0; c < m; ++c) {
    p[2 * c + 1][c] = 1.0;
    p[2 * c][c] = 0.5;
    p[2 * c + 2][c] = 0.5;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (auto k = a.row_start[i]; k < a.row_start[i + 1]; ++k)
      ad[i][static_cast<std::size_t>(a.column[static_cast<std::size_t>(k)])] = a.value[static_cast<std::size_t>(k)];
  AmgCsr pc, ac;
  pc.rows = n;
  pc.cols = m;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < m; ++c)
      if (p[i][c] != 0.0) {
        pc.column.push_back(static_cast<std::int32_t>(c));
        pc.value.push_back(p[i][c]);
      }
    pc.start.push_back(static_cast<std::int32_t>(pc.column.size()));
  }
  ac.rows = ac.cols = m;
  for (std::size_t r = 0; r < m; ++r) {
    for (std::size_t c = 0; c < m; ++c) {
      double v = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) v += p[i][r] * ad[i][j] * p[j][c];
      if (v != 0.0) {
        ac.column.push_back(static_cast<std::int32_t>(c));
        ac.value.push_back(v);
      }
    }
    ac.start.push_back(static_cast<std::int32_t>(ac.column.size()));
  }
  AmgHierarchy h(1.6);
  h.set({ac}, {pc}, n);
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
  const PpeSystem a = laplacian(31);
  AmgHierarchy h = two_level(a);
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
  AmgHierarchy back = two_level(laplacian(15));  // whatever it held is dropped
  StateReader r(w.data(), "test");
  load_amg_hierarchy(r, back);
  EXPECT_TRUE(back.empty());
  EXPECT_DOUBLE_EQ(back.relax_weight(), 1.6);
}

TEST(AmgState, ATruncatedOrInconsistentHierarchyIsRefused) {
  StateWriter w;
  save_amg_hierarchy(w, two_level(laplacian(31)));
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
