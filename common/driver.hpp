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
};

// A user error in how the run was asked for (the output directory, ...): exit 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The run stopped because the state became unphysical: exit 3.
struct BlowUp : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunOutcome {
  int exit_code = kExitOk;
  RunSummary summary;
};

// Runs the scene. Throws SceneError / UsageError before anything is written
// (exit 2); IoError when an output cannot be written. A blow-up during the run
// is not thrown: the last frame and summary.json (status "failed", message)
// are written and exit_code is kExitBlowUp.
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
};
// Builds the particles and sets up the physics (so their sections are
// validated); throws SceneError for anything wrong.
SceneReport inspect_scene(const SceneSpec& scene, const PhysicsRegistry& registry);

}  // namespace mpsfsi
