// Checkpoint records of amg_hypre's kept state (amg_setup_every > 1): the
// AMG hierarchy it keeps between solves and its rebuild policy's count.
// With both in the checkpoint, a restarted run takes the same hierarchy for
// its next solves as the uninterrupted run, so it is bitwise identical to it
// (docs/fluid-speed.md, "Session 9"). The hierarchy is written as what
// AmgHierarchy::set() was given (coarse operators, interpolations, fine
// rows); reading it back calls set() again, whose transposes, l1 norms and
// dense factor are deterministic.
#pragma once

#include "common/checkpoint/state_stream.hpp"
#include "fluid/amg_hierarchy.hpp"
#include "fluid/amg_rebuild_policy.hpp"

namespace mpsfsi {

// An empty hierarchy (never set, or dropped after each solve as with
// amg_setup_every = 1) is written as one zero byte.
void save_amg_hierarchy(StateWriter& w, const AmgHierarchy& h);
// Into h, with h's relaxation weight. Throws CheckpointError (through
// StateReader::fail) on a record that is truncated or whose matrices do not
// fit together; h is then left empty.
void load_amg_hierarchy(StateReader& r, AmgHierarchy& h);

void save_rebuild_count(StateWriter& w, const AmgRebuildPolicy& p);
void load_rebuild_count(StateReader& r, AmgRebuildPolicy& p);

}  // namespace mpsfsi
