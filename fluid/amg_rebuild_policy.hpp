// AmgRebuildPolicy: when amg_hypre builds its BoomerAMG hierarchy afresh
// instead of keeping the one it has (fluid/ppe_hypre.cpp, amg_setup_every > 1).
//
// A hierarchy built for an earlier system preconditions the later ones a
// little worse as the particles move, so a solve on a kept hierarchy may
// take more PCG iterations than the solve right after its setup. It is
// rebuilt at the next solve
//  - after setup_every solves (the scene's amg_setup_every), or
//  - once the iterations beyond those of its first solve add up to
//    extra_budget, about what one setup costs in iterations. Then the
//    iterations lost to an ageing hierarchy never exceed what a setup costs,
//    and a hierarchy that stays good is kept for the whole setup_every.
// (A solve on a kept hierarchy that misses the tolerance is rebuilt and
// repeated at once by the solver; built() then starts the count again.)
#pragma once

#include <stdexcept>
#include <string>

#include "fluid/amg_cycle.hpp"

namespace mpsfsi {

// One BoomerAMG setup of the dam break's PPE costs about 36 PCG iterations
// of the V-cycle at 24 444 particles (27 ms against 0.74 ms) and 40 at
// 1 008 733 (2.4 s against 60 ms), session 7, 2 threads.
inline constexpr int kAmgRebuildIterations = 32;

// The budget for a cycle: an iteration with the additive fine level costs
// about half of one with the V-cycle (0.34-0.39 against 0.70-0.83 ms at
// 24 444 particles, session 18), so a setup is worth twice as many. Over 300
// dam-break steps 64 built 10 hierarchies where 32 built 14, at the same
// speed within the noise.
inline int amg_rebuild_iterations(AmgCycle cycle) {
  return cycle == AmgCycle::additive_fine ? 2 * kAmgRebuildIterations : kAmgRebuildIterations;
}

class AmgRebuildPolicy {
 public:
  AmgRebuildPolicy(int setup_every, int extra_budget) : setup_every_(setup_every), budget_(extra_budget) {
    if (setup_every < 1 || extra_budget < 1)
      throw std::invalid_argument("AmgRebuildPolicy: setup_every (" + std::to_string(setup_every) +
                                  ") and the extra-iteration budget (" + std::to_string(extra_budget) +
                                  ") must be at least 1");
  }
  // Whether the next solve needs a fresh hierarchy (also before the first).
  bool rebuild_due() const { return !built_ || solves_ >= setup_every_ || extra_ >= budget_; }
  // The solve right after a setup took `iterations`.
  void built(int iterations) {
    built_ = true;
    fresh_ = iterations;
    solves_ = 1;
    extra_ = 0;
  }
  // A solve on the kept hierarchy met the tolerance in `iterations`.
  void kept(int iterations) {
    ++solves_;
    if (iterations > fresh_) extra_ += iterations - fresh_;
  }
  int solves_since_setup() const { return solves_; }
  int extra_iterations() const { return extra_; }

  // What the policy has counted, for a checkpoint (fluid/amg_state.hpp):
  // restored into a policy of the same setup_every and budget, it decides
  // the next solves as the saved one would have.
  struct Count {
    bool built = false;
    int fresh = 0;   // iterations of the solve after the last setup
    int solves = 0;  // solves on the current hierarchy
    int extra = 0;   // their iterations beyond `fresh`, summed
  };
  Count count() const { return {built_, fresh_, solves_, extra_}; }
  void restore(const Count& c) {
    if (c.fresh < 0 || c.solves < 0 || c.extra < 0 || (!c.built && (c.solves != 0 || c.extra != 0)))
      throw std::invalid_argument("AmgRebuildPolicy: a count with negative or inconsistent entries");
    built_ = c.built;
    fresh_ = c.fresh;
    solves_ = c.solves;
    extra_ = c.extra;
  }

 private:
  int setup_every_;
  int budget_;
  bool built_ = false;
  int fresh_ = 0;
  int solves_ = 0;
  int extra_ = 0;
};

}  // namespace mpsfsi
