// PinnedThreads: for the length of a scope, each OpenMP thread on a CPU of its own.
//
// Why. On the 2-core CI VM the first parallel phases of a fresh process ran about 2x
// slower in about half of the runs, and the cause was where the threads ran, not the
// fresh memory. The ghost cantilever at 4257 particles (bench_solid_static --ghost-first,
// 10 runs): its assembly took 0.073-0.136 s in 6 runs and 0.038-0.058 s in the others,
// with only the parallel phases slower (D and R, the rows and their CSC, each about 2x:
// the two threads on one core), while the factorisation later in the same process did not
// vary. With OMP_PROC_BIND=true the assembly took 0.038-0.043 s in 10 of 10 runs.
// Binding for a whole run is no default, though: the fluid benchmark ran 5-10 % slower
// bound (3 + 4 alternated pairs), where threads that may move away from a busy core do
// better; and placing the threads once at the start, then letting them go, did not help.
// So the ghost assembly (solid/ghost_surface.cpp) pins the threads for its own length:
// 8 alternated fresh-process pairs in a slow phase of the VM, assembly 0.047-0.066 s
// against 0.050-0.094 s, assembly + factorisation + first solve 0.149-0.193 s (8 of 8
// under 0.2 s) against 0.140-0.240 s (4 of 8). Pinning the factorisation as well did not
// make it faster (0.094-0.136 s against 0.095-0.128 s in the same phase), so it is not.
//
// Does nothing when the user placed the threads (OMP_PROC_BIND, OMP_PLACES or
// GOMP_CPU_AFFINITY set), when MPSFSI_NO_PIN is set, when the process may run on fewer
// CPUs than it has OpenMP threads or on one only, inside a parallel region, or where the
// platform has no thread affinity (not Linux). Parallel regions inside the scope should
// use at most omp_get_max_threads() threads (OpenMP's pool, which the scope pins), as the
// solid's do.
#pragma once

#include <memory>
#include <vector>

namespace mpsfsi {

// Whether the environment places the threads itself or asks not to pin them
// (OMP_PROC_BIND, OMP_PLACES, GOMP_CPU_AFFINITY or MPSFSI_NO_PIN set): PinnedThreads then
// does nothing.
bool thread_placement_from_environment();

class PinnedThreads {
 public:
  PinnedThreads();
  ~PinnedThreads();  // each thread back on the CPUs it could use before
  PinnedThreads(const PinnedThreads&) = delete;
  PinnedThreads& operator=(const PinnedThreads&) = delete;
  // The CPU each OpenMP thread runs on inside the scope (index: thread number); empty
  // when the scope does nothing.
  const std::vector<int>& cpus() const { return cpus_; }

 private:
  struct Saved;
  std::unique_ptr<Saved> saved_;  // each thread's CPU set before (Linux only)
  std::vector<int> cpus_;
};

}  // namespace mpsfsi
