// Physics: the interface through which the time loop (common/driver) calls the
// physics a scene declares, in the order it declares them. A scene that
// declares none steps nothing. Modules (fluid/, solid/, coupling/) implement it;
// the application registers their factories in a PhysicsRegistry (no globals).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/check.hpp"
#include "common/checkpoint/state_stream.hpp"
#include "common/neighbour_search.hpp"
#include "common/particle_store.hpp"
#include "common/phase_timer.hpp"
#include "common/scene/scene_spec.hpp"

namespace mpsfsi {

// The state of one run, passed explicitly to every module.
struct RunContext {
  const SceneSpec& scene;
  ParticleStore& particles;
  NeighbourSearch& neighbours;
  PhaseTimers& timers;
  std::filesystem::path out_dir;  // empty when nothing is written (mpsfsi check)
  double time = 0.0;              // s, at the start of the current step
  std::int64_t step = 0;
};

// The run stopped because the state became unphysical (exit code 3). The
// driver throws it from its health checks; a module throws it for what only it
// can see (a pressure Poisson equation or a coupling iteration that does not
// converge, a runaway energy), with a message naming the step, the time, the
// particle if there is one, and the likely cause.
struct BlowUp : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Physics {
 public:
  virtual ~Physics() = default;
  virtual std::string_view name() const = 0;
  // Registers fields and neighbour radii, builds reference state. Called once,
  // after the particles are built and before the first step.
  virtual void setup(RunContext& ctx) = 0;
  // The largest stable step for the current state, s (the driver takes the
  // scene's dt, or less; a module that sub-cycles returns +inf).
  virtual double max_dt(const RunContext&) const { return std::numeric_limits<double>::infinity(); }
  // Advances from ctx.time to ctx.time + dt.
  virtual void step(RunContext& ctx, double dt) = 0;
  // Named interaction radii (m), for `mpsfsi check`.
  virtual std::vector<std::pair<std::string, double>> radii() const { return {}; }
  // After a blow-up: this module's settings that are known to blow up, with
  // the key and the fix (one sentence, no trailing period), or empty. The
  // driver appends it to the BlowUp's message, since the health check that
  // sees the damage cannot see the settings that caused it.
  virtual std::string blowup_hint() const { return {}; }
  // Checks against references, appended to summary.json at the end of the run.
  virtual void checks(const RunContext&, std::vector<Check>&) const {}
  // What the module's section asks for that runs, but maybe not as meant (a key of a
  // mode it does not run), after setup: with scene_warnings(), printed before the first
  // step, by `mpsfsi check`, and listed in summary.json's warnings.
  virtual std::vector<std::string> warnings() const { return {}; }
  // What happened in the run that changes how its results read (a solid that fractured
  // and holds its last state from then on), one sentence each: summary.json's `events`,
  // printed at the end of `mpsfsi run`.
  virtual std::vector<std::string> events() const { return {}; }
  // End of the run, also of one that blew up: write any extra outputs under ctx.out_dir.
  virtual void finish(RunContext&) {}
  // The driver reordered the particles (ParticleStore::permute) so that new
  // index i is old index new_to_old[i]. A module that keeps particle indices
  // (solid bonds, wall lists) remaps them here. Neighbour lists are rebuilt by
  // the driver right after.
  virtual void permuted(std::span<const std::uint32_t> /*new_to_old*/) {}

  // Checkpoints (common/checkpoint/checkpoint.hpp). The driver saves every
  // ParticleStore field itself; a module saves here whatever else it keeps
  // that the next step depends on and that setup() does not rebuild
  // identically: solid bonds and broken bonds, visco-plastic strains per bond,
  // solver warm starts, coupling relaxation factors, counters. On restart the
  // driver calls setup() and then load_state() with what save_state() wrote
  // (same order; StateReader throws on a mismatch). A module whose state is all
  // in particle fields needs neither. For a restarted run to be bitwise
  // identical to an uninterrupted one, everything that influences later steps
  // must be saved here or in fields.
  virtual void save_state(StateWriter& /*out*/) const {}
  virtual void load_state(StateReader& /*in*/) {}
};

class PhysicsRegistry {
 public:
  // The factory reads section.config with SceneReader and throws SceneError.
  using Factory = std::function<std::unique_ptr<Physics>(const PhysicsSection&, const SceneSpec&)>;
  void add(std::string name, Factory f) { factories_.emplace_back(std::move(name), std::move(f)); }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& [k, f] : factories_) n.push_back(k);
    return n;
  }
  // Throws SceneError at the section for a name nobody registered.
  std::unique_ptr<Physics> create(const PhysicsSection& section, const SceneSpec& scene) const {
    for (const auto& [k, f] : factories_)
      if (k == section.name) return f(section, scene);
    std::string known;
    for (const auto& [k, f] : factories_) known += (known.empty() ? "" : ", ") + k;
    std::string why;
    for (const auto& [k, w] : not_built_)
      if (k == section.name) why = "; " + w;
    throw SceneError(section.loc, section.key_path,
                     "unknown physics '" + section.name + "'; expected one of: " +
                         (known.empty() ? std::string("(none built)") : known) + why);
  }
  // A module the scene format names that this build does not have: a scene
  // that lists it is refused with `why` (what to do instead) appended.
  void add_not_built(std::string name, std::string why) { not_built_.emplace_back(std::move(name), std::move(why)); }

 private:
  std::vector<std::pair<std::string, Factory>> factories_;
  std::vector<std::pair<std::string, std::string>> not_built_;
};

}  // namespace mpsfsi
