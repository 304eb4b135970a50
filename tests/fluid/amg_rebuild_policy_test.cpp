// AmgRebuildPolicy (fluid/amg_rebuild_policy.hpp): when amg_hypre rebuilds a
// kept BoomerAMG hierarchy, on iteration sequences with a known answer.
#include "fluid/amg_rebuild_policy.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mpsfsi {
namespace {

TEST(AmgRebuildPolicy, BuildsFirstThenKeepsForSetupEverySolves) {
  AmgRebuildPolicy p(10, 32);
  EXPECT_TRUE(p.rebuild_due());  // nothing built yet
  p.built(10);
  for (int k = 1; k < 10; ++k) {
    EXPECT_FALSE(p.rebuild_due()) << "after " << k << " solves";
    p.kept(10);  // as good as the fresh one: no extra iterations
  }
  // Ten solves on this hierarchy (the setup's and nine kept): the next builds.
  EXPECT_EQ(p.solves_since_setup(), 10);
  EXPECT_EQ(p.extra_iterations(), 0);
  EXPECT_TRUE(p.rebuild_due());
  p.built(11);
  EXPECT_FALSE(p.rebuild_due());
  EXPECT_EQ(p.solves_since_setup(), 1);
}

TEST(AmgRebuildPolicy, RebuildsOnceTheExtraIterationsCostASetup) {
  AmgRebuildPolicy p(1000, 32);
  p.built(10);
  // Two extra iterations per solve: 15 solves give 30 < 32, the 16th 32.
  for (int k = 0; k < 15; ++k) p.kept(12);
  EXPECT_EQ(p.extra_iterations(), 30);
  EXPECT_FALSE(p.rebuild_due());
  p.kept(12);
  EXPECT_EQ(p.extra_iterations(), 32);
  EXPECT_TRUE(p.rebuild_due());
  // A fresh hierarchy starts the count again from its own first solve.
  p.built(12);
  EXPECT_EQ(p.extra_iterations(), 0);
  p.kept(12);
  EXPECT_FALSE(p.rebuild_due());
}

TEST(AmgRebuildPolicy, FewerIterationsEarnNoCreditAndOneBadSolveIsEnough) {
  AmgRebuildPolicy p(1000, 32);
  p.built(12);
  for (int k = 0; k < 50; ++k) p.kept(9);  // better than fresh: counts as no extra
  EXPECT_EQ(p.extra_iterations(), 0);
  EXPECT_FALSE(p.rebuild_due());
  p.kept(12 + 32);  // one solve that cost a setup's worth of extra iterations
  EXPECT_TRUE(p.rebuild_due());
}

TEST(AmgRebuildPolicy, RefusesNonPositiveSettings) {
  EXPECT_THROW(AmgRebuildPolicy(0, 32), std::invalid_argument);
  EXPECT_THROW(AmgRebuildPolicy(10, 0), std::invalid_argument);
}

}  // namespace
}  // namespace mpsfsi
