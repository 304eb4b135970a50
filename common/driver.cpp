#include "common/driver.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "common/cell_grid.hpp"
#include "common/checkpoint/checkpoint.hpp"
#include "common/checkpoint/probe_log.hpp"
#include "common/io/atomic_file.hpp"
#include "common/io/probes.hpp"
#include "common/io/pvd_series.hpp"
#include "common/run_dir.hpp"
#include "common/io/used_scene.hpp"
#include "common/io/vtu_writer.hpp"
#include "common/kernel.hpp"
#include "common/scene/scene_diff.hpp"
#include "common/scene/scene_warnings.hpp"

namespace mpsfsi {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<std::unique_ptr<Physics>> make_modules(const SceneSpec& scene,
                                                   const PhysicsRegistry& registry) {
  std::vector<std::unique_ptr<Physics>> m;
  for (const auto& s : scene.physics) m.push_back(registry.create(s, scene));
  return m;
}

// Names a particle for messages: id, kind, region.
std::string describe_particle(const SceneSpec& scene, const ParticleStore& s, std::size_t i) {
  std::ostringstream m;
  m << "particle id " << s.id()[i] << " (" << kind_name(s.kind()[i]);
  if (s.has_field("region")) {
    const int r = s.field<std::int32_t>("region")[i];
    if (r >= 0 && static_cast<std::size_t>(r) < scene.regions.size())
      m << ", region '" << scene.regions[static_cast<std::size_t>(r)].name << "'";
  }
  m << ")";
  return m.str();
}

// After each step: every position and velocity finite, every particle inside
// the domain, no particle faster than max_courant spacings per step. Throws
// BlowUp naming the step, the time, the particle and the likely cause. The
// particle named is the lowest index that fails, whatever the thread count.
void check_health(const RunContext& ctx, double dt, double max_courant) {
  const auto& s = ctx.particles;
  const auto pos = s.position();
  const bool has_v = s.has_field("velocity");
  const auto vel = has_v ? s.field<Vec2>("velocity") : std::span<const Vec2>{};
  const Vec2 lo = ctx.scene.domain_min, hi = ctx.scene.domain_max;
  const double vmax = max_courant > 0.0 && dt > 0.0 ? max_courant * ctx.scene.spacing / dt : 0.0;
  const double vmax2 = vmax * vmax;
  const bool check_speed = has_v && vmax > 0.0;
  const auto n = static_cast<std::ptrdiff_t>(s.size());
  std::ptrdiff_t bad_nan = n, bad_out = n, bad_fast = n;
#pragma omp parallel for schedule(static) reduction(min : bad_nan, bad_out, bad_fast)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!is_finite(pos[i]) || (has_v && !is_finite(vel[i]))) bad_nan = std::min(bad_nan, i);
    else if (pos[i].x < lo.x || pos[i].x > hi.x || pos[i].y < lo.y || pos[i].y > hi.y)
      bad_out = std::min(bad_out, i);
    else if (check_speed && norm2(vel[i]) > vmax2)
      bad_fast = std::min(bad_fast, i);
  }
  if (bad_nan == n && bad_out == n && bad_fast == n) return;
  std::ostringstream m;
  m.precision(9);
  m << "step " << ctx.step << ", t = " << ctx.time << " s: ";
  if (bad_nan < n) {
    const auto i = static_cast<std::size_t>(bad_nan);
    m << describe_particle(ctx.scene, s, i) << " has a non-finite position or velocity; likely cause: "
      << "the time step is too large for the stiffness or the velocity (reduce time.dt), or the "
         "solver diverged";
  } else if (bad_out < n) {
    const auto i = static_cast<std::size_t>(bad_out);
    m << describe_particle(ctx.scene, s, i) << " left the domain at (" << pos[i].x << ", " << pos[i].y
      << "), domain [" << lo.x << ", " << hi.x << "] x [" << lo.y << ", " << hi.y
      << "]; likely cause: a time step too large for the velocity (Courant number), a wall too thin "
         "(more layers), or a domain too small for the motion (enlarge domain)";
  } else {
    const auto i = static_cast<std::size_t>(bad_fast);
    const double speed = norm(vel[i]);
    m << describe_particle(ctx.scene, s, i) << " at (" << pos[i].x << ", " << pos[i].y << ") moves at "
      << speed << " m/s, " << speed * dt / ctx.scene.spacing << " particle spacings per step (limit "
      << max_courant << "); likely cause: runaway kinetic energy: a time step too large for the "
         "velocity or the stiffness (reduce time.dt), a pressure or solid solve that diverged, or "
         "particles pushed through a wall";
  }
  throw BlowUp(m.str());
}

