// Runs a case scene through SolidPhysics directly (no CLI): load_scene + build_particles,
// setup, the driver's fixed steps, checks().
#pragma once

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/neighbour_search.hpp"
#include "common/particle_store.hpp"
#include "common/phase_timer.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"
#include "solid/register_solid.hpp"
#include "solid/solid_physics.hpp"

namespace mpsfsi::test {

struct CaseRun {
  SceneSpec scene;
  ParticleStore particles;
  std::unique_ptr<Physics> physics;
  std::vector<Check> checks;
  double seconds = 0.0;
  SolidPhysics& solid() { return dynamic_cast<SolidPhysics&>(*physics); }
  const Check* check(const std::string& name) const {
    for (const auto& c : checks)
      if (c.name == name) return &c;
    return nullptr;
  }
};

// A solid scene set up through SolidPhysics (build_particles, setup: a bad scene throws
// SceneError here), ready to step as the driver does. Not movable: ctx refers to the members.
struct SolidSetup {
  SceneSpec scene;
  ParticleStore particles;
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ctx{scene, particles, ns, timers, {}, 0.0, 0};
  std::unique_ptr<Physics> physics;
  explicit SolidSetup(SceneSpec s) : scene(std::move(s)) {
    build_particles(scene, particles);
    PhysicsRegistry reg;
    register_solid(reg);
    physics = reg.create(scene.physics.at(0), scene);
    physics->setup(ctx);
  }
  SolidSetup(const SolidSetup&) = delete;
  SolidSetup& operator=(const SolidSetup&) = delete;
  void step(double dt) {
    physics->step(ctx, dt);
    ctx.time += dt;
    ++ctx.step;
  }
  SolidPhysics& solid() { return dynamic_cast<SolidPhysics&>(*physics); }
};

inline std::unique_ptr<CaseRun> run_case(const std::string& scene_path, const std::vector<std::string>& overrides = {}) {
  auto r = std::make_unique<CaseRun>();
  r->scene = load_scene(scene_path, overrides);
  build_particles(r->scene, r->particles);
  PhysicsRegistry reg;
  register_solid(reg);
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ctx{r->scene, r->particles, ns, timers, {}, 0.0, 0};
  const auto t0 = std::chrono::steady_clock::now();
  r->physics = reg.create(r->scene.physics.at(0), r->scene);
  r->physics->setup(ctx);
  const double dt = r->scene.time.dt;
  const auto steps = static_cast<long>(std::llround(r->scene.time.end / dt));
  for (long k = 0; k < steps; ++k) {
    r->physics->step(ctx, dt);
    ctx.time += dt;
    ++ctx.step;
  }
  r->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r->physics->checks(ctx, r->checks);
  return r;
}

}  // namespace mpsfsi::test
