// PinnedThreads (common/thread_placement.hpp): inside the scope each OpenMP thread runs on
// the CPU it was given, one CPU each; after it every thread may again use the CPUs it had.
#include "common/thread_placement.hpp"

#include <gtest/gtest.h>
#include <omp.h>
#include <pthread.h>
#include <sched.h>

#include <cstdlib>
#include <set>
#include <vector>

namespace mpsfsi {
namespace {

// Each OpenMP thread's CPU set, by thread number.
std::vector<cpu_set_t> thread_sets(int threads) {
  std::vector<cpu_set_t> sets(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
  pthread_getaffinity_np(pthread_self(), sizeof(cpu_set_t), &sets[static_cast<std::size_t>(omp_get_thread_num())]);
  return sets;
}

TEST(PinnedThreads, EachThreadOnItsOwnCpuInsideAndAsBeforeAfter) {
  cpu_set_t process;
  ASSERT_EQ(pthread_getaffinity_np(pthread_self(), sizeof process, &process), 0);
  const int threads = std::min(2, CPU_COUNT(&process));
  if (threads < 2 || thread_placement_from_environment()) GTEST_SKIP() << "needs 2 CPUs and no thread placement in the environment";
  if (pthread_setaffinity_np(pthread_self(), sizeof process, &process) != 0)
    GTEST_SKIP() << "this machine does not let a thread set its CPUs";
  const int saved_threads = omp_get_max_threads();
  omp_set_num_threads(threads);
  const std::vector<cpu_set_t> before = thread_sets(threads);
  {
    const PinnedThreads pinned;
    ASSERT_EQ(pinned.cpus().size(), static_cast<std::size_t>(threads));
    EXPECT_EQ(std::set<int>(pinned.cpus().begin(), pinned.cpus().end()).size(), pinned.cpus().size())
        << "two threads on one CPU";
    std::vector<int> on(static_cast<std::size_t>(threads), -1), count(static_cast<std::size_t>(threads), 0);
#pragma omp parallel num_threads(threads)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      cpu_set_t s;
      pthread_getaffinity_np(pthread_self(), sizeof s, &s);
      count[t] = CPU_COUNT(&s);
      on[t] = sched_getcpu();
    }
    for (int t = 0; t < threads; ++t) {
      EXPECT_EQ(count[static_cast<std::size_t>(t)], 1) << "thread " << t << " may run on more than one CPU";
      EXPECT_EQ(on[static_cast<std::size_t>(t)], pinned.cpus()[static_cast<std::size_t>(t)]) << "thread " << t;
    }
  }
  const std::vector<cpu_set_t> after = thread_sets(threads);
  for (int t = 0; t < threads; ++t)
    EXPECT_TRUE(CPU_EQUAL(&before[static_cast<std::size_t>(t)], &after[static_cast<std::size_t>(t)]))
        << "thread " << t << " did not get its CPU set back";
  omp_set_num_threads(saved_threads);
}

TEST(PinnedThreads, LeavesThreadsAloneWhenTheUserSaysSo) {
  if (thread_placement_from_environment()) GTEST_SKIP() << "the environment already places the threads";
  ASSERT_EQ(setenv("MPSFSI_NO_PIN", "1", 1), 0);
  const int threads = omp_get_max_threads();
  const std::vector<cpu_set_t> before = thread_sets(threads);
  {
    const PinnedThreads pinned;
    EXPECT_TRUE(pinned.cpus().empty());
    const std::vector<cpu_set_t> inside = thread_sets(threads);
    for (int t = 0; t < threads; ++t)
      EXPECT_TRUE(CPU_EQUAL(&before[static_cast<std::size_t>(t)], &inside[static_cast<std::size_t>(t)]));
  }
  unsetenv("MPSFSI_NO_PIN");
}

}  // namespace
}  // namespace mpsfsi
