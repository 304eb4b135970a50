// AmgCycle: which cycle AmgHierarchy::apply runs (fluid/amg_hierarchy.hpp),
// the scene's physics.fluid.amg_cycle for the amg_hypre solver.
//
//  - v: the multiplicative V(1,1)-cycle on every level. Its fine level
//    reads the fine matrix twice (the residual after the pre-sweep and the
//    one before the post-sweep), and the PCG reads it a third time for its
//    product: three passes over the largest matrix per iteration.
//  - additive_fine (the default): the finest level is additive, the
//    levels below it a V-cycle as above:
//      z = D_0^{-1} r + P_0 V_1(P_0^T r),
//    symmetric positive definite when V_1 is (D_0 the same l1-Jacobi
//    diagonal as the V-cycle's). It needs about twice the PCG iterations
//    (19.9 against 10.8 per step in the 24 444-particle dam break) but no
//    pass over the fine matrix at all, so one PCG iteration reads that
//    matrix once instead of three times: the PPE solve took 7.4-8.0 against
//    9.5-9.8 ms per step at 24 444 particles and 372-374 against 492-517 ms
//    at 1 008 733 (alternated runs, session 18, docs/fluid-speed.md). (Vassilevski & Yang 2014 study the same
//    family of additive multigrid variants for their fewer passes.)
#pragma once

#include <string>
#include <vector>

namespace mpsfsi {

enum class AmgCycle { v, additive_fine };

inline std::vector<std::string> amg_cycle_names() { return {"additive_fine", "v"}; }

// The name as the scene writes it (amg_cycle_names); the caller has checked it.
inline AmgCycle amg_cycle_from_name(const std::string& name) {
  return name == "v" ? AmgCycle::v : AmgCycle::additive_fine;
}

}  // namespace mpsfsi
