// The run directory (--out): who may write to it, what --overwrite removes, the stale
// temporaries a killed run leaves, and the output schedules' next times.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/io/run_lock.hpp"

namespace mpsfsi {

// Takes the run's lock on `out` (an existing directory) into `lock`; UsageError naming
// the directory if another run holds it.
void take_lock(const std::filesystem::path& out, std::optional<RunLock>& lock);

// A new run's directory: created if missing, locked (take_lock), and if it holds
// anything, reused only with `overwrite`, after removing our own outputs (the driver's,
// files named MODULE_* of the given module names, our hidden scratch files). UsageError
// for a file in the way, a non-empty directory without `overwrite`, or another run.
void prepare_out_dir(const std::filesystem::path& out, bool overwrite, const std::vector<std::string>& modules,
                     std::optional<RunLock>& lock);

// Removes the temporaries of atomic writes (".NAME.tmp-*") that a killed run left in the
// run's directories.
void remove_stale_temporaries(const std::filesystem::path& out, const std::filesystem::path& checkpoints);

// The first time of a schedule of `every` (frames, checkpoints) after t, from `next`.
double next_after(double next, double every, double t);

}  // namespace mpsfsi