class FrameWriter {
 public:
  FrameWriter(const SceneSpec& scene, const fs::path& out)
      : scene_(scene), out_(out), pvd_(out / (scene.name + ".pvd")) {}
  void write(double t, const ParticleStore& s) {
    char name[64];
    std::snprintf(name, sizeof name, "_%06d.vtu", frame_++);
    const std::string rel = "vtk/" + scene_.name + name;
    VtuOptions o;
    o.time = t;
    write_vtu(out_ / rel, s, scene_.output.fields, o);
    pvd_.add(t, rel);
    last_ = t;
  }
  double last_time() const { return last_; }
  int frames() const { return frame_; }
  const std::vector<std::pair<double, std::string>>& series() const { return pvd_.frames(); }
  // Continues a series written before a restart (rewrites the .pvd).
  void resume(int frames, const std::vector<std::pair<double, std::string>>& series) {
    pvd_ = PvdSeries(out_ / (scene_.name + ".pvd"));
    for (const auto& [t, rel] : series) pvd_.add(t, rel);
    frame_ = frames;
    last_ = series.empty() ? -1.0 : series.back().first;
    // Frames the interrupted run wrote after its checkpoint are written again
    // (same names); any beyond that would not be, so they go now.
    std::error_code ec;
    const std::string prefix = scene_.name + "_";
    for (const auto& e : fs::directory_iterator(out_ / "vtk", ec)) {
      const std::string f = e.path().filename().string();
      if (!f.starts_with(prefix) || !f.ends_with(".vtu")) continue;
      const std::string num = f.substr(prefix.size(), f.size() - prefix.size() - 4);
      if (num.empty() || num.size() > 12 || num.find_first_not_of("0123456789") != std::string::npos) continue;
      if (std::stoll(num) >= frames) fs::remove(e.path(), ec);
    }
  }

 private:
  const SceneSpec& scene_;
  fs::path out_;
  PvdSeries pvd_;
  int frame_ = 0;
  double last_ = -1.0;
};

void validate_output_fields(const SceneSpec& scene, const ParticleStore& s) {
  for (const auto& f : scene.output.fields) {
    if (s.has_field(f)) continue;
    std::string known;
    for (const auto& i : s.fields()) known += (known.empty() ? "" : ", ") + i.name;
    throw SceneError({scene.file, 0}, "output.fields",
                     "no particle field '" + f + "' in this run; fields: " + known);
  }
}

// A module's step that fails with anything but an output error (a solver that
// broke down, a particle that left the domain, ...) is a blow-up of the run:
// exit 3 with the last frame and a checkpoint, not an internal error.
void step_module(Physics& m, RunContext& ctx, double dt) {
  try {
    m.step(ctx, dt);
  } catch (const BlowUp&) {
    throw;
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& e) {
    const std::string what = e.what();
    const std::string name(m.name());
    std::ostringstream where;
    where.precision(9);
    where << "step " << ctx.step << ", t = " << ctx.time << " s: ";
    throw BlowUp(where.str() + (what.rfind(name + ":", 0) == 0 ? what : name + ": " + what));
  }
}

}  // namespace

void build_sorted_particles(const SceneSpec& scene, ParticleStore& store) {
  build_particles(scene, store);
  if (store.size() == 0) return;
  CellGrid grid;
  grid.build(store.position(), 2.1 * scene.spacing);
  store.permute(grid.cell_order());
}

SceneReport inspect_scene(const SceneSpec& scene, const PhysicsRegistry& registry) {
  ParticleStore store;
  build_sorted_particles(scene, store);
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ctx{scene, store, ns, timers, {}, 0.0, 0};
  auto modules = make_modules(scene, registry);
  SceneReport r;
  for (auto& m : modules) {
    m->setup(ctx);
    r.physics.emplace_back(m->name());
    for (const auto& [name, re] : m->radii()) {
      const auto c = square_lattice_constants(scene.spacing, re);
      r.radii.push_back({std::string(m->name()), name, re, c.n0, c.lambda0, c.neighbours});
    }
  }
  validate_output_fields(scene, store);
  validate_probe_fields(scene, store);
  for (int k = 0; k < kKindCount; ++k) r.counts[static_cast<std::size_t>(k)] = store.count(static_cast<Kind>(k));
  r.total = store.size();
  r.warnings = scene_warnings(scene);
  for (const auto& m : modules)
    for (auto& w : m->warnings()) r.warnings.push_back(std::move(w));
  return r;
}

