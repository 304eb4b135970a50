#include "common/neighbour_search.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <tuple>

#include "common/candidate_filter.hpp"
#include "common/operators.hpp"
#include "common/particle_store.hpp"

namespace mpsfsi {
namespace {

std::vector<Vec2> random_set(std::size_t n, double size, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0.0, size);
  std::vector<Vec2> p(n);
  for (auto& x : p) x = {u(g), u(g)};
  return p;
}

// Dense clusters in an otherwise sparse box: cells with many particles next to empty ones.
std::vector<Vec2> clustered_set(std::size_t n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> nd(0.0, 0.3);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  std::vector<Vec2> p;
  for (int c = 0; c < 5; ++c) {
    const Vec2 centre{u(g), u(g)};
    for (std::size_t k = 0; k < n / 5; ++k) p.push_back(centre + Vec2{nd(g), nd(g)});
  }
  return p;
}

std::vector<Vec2> lattice(int nx, int ny, double l0, Vec2 origin = {}) {
  std::vector<Vec2> p;
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) p.push_back(origin + Vec2{a * l0, b * l0});
  return p;
}

// Each particle's (j, r, w) sorted by j, to compare lists regardless of order.
std::vector<std::vector<std::tuple<std::uint32_t, double, double>>> as_sets(const NeighbourList& l) {
  std::vector<std::vector<std::tuple<std::uint32_t, double, double>>> s(l.particles());
  for (std::size_t i = 0; i < l.particles(); ++i) {
    for (std::size_t k = l.begin(i); k < l.end(i); ++k)
      s[i].emplace_back(l.index[k], l.distance[k], l.w(k));
    std::sort(s[i].begin(), s[i].end());
  }
  return s;
}

void expect_same_as_brute_force(const std::vector<Vec2>& pos, double re) {
  NeighbourSearch ns;
  const int h = ns.add_radius(re);
  ns.rebuild(pos);
  NeighbourList ref;
  brute_force_neighbour_list(pos, re, ref);
  ASSERT_EQ(ns.list(h).pairs(), ref.pairs());
  // Same predicate and the same arithmetic: lists must agree exactly.
  EXPECT_EQ(as_sets(ns.list(h)), as_sets(ref));
}

TEST(NeighbourSearch, RandomMatchesBruteForce) {
  expect_same_as_brute_force(random_set(3000, 10.0, 1), 0.21);
  expect_same_as_brute_force(random_set(2000, 3.0, 2), 0.4);
}

TEST(NeighbourSearch, ClusteredMatchesBruteForce) {
  expect_same_as_brute_force(clustered_set(3000, 3), 0.25);
}

TEST(NeighbourSearch, LatticeMatchesBruteForceWithPairsAtExactlyRe) {
  // l0 and re are exact binary fractions, so pairs at r = re are exactly at
  // the cut-off: w(re) = 0 and the lists must leave them out.
  const auto pos = lattice(40, 30, 0.25, {-3.0, 1.0});
  expect_same_as_brute_force(pos, 0.75);  // re = 3 l0: cell edges on lattice lines
  expect_same_as_brute_force(pos, 0.5);   // re = 2 l0
  NeighbourSearch ns;
  const int h = ns.add_radius(0.75);
  ns.rebuild(pos);
  // An interior particle of the lattice: 24 neighbours with w > 0 for re = 3 l0
  // (the 4 at exactly r = re are left out; see kernel_test.cpp).
  const std::size_t interior = 15 * 40 + 20;
  EXPECT_EQ(ns.list(h).count(interior), 24u);
  for (std::size_t k = ns.list(h).begin(interior); k < ns.list(h).end(interior); ++k)
    EXPECT_LT(ns.list(h).distance[k], 0.75);
}

// build_neighbour_list scans only the cells the circle covers: with cells of
// re / 3, re / 2 (NeighbourSearch's choice), re and 2 re the lists are the
// same as brute force, on random particles and on a lattice whose pairs at
// exactly r = re sit on cell edges.
TEST(NeighbourSearch, AnyCellSizeMatchesBruteForce) {
  for (const auto& [pos, re] : {std::pair{random_set(2500, 6.0, 9), 0.3},
                                std::pair{lattice(40, 30, 0.25, {-3.0, 1.0}), 1.0}}) {
    NeighbourList ref;
    brute_force_neighbour_list(pos, re, ref);
    for (double cell : {re / 3.0, re / 2.0, re, 2.0 * re}) {
      CellGrid g;
      g.build(pos, cell);
      NeighbourList l;
      build_neighbour_list(g, pos, re, l);
      ASSERT_EQ(l.pairs(), ref.pairs()) << "cell " << cell;
      EXPECT_EQ(as_sets(l), as_sets(ref)) << "cell " << cell;
    }
  }
}

