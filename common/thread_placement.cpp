#include "common/thread_placement.hpp"

#include <cstdlib>

#if defined(__linux__)
#include <omp.h>
#include <pthread.h>
#include <sched.h>
#endif

namespace mpsfsi {

bool thread_placement_from_environment() {
  for (const char* v : {"OMP_PROC_BIND", "OMP_PLACES", "GOMP_CPU_AFFINITY", "MPSFSI_NO_PIN"})
    if (std::getenv(v)) return true;
  return false;
}

#if defined(__linux__)
struct PinnedThreads::Saved {
  std::vector<cpu_set_t> sets;  // per thread
};

PinnedThreads::PinnedThreads() {
  if (thread_placement_from_environment() || omp_in_parallel()) return;
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (pthread_getaffinity_np(pthread_self(), sizeof allowed, &allowed) != 0) return;
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &allowed)) cpus.push_back(c);
  const int threads = omp_get_max_threads();
  if (cpus.size() < 2 || threads < 2 || static_cast<std::size_t>(threads) > cpus.size()) return;
  auto saved = std::make_unique<Saved>();
  saved->sets.resize(static_cast<std::size_t>(threads));
  std::vector<int> placed(static_cast<std::size_t>(threads), -1);
  bool all = true;
#pragma omp parallel num_threads(threads) reduction(&& : all)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    pthread_getaffinity_np(pthread_self(), sizeof(cpu_set_t), &saved->sets[t]);
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpus[t], &one);
    // A thread's own affinity call moves it to that CPU before it returns.
    all = pthread_setaffinity_np(pthread_self(), sizeof one, &one) == 0;
    placed[t] = sched_getcpu();
  }
  saved_ = std::move(saved);
  if (all) cpus_ = std::move(placed);
}

PinnedThreads::~PinnedThreads() {
  if (!saved_) return;
  const int threads = static_cast<int>(saved_->sets.size());
#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    pthread_setaffinity_np(pthread_self(), sizeof(cpu_set_t), &saved_->sets[t]);
  }
}
#else
struct PinnedThreads::Saved {};
PinnedThreads::PinnedThreads() = default;
PinnedThreads::~PinnedThreads() = default;
#endif

}  // namespace mpsfsi