namespace {

// The time-loop state that is not in the particles or the modules.
struct LoopState {
  double time_carry = 0.0;  // Kahan compensation: t = sum of dt without drift
  double next_frame = 0.0;
  double checkpoint_every = 0.0;
  double next_checkpoint = 0.0;
};

CheckpointData capture(const SceneSpec& scene, const RunContext& ctx, const LoopState& loop,
                       const FrameWriter& frames, const ProbeLog& probes,
                       const std::vector<std::unique_ptr<Physics>>& modules) {
  CheckpointData d;
  d.scene = scene.name;
  d.time = ctx.time;
  d.step = ctx.step;
  d.time_carry = loop.time_carry;
  d.next_frame = loop.next_frame;
  d.frames = frames.frames();
  d.pvd = frames.series();
  d.checkpoint_every = loop.checkpoint_every;
  d.next_checkpoint = loop.next_checkpoint;
  d.particles = ctx.particles.size();
  d.fields = capture_fields(ctx.particles);
  StateWriter pw;
  probes.save(pw);
  d.probes = pw.take();
  for (const auto& m : modules) {
    StateWriter w;
    m->save_state(w);
    d.modules.emplace_back(std::string(m->name()), w.take());
  }
  return d;
}

// Puts a checkpoint's state into a freshly set-up run. Throws CheckpointError.
void restore(const CheckpointData& d, const SceneSpec& scene, RunContext& ctx, LoopState& loop,
             FrameWriter& frames, ProbeLog& probes, std::vector<std::unique_ptr<Physics>>& modules,
             const std::string& what) {
  if (d.scene != scene.name)
    throw CheckpointError(what + " is of scene '" + d.scene + "', not '" + scene.name +
                          "'; restart with the scene the run was started with");
  if (d.modules.size() != modules.size())
    throw CheckpointError(what + " has " + std::to_string(d.modules.size()) + " physics modules, the scene " +
                          std::to_string(modules.size()));
  for (std::size_t i = 0; i < modules.size(); ++i)
    if (d.modules[i].first != modules[i]->name())
      throw CheckpointError(what + ": physics " + std::to_string(i) + " is '" + d.modules[i].first +
                            "' in the checkpoint and '" + std::string(modules[i]->name()) + "' in the scene");
  restore_fields(d.fields, d.particles, ctx.particles);
  for (std::size_t i = 0; i < modules.size(); ++i) {
    StateReader r(d.modules[i].second, what + ": module '" + d.modules[i].first + "'");
    modules[i]->load_state(r);
    r.expect_end();
  }
  StateReader pr(d.probes, what + ": probes");
  probes.load(pr);
  pr.expect_end();
  ctx.time = d.time;
  ctx.step = d.step;
  loop.time_carry = d.time_carry;
  loop.next_frame = d.next_frame;
  loop.checkpoint_every = d.checkpoint_every;
  loop.next_checkpoint = d.next_checkpoint;
  frames.resume(d.frames, d.pvd);
}

}  // namespace