TEST(NeighbourSearch, SmallerRadiiAreFilteredFromTheLargest) {
  const auto pos = random_set(2000, 5.0, 4);
  NeighbourSearch ns;
  const int big = ns.add_radius(0.4);
  const int small = ns.add_radius(0.21);
  EXPECT_EQ(ns.add_radius(0.21), small);  // the same radius is one list
  ns.rebuild(pos);
  NeighbourList ref;
  brute_force_neighbour_list(pos, 0.21, ref);
  EXPECT_EQ(as_sets(ns.list(small)), as_sets(ref));
  brute_force_neighbour_list(pos, 0.4, ref);
  EXPECT_EQ(as_sets(ns.list(big)), as_sets(ref));
}

// Rebuilds refill the list in one pass into the room each block of rows kept
// from the last build; a block that outgrows its room is laid out again.
// Every rebuild must equal the O(N^2) search: after a small motion (one
// pass), after a compression that adds about half the pairs to every row
// (more than the room), after an expansion (rows shrink, room left over), and
// with another thread count (another block layout). Both lists (the radius
// searched and the one filtered from it) are checked.
TEST(NeighbourSearch, RefilledListsMatchBruteForceAsParticlesMove) {
  auto pos = random_set(3000, 6.0, 11);
  NeighbourSearch ns;
  const int big = ns.add_radius(0.4);
  const int small = ns.add_radius(0.21);
  auto check = [&](const char* what) {
    ns.rebuild(pos);
    NeighbourList ref;
    brute_force_neighbour_list(pos, 0.4, ref);
    EXPECT_EQ(as_sets(ns.list(big)), as_sets(ref)) << what;
    EXPECT_EQ(ns.list(big).pairs(), ref.pairs()) << what;
    brute_force_neighbour_list(pos, 0.21, ref);
    EXPECT_EQ(as_sets(ns.list(small)), as_sets(ref)) << what;
    EXPECT_EQ(ns.list(small).pairs(), ref.pairs()) << what;
  };
  check("first build");
  const std::size_t room = ns.list(big).offset.back();
  std::mt19937_64 g(12);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  for (auto& p : pos) p += Vec2{u(g), u(g)};
  check("small motion");
  EXPECT_EQ(ns.list(big).offset.back(), room);  // refilled in place
  for (auto& p : pos) p = 0.8 * p;  // 1.56x the pairs: no block fits
  check("compression");
  EXPECT_GT(ns.list(big).offset.back(), room);  // laid out again
  for (auto& p : pos) p = 1.5 * p;
  check("expansion");
  const int saved = omp_get_max_threads();
  omp_set_num_threads(saved == 1 ? 2 : 1);
  check("other thread count");
  omp_set_num_threads(saved);
  check("thread count back");
}

TEST(NeighbourSearch, DeterministicWithOneOrTwoThreads) {
  const auto pos = clustered_set(20000, 5);
  auto build = [&](int threads) {
    omp_set_num_threads(threads);
    NeighbourSearch ns;
    ns.add_radius(0.3);
    ns.rebuild(pos);
    std::vector<double> n(pos.size());
    number_density(ns.list(0), n);
    return std::make_pair(ns.list(0), n);
  };
  const int saved = omp_get_max_threads();
  const auto [l1, n1] = build(1);
  const auto [l2, n2] = build(2);
  omp_set_num_threads(saved);
  // Bitwise identical rows and sums, not merely close (the layout differs:
  // one block of rows per thread, each with its own room).
  ASSERT_EQ(l1.particles(), l2.particles());
  EXPECT_EQ(l1.pairs(), l2.pairs());
  for (std::size_t i = 0; i < l1.particles(); ++i) {
    ASSERT_EQ(l1.count(i), l2.count(i)) << i;
    EXPECT_TRUE(std::equal(l1.neighbours(i).begin(), l1.neighbours(i).end(), l2.neighbours(i).begin())) << i;
    EXPECT_EQ(0, std::memcmp(l1.distance.data() + l1.begin(i), l2.distance.data() + l2.begin(i),
                             l1.count(i) * sizeof(double)))
        << i;
  }
  EXPECT_EQ(0, std::memcmp(n1.data(), n2.data(), n1.size() * sizeof(double)));
}

