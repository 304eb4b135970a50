// Runs a fluid case scene directly (load_scene + build_particles + MpsFluid),
// without the CLI, for the regression tests.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/checkpoint/checkpoint.hpp"
#include "common/checkpoint/state_stream.hpp"
#include "common/driver.hpp"
#include "common/neighbour_search.hpp"
#include "common/particle_store.hpp"
#include "common/phase_timer.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"
#include "fluid/mps_fluid.hpp"
#include "fluid/register_fluid.hpp"

namespace mpsfsi::test {

struct CaseRun {
  SceneSpec scene;
  ParticleStore particles;
  NeighbourSearch neighbours;
  PhaseTimers timers;
  std::unique_ptr<MpsFluid> fluid;
  std::unique_ptr<RunContext> ctx;

  // Loads the scene (path relative to the source tree) with --set overrides.
  explicit CaseRun(const std::string& rel, const std::vector<std::string>& overrides = {}) {
    scene = load_scene(std::string(MPSFSI_SOURCE_DIR) + "/" + rel, overrides);
    start(rel);
  }
  // A scene given as YAML text (in-memory tests); sorted: the particles
  // sorted by cell as a run has them (build_sorted_particles), instead of the
  // builder's order.
  struct Text { std::string yaml; };
  explicit CaseRun(const Text& text, bool sorted = false) {
    scene = parse_scene(text.yaml, "t.yaml");
    start("t.yaml", sorted);
  }

  // Steps k times with the scene's dt.
  void steps(int k) {
    for (int s = 0; s < k; ++s) {
      fluid->step(*ctx, scene.time.dt);
      ctx->time += scene.time.dt;
      ++ctx->step;
    }
  }

  // Steps to `end` (s) with the scene's dt (or the fluid's adaptive limit), as the
  // driver does: the last step is not shortened, so the run may end after `end`;
  // calls every(step) after each step.
  template <class F>
  void run_to(double end, F&& every) {
    while (ctx->time < end - 1e-12) {
      const double dt = std::min(scene.time.dt, fluid->max_dt(*ctx));
      fluid->step(*ctx, dt);
      ctx->time += dt;
      ++ctx->step;
      every();
    }
  }
  void run_to(double end) { run_to(end, [] {}); }

 private:
  void start(const std::string& name, bool sorted = false) {
    if (sorted) build_sorted_particles(scene, particles);
    else build_particles(scene, particles);
    const PhysicsSection* sec = nullptr;
    for (const auto& s : scene.physics)
      if (s.name == "fluid") sec = &s;
    if (sec == nullptr) throw std::runtime_error(name + ": no fluid section");
    fluid = std::make_unique<MpsFluid>(read_fluid_config(*sec, scene), scene);
    ctx = std::make_unique<RunContext>(RunContext{scene, particles, neighbours, timers, {}, 0.0, 0});
    fluid->setup(*ctx);
  }
};

// The fluid's saved state, for bitwise comparisons of runs.
inline std::string state_blob(const MpsFluid& f) {
  StateWriter w;
  f.save_state(w);
  return w.take();
}

// Continues `from` in the fresh run `to` as a restart does: setup() (done by
// the CaseRun), the particle fields, then load_state() of `state`, in the
// driver's order; time and step follow.
inline void restore_into(const CaseRun& from, const std::string& state, CaseRun& to) {
  restore_fields(capture_fields(from.particles), from.particles.size(), to.particles);
  StateReader r(state, "test");
  to.fluid->load_state(r);
  r.expect_end();
  to.ctx->time = from.ctx->time;
  to.ctx->step = from.ctx->step;
}

}  // namespace mpsfsi::test
