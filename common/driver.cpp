#include "common/driver.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/cell_grid.hpp"
#include "common/io/atomic_file.hpp"
#include "common/io/probes.hpp"
#include "common/io/pvd_series.hpp"
#include "common/io/used_scene.hpp"
#include "common/io/vtu_writer.hpp"
#include "common/kernel.hpp"

namespace mpsfsi {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Builds the particles and sorts them by cell, so that neighbours are close in
// memory (the cache locality the gather loops rely on).
void build_sorted(const SceneSpec& scene, ParticleStore& store) {
  build_particles(scene, store);
  if (store.size() == 0) return;
  CellGrid grid;
  grid.build(store.position(), 2.1 * scene.spacing);
  store.permute(grid.cell_order());
}

std::vector<std::unique_ptr<Physics>> make_modules(const SceneSpec& scene,
                                                   const PhysicsRegistry& registry) {
  std::vector<std::unique_ptr<Physics>> m;
  for (const auto& s : scene.physics) m.push_back(registry.create(s, scene));
  return m;
}

// Output directory policy: a directory that holds anything is only reused with
// --overwrite, and then only our own outputs are removed first.
void prepare_out_dir(const fs::path& out, bool overwrite) {
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec))
      throw UsageError("--out '" + out.string() + "' exists and is not a directory; choose another --out");
    if (!fs::is_empty(out, ec)) {
      if (!overwrite)
        throw UsageError("output directory '" + out.string() +
                         "' is not empty; pass --overwrite to replace its results or choose another --out");
      for (const auto& e : fs::directory_iterator(out, ec)) {
        const auto name = e.path().filename().string();
        const auto ext = e.path().extension().string();
        if (name == "vtk" || name == "probes" || name == "summary.json" || name == "scene.used.yaml" ||
            ext == ".pvd" || name.starts_with("."))
          fs::remove_all(e.path(), ec);
      }
    }
  }
  ensure_directory(out);
  ensure_directory(out / "vtk");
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
// the domain. Throws BlowUp naming the step, the time, the particle and the
// likely cause.
void check_health(const RunContext& ctx) {
  const auto& s = ctx.particles;
  const auto pos = s.position();
  const bool has_v = s.has_field("velocity");
  const auto vel = has_v ? s.field<Vec2>("velocity") : std::span<const Vec2>{};
  const Vec2 lo = ctx.scene.domain_min, hi = ctx.scene.domain_max;
  const auto n = static_cast<std::ptrdiff_t>(s.size());
  std::ptrdiff_t bad_nan = n, bad_out = n;
#pragma omp parallel for schedule(static) reduction(min : bad_nan, bad_out)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (!is_finite(pos[i]) || (has_v && !is_finite(vel[i]))) bad_nan = std::min(bad_nan, i);
    else if (pos[i].x < lo.x || pos[i].x > hi.x || pos[i].y < lo.y || pos[i].y > hi.y)
      bad_out = std::min(bad_out, i);
  }
  if (bad_nan == n && bad_out == n) return;
  std::ostringstream m;
  m << "step " << ctx.step << ", t = " << ctx.time << " s: ";
  if (bad_nan < n) {
    const auto i = static_cast<std::size_t>(bad_nan);
    m << describe_particle(ctx.scene, s, i) << " has a non-finite position or velocity; likely cause: "
      << "the time step is too large for the stiffness or the velocity (reduce time.dt), or the "
         "solver diverged";
  } else {
    const auto i = static_cast<std::size_t>(bad_out);
    m << describe_particle(ctx.scene, s, i) << " left the domain at (" << pos[i].x << ", " << pos[i].y
      << "), domain [" << lo.x << ", " << hi.x << "] x [" << lo.y << ", " << hi.y
      << "]; likely cause: a time step too large for the velocity (Courant number), a wall too thin "
         "(more layers), or a domain too small for the motion (enlarge domain)";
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

}  // namespace