// The vector loop of the neighbour search (AVX-512 where built with it)
// against the scalar loop: the same candidates kept, in the same order, with
// the same bits of r^2, for every range length 0..40 and offset (the masked
// tails), with candidates exactly at the radius and the particle itself
// among them.
TEST(CandidateFilter, VectorLoopMatchesTheScalarLoopBitForBit) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec2> spos(64);
  std::vector<std::uint32_t> sorted(64);
  for (std::size_t k = 0; k < spos.size(); ++k) {
    spos[k] = {u(g), u(g)};
    sorted[k] = static_cast<std::uint32_t>(1000 + 7 * k);
  }
  const Vec2 xi{0.125, -0.25};
  const double re = 0.75;
  spos[5] = xi + Vec2{re, 0.0};  // exactly at re: r^2 = re^2 is not < re^2
  spos[9] = xi;                  // the particle itself (index sorted[9])
  const std::uint32_t self = sorted[9];
  std::size_t kept = 0;
  for (std::uint32_t a = 0; a < 24; ++a)
    for (std::uint32_t len = 0; len <= 40; ++len) {
      std::vector<std::uint32_t> j1(48, 0), j2(48, 0);
      std::vector<double> r1(48, 0.0), r2(48, 0.0);
      const std::size_t m1 = filter_candidates_scalar(spos.data(), sorted.data(), a, a + len, xi, re * re, self,
                                                      j1.data(), r1.data(), 3);
      const std::size_t m2 =
          filter_candidates(spos.data(), sorted.data(), a, a + len, xi, re * re, self, j2.data(), r2.data(), 3);
      ASSERT_EQ(m1, m2) << "range [" << a << ", " << a + len << ")";
      for (std::size_t q = 3; q < m1; ++q) {
        EXPECT_EQ(j1[q], j2[q]);
        EXPECT_EQ(0, std::memcmp(&r1[q], &r2[q], sizeof(double))) << "r^2 of candidate " << j1[q];
        EXPECT_NE(j1[q], self);
        EXPECT_NE(j1[q], sorted[5]);
      }
      kept += m1 - 3;
    }
  // About pi/4 * (0.75)^2 of the candidates in [-1, 1]^2 lie within re: the
  // loops kept some (else nothing was compared).
  EXPECT_GT(kept, 1000u);
  std::printf("filter_candidates: %s loop\n", filter_candidates_loop());
}

// restrict_kept (the AVX2 loop where the build has it) keeps exactly the
// entries with distance < re, in order, for every length 0..40 (the scalar
// tails), with distances exactly at re among them.
TEST(CandidateFilter, RestrictKeepsTheShorterRowsInOrder) {
  std::mt19937_64 g(12);
  std::uniform_real_distribution<double> u(0.0, 4.0);
  std::vector<std::uint32_t> index(40);
  std::vector<double> distance(40);
  for (std::size_t k = 0; k < index.size(); ++k) {
    index[k] = static_cast<std::uint32_t>(500 + 3 * k);
    distance[k] = k % 7 == 0 ? 2.1 : u(g);  // every 7th exactly at re: not kept
  }
  std::size_t kept_total = 0;
  for (std::size_t len = 0; len <= index.size(); ++len) {
    std::vector<std::uint32_t> sj(len + 1, 0);
    std::vector<double> sr(len + 1, 0.0);
    const std::size_t m = restrict_kept(index.data(), distance.data(), len, 2.1, sj.data(), sr.data());
    std::size_t q = 0;
    for (std::size_t k = 0; k < len; ++k)
      if (distance[k] < 2.1) {
        ASSERT_LT(q, m) << "length " << len;
        EXPECT_EQ(sj[q], index[k]);
        EXPECT_EQ(0, std::memcmp(&sr[q], &distance[k], sizeof(double)));
        ++q;
      }
    EXPECT_EQ(m, q) << "length " << len;
    kept_total += m;
  }
  EXPECT_GT(kept_total, 200u);  // about half of 820 entries lie below 2.1
}

TEST(NeighbourSearch, CellOrderSortsParticlesByCell) {
  ParticleStore s(2000);
  auto p = s.position();
  const auto r = random_set(2000, 4.0, 6);
  std::copy(r.begin(), r.end(), p.begin());
  CellGrid g;
  g.build(p, 0.3);
  s.permute(g.cell_order());
  g.build(p, 0.3);
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_LE(g.cell_of(p[i - 1]), g.cell_of(p[i]));
}

TEST(NeighbourSearch, NonFinitePositionIsReportedWithItsIndex) {
  std::vector<Vec2> pos = lattice(5, 5, 1.0);
  pos[7].x = std::nan("");
  NeighbourSearch ns;
  ns.add_radius(2.1);
  try {
    ns.rebuild(pos);
    FAIL() << "no error for a NaN position";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("particle 7"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mpsfsi