RunOutcome run_scene(const SceneSpec& scene, const PhysicsRegistry& registry, const RunOptions& options) {
  const auto wall0 = Clock::now();
  RunOutcome out;
  RunSummary& sum = out.summary;
  sum.scene = scene.name;
  sum.version = MPSFSI_VERSION;
  sum.threads = omp_get_max_threads();
  sum.warnings = scene_warnings(scene);

  // Everything that can be wrong with the input is found before anything is written.
  ParticleStore store;
  build_sorted_particles(scene, store);
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ctx{scene, store, ns, timers, options.out_dir, 0.0, 0};
  auto modules = make_modules(scene, registry);
  for (auto& m : modules) m->setup(ctx);
  for (const auto& m : modules)
    for (auto& w : m->warnings()) sum.warnings.push_back(std::move(w));
  validate_output_fields(scene, store);
  validate_probe_fields(scene, store);
  for (int k = 0; k < kKindCount; ++k) sum.counts[static_cast<std::size_t>(k)] = store.count(static_cast<Kind>(k));
  ProbeLog probes(scene, options.out_dir);

  const double end = scene.time.end;
  const double every = scene.output.every;
  LoopState loop;
  loop.next_frame = every > 0.0 ? every : end;
  loop.checkpoint_every = std::max(0.0, options.checkpoint_every);
  loop.next_checkpoint = loop.checkpoint_every;

  FrameWriter frames(scene, options.out_dir);
  std::int64_t first_step = 0;
  std::optional<RunLock> lock;  // held to the end of the run
  if (options.restart) {
    take_lock(options.out_dir, lock);
    bool new_end = false;
    // A restart continues the run as it was started: the scene may differ from the
    // run's scene.used.yaml only in time.end (a --set of anything else ran on with
    // other physics, and scene.used.yaml still named the old).
    {
      const fs::path file = options.out_dir / "scene.used.yaml";
      YAML::Node was;
      try {
        was = YAML::LoadFile(file.string());
      } catch (const std::exception& e) {
        throw UsageError("cannot restart: " + file.string() + " cannot be read (" + e.what() +
                         "); it is the scene the run was started with");
      }
      const std::string d = first_scene_difference(was, scene.used, "time.end");
      if (!d.empty())
        throw UsageError("cannot restart: the scene differs from the run's " + file.string() + " at " + d +
                         "; a restart continues the run as it was started, and only time.end may change: start a "
                         "new run (another --out) for the change");
      new_end = !first_scene_difference(was, scene.used, "").empty();
    }
    CheckpointData d;
    fs::path used;
    try {
      d = read_latest_checkpoint(options.out_dir, &used);
      if (d.time >= end * (1.0 - 1e-12)) {
        // Restored, it ran on to the checkpoint and stopped there, with the later frames deleted
        // (or, at the checkpoint's own time, ran nothing, and its checks read no sample).
        std::ostringstream m;
        m << "time.end " << end << " s is " << (d.time > end * (1.0 + 1e-12) ? "before" : "at")
          << " the time of checkpoint '" << used.string() << "', " << d.time
          << " s; a restart only continues a run: give a later time.end, or start a new run (another --out) "
          << "that ends at " << end << " s";
        throw CheckpointError(m.str());
      }
      restore(d, scene, ctx, loop, frames, probes, modules, "checkpoint '" + used.string() + "'");
    } catch (const CheckpointError& e) {
      throw UsageError(std::string("cannot restart: ") + e.what());
    }
    // A new end: scene.used.yaml says what the run now runs to, and with output.every 0
    // (first and last frame only) the last frame is at it, not at the old end.
    if (new_end) write_used_scene(options.out_dir / "scene.used.yaml", scene);
    if (every == 0.0) loop.next_frame = end;
    if (options.checkpoint_every >= 0.0 && options.checkpoint_every != loop.checkpoint_every) {
      // A new interval: the next multiple of it after the restart time.
      loop.checkpoint_every = options.checkpoint_every;
      loop.next_checkpoint = 0.0;
      if (loop.checkpoint_every > 0.0)
        loop.next_checkpoint = next_after(loop.next_checkpoint, loop.checkpoint_every, ctx.time);
    }
    remove_stale_temporaries(options.out_dir, checkpoint_dir(options.out_dir));
    first_step = ctx.step;
    sum.extra.emplace_back("restarted_from", json_string(used.string()));
    sum.extra.emplace_back("restarted_at_step", std::to_string(ctx.step));
    std::error_code ec;
    fs::remove(options.out_dir / "summary.json", ec);  // the killed run's, if any: not finished
  } else {
    prepare_out_dir(options.out_dir, options.overwrite, registry.names(), lock);
    write_used_scene(options.out_dir / "scene.used.yaml", scene);
    auto t = timers.scope("output");
    frames.write(0.0, store);
    probes.sample(0.0, store);
  }

  // A new run whose first checkpoint falls on or after its last step writes none (a
  // restart has the checkpoint it started from). A step lands on it at the earliest
  // (checkpoints are written after steps, only before the end).
  if (!options.restart && loop.checkpoint_every > 0.0 &&
      loop.next_checkpoint > (end - scene.time.dt) * (1.0 + 1e-9))
    sum.warnings.push_back("--checkpoint-every " + json_number(loop.checkpoint_every) +
                           " s: no checkpoint falls before the last step (time.end " + json_number(end) +
                           " s, time.dt " + json_number(scene.time.dt) +
                           " s; checkpoints are written only before the end), so the run cannot be restarted or "
                           "extended; give a shorter interval");
  if (options.warnings && !sum.warnings.empty()) options.warnings(sum.warnings);
  const auto loop0 = Clock::now();
  try {
    while (ctx.time < end * (1.0 - 1e-12)) {
      // Steps are never shortened to land on time.end: the run ends at the first step at or
      // after it (docs/scene-format.md). An MPS step's pressure answers the density error with
      // rho/dt^2, so a short last step multiplied the final pressure by up to 200 (and a Newmark
      // solid refactorised for it); a step's size also no longer depends on the end, so a run
      // extended by a restart takes the steps of the longer run.
      double dt = scene.time.dt;
      for (const auto& m : modules) dt = std::min(dt, m->max_dt(ctx));
      if (!(dt > 0.0) || !std::isfinite(dt)) {
        std::ostringstream m;
        m << "step " << ctx.step << ", t = " << ctx.time << " s: the physics asked for a time step of "
          << dt << " s; likely cause: a non-finite velocity or a stiffness limit (check materials)";
        throw BlowUp(m.str());
      }
      for (auto& m : modules) step_module(*m, ctx, dt);
      // Compensated sum of the steps; a whole number of steps to the end lands exactly on it.
      const double y = dt - loop.time_carry;
      const double t = ctx.time + y;
      loop.time_carry = (t - ctx.time) - y;
      ctx.time = (std::abs(end - t) < 1e-12 * end) ? end : t;
      ++ctx.step;
      check_health(ctx, dt, options.max_courant);
      {
        auto t = timers.scope("output");
        probes.sample(ctx.time, store);
        if (ctx.time >= loop.next_frame * (1.0 - 1e-9)) {
          frames.write(ctx.time, store);
          probes.flush();
          loop.next_frame = next_after(loop.next_frame, every > 0.0 ? every : end, ctx.time);
        }
      }
      if (loop.checkpoint_every > 0.0 && ctx.time >= loop.next_checkpoint * (1.0 - 1e-9) && ctx.time < end) {
        auto t = timers.scope("checkpoint");
        loop.next_checkpoint = next_after(loop.next_checkpoint, loop.checkpoint_every, ctx.time);
        probes.flush();  // the checkpoint holds the probe files' current text
        write_checkpoint(options.out_dir, capture(scene, ctx, loop, frames, probes, modules));
      }
      if (options.progress) options.progress({ctx.time, end, ctx.step, seconds_since(loop0)});
    }
    sum.status = "finished";
  } catch (const BlowUp& e) {
    sum.status = "failed";
    sum.message = e.what();
    for (const auto& m : modules)
      if (const std::string hint = m->blowup_hint(); !hint.empty()) sum.message += "; known to blow up: " + hint;
    out.exit_code = kExitBlowUp;
  }
  {
    auto t = timers.scope("output");
    if (frames.last_time() != ctx.time) frames.write(ctx.time, store);
    probes.sample(ctx.time, store, true);
    probes.flush();
  }
  if (out.exit_code == kExitOk) {
    std::error_code ec;
    fs::remove_all(options.out_dir / ".probes-work", ec);  // ProbeLog's scratch files
  }
  if (out.exit_code == kExitBlowUp) {
    // The state at the failure, for diagnosis (mpsfsi's checkpoint reader or a debugger).
    write_checkpoint_file(blowup_checkpoint_file(options.out_dir),
                          capture(scene, ctx, loop, frames, probes, modules));
    sum.extra.emplace_back("blowup_checkpoint", json_string(blowup_checkpoint_file(options.out_dir).string()));
  }
  // The modules' own outputs, after a blow-up too: fluid_ppe.csv's residuals and Courant
  // numbers are what explain one.
  for (auto& m : modules) m->finish(ctx);
  if (out.exit_code == kExitOk) {
    for (const auto& m : modules) m->checks(ctx, sum.checks);
    auto c = probes.checks();
    sum.checks.insert(sum.checks.end(), c.begin(), c.end());
  }
  for (const auto& m : modules)
    for (auto& e : m->events()) sum.events.push_back(std::move(e));
  sum.steps = ctx.step;
  sum.physical_time = ctx.time;
  sum.phases = timers.entries();
  sum.wall_time = seconds_since(wall0);
  sum.extra.emplace_back("frames", std::to_string(frames.frames()));
  if (first_step > 0) sum.extra.emplace_back("steps_this_session", std::to_string(ctx.step - first_step));
  write_summary_json(options.out_dir / "summary.json", sum);
  return out;
}

}  // namespace mpsfsi