SceneReport inspect_scene(const SceneSpec& scene, const PhysicsRegistry& registry) {
  ParticleStore store;
  build_sorted(scene, store);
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
  for (int k = 0; k < kKindCount; ++k) r.counts[static_cast<std::size_t>(k)] = store.count(static_cast<Kind>(k));
  r.total = store.size();
  return r;
}

RunOutcome run_scene(const SceneSpec& scene, const PhysicsRegistry& registry, const RunOptions& options) {
  const auto wall0 = Clock::now();
  RunOutcome out;
  RunSummary& sum = out.summary;
  sum.scene = scene.name;
  sum.version = MPSFSI_VERSION;
  sum.threads = omp_get_max_threads();

  // Everything that can be wrong with the input is found before anything is written.
  ParticleStore store;
  build_sorted(scene, store);
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ctx{scene, store, ns, timers, options.out_dir, 0.0, 0};
  auto modules = make_modules(scene, registry);
  for (auto& m : modules) m->setup(ctx);
  validate_output_fields(scene, store);
  for (int k = 0; k < kKindCount; ++k) sum.counts[static_cast<std::size_t>(k)] = store.count(static_cast<Kind>(k));
  ProbeSet probes(scene, options.out_dir);

  prepare_out_dir(options.out_dir, options.overwrite);
  write_used_scene(options.out_dir / "scene.used.yaml", scene);
  FrameWriter frames(scene, options.out_dir);
  {
    auto t = timers.scope("output");
    frames.write(0.0, store);
    probes.sample(0.0, store);
  }

  const double end = scene.time.end;
  const double every = scene.output.every;
  double next_frame = every > 0.0 ? every : end;
  const auto loop0 = Clock::now();
  double time_carry = 0.0;  // Kahan compensation: t = sum of dt without drift
  try {
    while (ctx.time < end * (1.0 - 1e-12)) {
      double dt = std::min(scene.time.dt, end - ctx.time);
      for (const auto& m : modules) dt = std::min(dt, m->max_dt(ctx));
      if (!(dt > 0.0) || !std::isfinite(dt)) {
        std::ostringstream m;
        m << "step " << ctx.step << ", t = " << ctx.time << " s: the physics asked for a time step of "
          << dt << " s; likely cause: a non-finite velocity or a stiffness limit (check materials)";
        throw BlowUp(m.str());
      }
      for (auto& m : modules) m->step(ctx, dt);
      // Compensated sum of the steps; land exactly on the end time.
      const double y = dt - time_carry;
      const double t = ctx.time + y;
      time_carry = (t - ctx.time) - y;
      ctx.time = (end - t < 1e-12 * end) ? end : t;
      ++ctx.step;
      check_health(ctx);
      {
        auto t = timers.scope("output");
        probes.sample(ctx.time, store);
        if (ctx.time >= next_frame * (1.0 - 1e-9)) {
          frames.write(ctx.time, store);
          probes.flush();
          while (next_frame <= ctx.time * (1.0 + 1e-9)) next_frame += every > 0.0 ? every : end;
        }
      }
      if (options.progress) options.progress({ctx.time, end, ctx.step, seconds_since(loop0)});
    }
    sum.status = "finished";
  } catch (const BlowUp& e) {
    sum.status = "failed";
    sum.message = e.what();
    out.exit_code = kExitBlowUp;
  }
  {
    auto t = timers.scope("output");
    if (frames.last_time() != ctx.time) frames.write(ctx.time, store);
    probes.sample(ctx.time, store, true);
    probes.flush();
  }
  if (out.exit_code == kExitOk) {
    for (auto& m : modules) m->finish(ctx);
    for (const auto& m : modules) m->checks(ctx, sum.checks);
    auto c = evaluate_checks(scene, probes);
    sum.checks.insert(sum.checks.end(), c.begin(), c.end());
  }
  sum.steps = ctx.step;
  sum.physical_time = ctx.time;
  sum.phases = timers.entries();
  sum.wall_time = seconds_since(wall0);
  sum.extra.emplace_back("frames", std::to_string(frames.frames()));
  write_summary_json(options.out_dir / "summary.json", sum);
  return out;
}

}  // namespace mpsfsi
