// Physics modules for the reliability tests (issue 5): small, deterministic,
// with state outside the ParticleStore, so that checkpoints, restarts,
// determinism and blow-ups can be tested before the real modules land.
#pragma once

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/driver.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"

namespace mpsfsi::testing {

// "wobble": every particle oscillates about an anchor that the module keeps
// (not in a field), driven by a phase that advances irregularly with a step
// counter; a field "heat" relaxes towards a value of the phase. An OpenMP
// loop over particles (independent updates: results do not depend on the
// thread count). config: {save: true|false (default true), sleep_ms: N}.
class Wobble : public Physics {
 public:
  Wobble(bool save, int sleep_ms) : save_(save), sleep_ms_(sleep_ms) {}
  std::string_view name() const override { return "wobble"; }
  void setup(RunContext& ctx) override {
    auto& s = ctx.particles;
    s.add_field<Vec2>("velocity");
    s.add_field<double>("heat", 0.0);
    const auto p = s.position();
    anchor_.assign(p.begin(), p.end());
  }
  void step(RunContext& ctx, double dt) override {
    auto& s = ctx.particles;
    auto x = s.position();
    auto v = s.field<Vec2>("velocity");
    auto heat = s.field<double>("heat");
    const auto id = s.id();
    const double ph = phase_;
    const auto n = static_cast<std::ptrdiff_t>(s.size());
    const double w2 = 400.0;  // omega^2, 1/s^2: period 0.31 s
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const double drive = 0.05 * std::sin(ph + 0.37 * id[i]);  // m/s^2
      const Vec2 a{-w2 * (x[i].x - anchor_[i].x) + drive, -w2 * (x[i].y - anchor_[i].y) + 0.5 * drive};
      v[i] = v[i] + dt * a;
      x[i] = x[i] + dt * v[i];
      heat[i] = 0.9 * heat[i] + std::cos(ph * (1.0 + 0.01 * id[i]));
    }
    phase_ += dt * (30.0 + 7.0 * std::sin(static_cast<double>(counter_)));
    ++counter_;
    if (sleep_ms_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms_));
  }
  void save_state(StateWriter& w) const override {
    if (!save_) return;
    w.put_vector(anchor_);
    w.put(phase_);
    w.put(counter_);
  }
  void load_state(StateReader& r) override {
    if (!save_) return;
    r.get_vector(anchor_);
    r.get(phase_);
    r.get(counter_);
  }

 private:
  bool save_;
  int sleep_ms_;
  std::vector<Vec2> anchor_;
  double phase_ = 0.0;
  std::int64_t counter_ = 0;
};

// "bomb": at the start of step `at_step` it damages the particle with id
// `particle`: mode nan (velocity NaN), leave (moved far outside the domain),
// fast (a speed of 1e3 m/s), throw (throws BlowUp like a solver that does not
// converge), fail (throws a plain std::runtime_error, as the fluid's solver does
// when it breaks down: the driver must treat it as a blow-up too). `hint`
// (optional) is what blowup_hint() returns.
class Bomb : public Physics {
 public:
  Bomb(std::int64_t at_step, std::int32_t particle, std::string mode, std::string hint = {})
      : at_(at_step), particle_(particle), mode_(std::move(mode)), hint_(std::move(hint)) {}
  std::string_view name() const override { return "bomb"; }
  std::string blowup_hint() const override { return hint_; }
  void setup(RunContext& ctx) override { ctx.particles.add_field<Vec2>("velocity"); }
  void step(RunContext& ctx, double) override {
    if (ctx.step != at_) return;
    auto& s = ctx.particles;
    const auto id = s.id();
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (id[i] != particle_) continue;
      if (mode_ == "nan") s.field<Vec2>("velocity")[i].x = std::numeric_limits<double>::quiet_NaN();
      if (mode_ == "leave") s.position()[i] = Vec2{1.0e3, 0.0};
      if (mode_ == "fast") s.field<Vec2>("velocity")[i] = Vec2{1.0e3, 0.0};
    }
    if (mode_ == "throw")
      throw BlowUp("step " + std::to_string(ctx.step) +
                   ": pressure Poisson equation did not converge (test module); likely cause: test");
    if (mode_ == "fail")
      throw std::runtime_error("step " + std::to_string(ctx.step) +
                               ": the solve broke down (test module); likely cause: test");
  }

 private:
  std::int64_t at_;
  std::int32_t particle_;
  std::string mode_;
  std::string hint_;
};

inline PhysicsRegistry test_registry() {
  PhysicsRegistry r;
  r.add("wobble", [](const PhysicsSection& s, const SceneSpec&) {
    const bool save = !s.config["save"] || s.config["save"].as<bool>();
    const int sleep_ms = s.config["sleep_ms"] ? s.config["sleep_ms"].as<int>() : 0;
    return std::make_unique<Wobble>(save, sleep_ms);
  });
  r.add("bomb", [](const PhysicsSection& s, const SceneSpec&) {
    return std::make_unique<Bomb>(s.config["at_step"].as<std::int64_t>(), s.config["particle"].as<std::int32_t>(),
                                  s.config["mode"].as<std::string>(),
                                  s.config["hint"] ? s.config["hint"].as<std::string>() : std::string());
  });
  return r;
}

// A 12 x 8 block of fluid particles at 0.01 m, two probes (one every step,
// one every 0.013 s: not commensurate with the checkpoints) and `physics`.
inline std::string test_scene(const std::string& physics, double end = 0.2, double dt = 0.001,
                              double every = 0.02) {
  std::ostringstream s;
  s << "name: wob\n"
       "spacing: 0.01\n"
       "domain: {min: [-0.2, -0.2], max: [0.4, 0.4]}\n"
    << "time: {end: " << end << ", dt: " << dt << "}\n"
    << "output: {every: " << every << "}\n"
    << "materials:\n  water: {type: fluid}\n"
       "regions:\n"
       "  - {name: blob, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.11, 0.07]}\n"
       "probes:\n"
       "  - {name: p0, type: particle, field: position, particle: 5}\n"
       "  - {name: heat, type: body, field: heat, region: blob, every: 0.013}\n"
       "physics:\n"
    << physics;
  return s.str();
}

// A fresh, empty scratch directory NAME (not created), on tmpfs when there is one: every
// output is fsynced, which costs ~50 ms a file on this machine's disk and nothing on tmpfs
// (the logic tested is the same).
inline std::filesystem::path fresh_scratch_dir(const std::string& name) {
  std::error_code ec;
  const std::filesystem::path base =
      std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm")
                                                    : std::filesystem::temp_directory_path();
  const std::filesystem::path d = base / name;
  std::filesystem::remove_all(d);
  return d;
}

inline std::string slurp_bytes(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Every result file of a run (vtk/*, *.pvd, probes/*), name -> bytes; not
// summary.json (wall times) and not the checkpoints.
inline std::vector<std::pair<std::string, std::string>> result_files(const std::filesystem::path& out) {
  std::vector<std::pair<std::string, std::string>> r;
  for (const auto& e : std::filesystem::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    const auto rel = std::filesystem::relative(e.path(), out).string();
    if (rel.starts_with("vtk/") || rel.starts_with("probes/") || rel.ends_with(".pvd"))
      r.emplace_back(rel, slurp_bytes(e.path()));
  }
  std::sort(r.begin(), r.end());
  return r;
}

}  // namespace mpsfsi::testing
