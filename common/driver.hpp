// The time loop: builds the scene's particles, sets up the physics it declares
// (in the order it declares them), steps them to the end time, and writes the
// outputs of docs/outputs.md (VTK frames, .pvd, probes, summary.json,
// scene.used.yaml). A scene that declares no physics steps nothing: the
// particles stay at rest and the outputs are still written.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/io/summary.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"

namespace mpsfsi {

// Exit codes of `mpsfsi run` (and of run_scene's outcome).
enum ExitCode : int {
  kExitOk = 0,
  kExitError = 1,       // output could not be written, internal error
  kExitBadInput = 2,    // the scene or the command line is wrong: nothing was run
  kExitBlowUp = 3,      // the run stopped: NaN/Inf, a particle left the domain, ...
};

struct ProgressInfo {
  double time = 0.0;       // s, physical
  double end = 0.0;        // s
  std::int64_t step = 0;
  double wall = 0.0;       // s since the time loop started
};

struct RunOptions {
  std::filesystem::path out_dir;
  bool overwrite = false;  // replace the outputs of an earlier run in out_dir
  std::function<void(const ProgressInfo&)> progress;  // after every step (throttle it yourself)
  // Write a checkpoint (out_dir/checkpoint/, see common/checkpoint/checkpoint.hpp)
  // every this many seconds of physical time; 0: none. Negative: as the
  // checkpoint being restarted from says (or none for a fresh run).
  double checkpoint_every = -1.0;
  // Continue the run in out_dir from its latest checkpoint instead of starting
  // it: the outputs are continued in place (frames and probe rows from before
  // the checkpoint are kept, later ones rewritten). With the same scene, the
  // results are bitwise identical to those of an uninterrupted run.
  bool restart = false;
  // Runaway check: a particle whose speed times the step exceeds max_courant
  // particle spacings stops the run (exit 3). 0 disables it.
  double max_courant = 1.0;
  // Called once, when the scene has been validated and the outputs are
  // prepared, just before the first step, with scene_warnings() (also in the
  // summary's `warnings`); not called when there are none.
  std::function<void(const std::vector<std::string>&)> warnings;
};

// A user error in how the run was asked for (the output directory, ...): exit 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// BlowUp (the run stopped because the state became unphysical: exit 3) is
// declared in common/physics.hpp, so that modules can throw it too.

struct RunOutcome {
  int exit_code = kExitOk;
  RunSummary summary;
};

// Builds the scene's particles (build_particles) and sorts them by cell of
// 2.1 l0, so that neighbours are close in memory (the cache locality the
// gather loops and the PPE's matrix passes rely on). run_scene starts from
// this order; the benchmarks in bench/ build their particles with it too, so
// that they time what a run does.
void build_sorted_particles(const SceneSpec& scene, ParticleStore& store);

// Runs the scene. Throws SceneError / UsageError before anything is written
// (exit 2; also for a restart without a usable checkpoint or one that does not
// fit the scene); IoError when an output cannot be written. A blow-up during
// the run is not thrown: the last frame, summary.json (status "failed",
// message) and out_dir/checkpoint/blowup.ckpt (the state at the failure, for
// diagnosis) are written and exit_code is kExitBlowUp. Deterministic: the same
// scene gives bitwise identical outputs (summary.json's timings aside) on any
// number of threads, provided the physics modules are (gather loops, no
// floating-point reductions whose order depends on the threads).
RunOutcome run_scene(const SceneSpec& scene, const PhysicsRegistry& registry, const RunOptions& options);

// What a run would build, without running (mpsfsi check).
struct SceneReport {
  std::array<std::size_t, kKindCount> counts{};  // particles by Kind
  std::size_t total = 0;
  struct Radius {
    std::string module, name;
    double re = 0.0;       // m
    double n0 = 0.0;       // square-lattice number density for re
    double lambda0 = 0.0;  // m^2
    int neighbours = 0;
  };
  std::vector<Radius> radii;
  std::vector<std::string> physics;  // in stepping order
  std::vector<std::string> warnings;  // scene_warnings()
};
// Builds the particles and sets up the physics (so their sections are
// validated); throws SceneError for anything wrong.
SceneReport inspect_scene(const SceneSpec& scene, const PhysicsRegistry& registry);

}  // namespace mpsfsi
