// ProbeLog: the scene's probes (common/io/probes.hpp semantics and files) with
// a state that a checkpoint can save and a restart restore.
//
// ProbeSet keeps its rows and schedule private, so the log drives one
// ProbeSet per probe itself: it replays ProbeSet's schedule (a probe samples
// at its first call, then when t >= t_first + k * every with a slack of
// 1e-6 every; never two rows at one time) and samples with force = true when
// a probe is due. Each per-probe ProbeSet writes to a scratch directory
// (DIR/.probes-work/N/); flush() writes the final DIR/probes/NAME.csv as the
// header, the rows from before the restart (if any) and the scratch rows.
// The files are therefore the same bytes whether or not the run was
// restarted. (A state accessor on ProbeSet would make the scratch copy
// unnecessary; see the report of issue 5.)
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/check.hpp"
#include "common/checkpoint/state_stream.hpp"
#include "common/io/probes.hpp"
#include "common/particle_store.hpp"
#include "common/scene/scene_spec.hpp"

namespace mpsfsi {

class ProbeLog {
 public:
  // Throws SceneError as ProbeSet does (duplicate names, unknown regions, ...).
  ProbeLog(const SceneSpec& scene, const std::filesystem::path& out_dir);
  ~ProbeLog();
  ProbeLog(const ProbeLog&) = delete;
  ProbeLog& operator=(const ProbeLog&) = delete;

  void sample(double t, const ParticleStore& store, bool force = false);
  // Writes DIR/probes/*.csv (atomically). Throws IoError.
  void flush();
  // The scene's checks on the final probe values (evaluate_checks semantics).
  std::vector<Check> checks() const;

  // The rows so far and the schedule (flush() first so that the text is current).
  void save(StateWriter& w) const;
  void load(StateReader& r);

 private:
  struct Entry;
  const SceneSpec& scene_;
  std::filesystem::path out_dir_;
  std::vector<std::unique_ptr<Entry>> entries_;
};

}  // namespace mpsfsi
