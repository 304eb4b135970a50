#include "app/cli.hpp"

#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <new>
#include <iostream>
#include <string>
#include <vector>
#include <filesystem>

#include "app/progress.hpp"
#include "app/registry.hpp"
#include "common/driver.hpp"
#include "common/io/atomic_file.hpp"
#include "common/scene/scene_spec.hpp"

namespace mpsfsi {

namespace {

namespace fs = std::filesystem;

// A finite number >= 0 (CLI11's own range check printed its bound, 1.8e308, in full
// and let "nan" through).
const CLI::Validator kNonNegative(
    [](std::string& v) -> std::string {
      double x = 0.0;
      try {
        std::size_t used = 0;
        x = std::stod(v, &used);
        if (used != v.size()) return "'" + v + "' is not a number";
      } catch (const std::exception&) {
        return "'" + v + "' is not a number";
      }
      if (!std::isfinite(x) || x < 0.0) return "'" + v + "' must be a finite number >= 0";
      return "";
    },
    "NUMBER >= 0");

constexpr const char* kFooter = R"(Examples:
  mpsfsi check cases/default/scene.yaml
  mpsfsi run cases/default/scene.yaml --out runs/demo
  mpsfsi run cases/dam_break/scene.yaml --out runs/dam --set spacing=0.005 --threads 2
  mpsfsi run cases/dam_break/scene.yaml --out runs/dam --checkpoint-every 0.1
  mpsfsi run --restart runs/dam          (continue from runs/dam/checkpoint/)

Exit codes: 0 finished, 1 output or internal error, 2 bad scene or arguments
(nothing is run), 3 the run blew up (last frame, summary.json and
checkpoint/blowup.ckpt written).
Scene format: docs/scene-format.md. Outputs: docs/outputs.md.)";

struct Args {
  std::string scene;
  std::string out;
  std::vector<std::string> sets;
  int threads = 0;
  bool overwrite = false;
  bool quiet = false;
  std::string restart;            // run directory to continue
  double checkpoint_every = -1.0; // s of physical time; <0: not given
  double max_courant = 1.0;
};

void print_report(const SceneSpec& scene, const SceneReport& r) {
  std::printf("scene      %s (%s)\n", scene.name.c_str(), scene.file.c_str());
  if (!scene.description.empty()) std::printf("           %s\n", scene.description.c_str());
  std::printf("spacing    %g m\n", scene.spacing);
  std::printf("time       end %g s, dt %g s (%.0f steps at most dt)\n", scene.time.end, scene.time.dt,
              std::ceil(scene.time.end / scene.time.dt));
  std::printf("particles  %zu total:", r.total);
  for (int k = 0; k < kKindCount; ++k)
    std::printf(" %s %zu", std::string(kind_name(static_cast<Kind>(k))).c_str(), r.counts[static_cast<std::size_t>(k)]);
  std::printf("\n");
  if (r.physics.empty()) {
    std::printf("physics    none: the particles stay at rest\n");
  } else {
    std::string p;
    for (const auto& m : r.physics) p += (p.empty() ? "" : " -> ") + m;
    std::printf("physics    %s\n", p.c_str());
  }
  for (const auto& x : r.radii)
    std::printf("radius     %s.%s = %g m (%.3g l0): n0 = %.6g, lambda0 = %.6g m^2, %d neighbours\n",
                x.module.c_str(), x.name.c_str(), x.re, x.re / scene.spacing, x.n0, x.lambda0, x.neighbours);
  // The scene's own checks list, then each physics section's checks (what summary.json will judge).
  std::string checks = std::to_string(scene.checks.size()) + " in the scene's checks list";
  for (const auto& sec : scene.physics) {
    const YAML::Node c = sec.config.IsMap() ? sec.config["checks"] : YAML::Node();
    if (!c || !c.IsMap() || c.size() == 0) continue;
    std::string names;
    for (const auto& kv : c) names += (names.empty() ? "" : ", ") + kv.first.as<std::string>();
    checks += "; " + sec.name + ": " + names;
  }
  std::printf("probes     %zu\nchecks     %s\n", scene.probes.size(), checks.c_str());
  for (const auto& w : r.warnings) std::printf("warning    %s\n", w.c_str());
}

int do_check(const Args& a) {
  const SceneSpec scene = load_scene(a.scene, a.sets);
  const auto registry = make_registry();
  const SceneReport r = inspect_scene(scene, registry);
  print_report(scene, r);
  std::printf("ok: %s is valid\n", a.scene.c_str());
  return kExitOk;
}

int do_run(Args a) {
  if (!a.restart.empty()) {
    // The same directory however written ("d1/", "./d1", a link to it).
    const auto same = [](const std::string& x, const std::string& y) {
      std::error_code ec;
      const bool eq = fs::equivalent(x, y, ec);
      return ec ? fs::path(x).lexically_normal() == fs::path(y).lexically_normal() : eq;
    };
    if (!a.out.empty() && !same(a.out, a.restart))
      throw UsageError("--restart continues the run in its own directory '" + a.restart +
                       "'; drop --out or give the same directory");
    if (a.overwrite) throw UsageError("--restart continues a run and --overwrite starts one; use only one");
    a.out = a.restart;
    std::error_code ec;
    if (!fs::is_directory(a.restart, ec))
      throw UsageError("--restart '" + a.restart + "' is not a run directory; give the --out of an earlier run");
    // Without a scene, the run's own copy (every default and --set filled in).
    if (a.scene.empty()) a.scene = (fs::path(a.restart) / "scene.used.yaml").string();
  } else {
    if (a.scene.empty()) throw UsageError("run needs a scene file (or --restart DIR to continue a run)");
    if (a.out.empty()) throw UsageError("run needs --out DIR (where the results go)");
  }
  const SceneSpec scene = load_scene(a.scene, a.sets);
  const auto registry = make_registry();
  RunOptions o;
  // Before the first step, so that they are seen while it runs (summary.json lists them too).
  o.warnings = [](const std::vector<std::string>& ws) {
    for (const auto& w : ws) std::fprintf(stderr, "mpsfsi: warning: %s\n", w.c_str());
  };
  o.out_dir = a.out;
  o.overwrite = a.overwrite;
  o.restart = !a.restart.empty();
  o.checkpoint_every = a.checkpoint_every;
  o.max_courant = a.max_courant;
  ProgressReporter progress(stderr, isatty(fileno(stderr)) != 0);
  if (!a.quiet) o.progress = [&](const ProgressInfo& p) { progress.update(p); };
  const RunOutcome r = run_scene(scene, registry, o);
  progress.done();
  const auto& s = r.summary;
  std::size_t passed = 0;
  for (const auto& c : s.checks) passed += c.pass;
  if (r.exit_code == kExitBlowUp) {
    std::fprintf(stderr, "mpsfsi: run stopped: %s\n", s.message.c_str());
    std::fprintf(stderr,
                 "mpsfsi: last frame, summary.json and the failed state (checkpoint/blowup.ckpt) written to %s\n",
                 a.out.c_str());
    return r.exit_code;
  }
  std::printf("%s: %s, %lld steps to t = %g s in %.3g s wall (%d threads)\n", scene.name.c_str(),
              s.status.c_str(), static_cast<long long>(s.steps), s.physical_time, s.wall_time, s.threads);
  for (const auto& e : s.events) std::printf("  event %s\n", e.c_str());
  int width = 28;  // the names line up in one column
  for (const auto& c : s.checks) width = std::max(width, static_cast<int>(c.name.size()));
  for (const auto& c : s.checks) {
    if (std::isnan(c.measured)) {  // not evaluated: the reason is its note
      std::printf("  check %-*s FAIL  not evaluated: %s\n", width, c.name.c_str(), c.note.c_str());
      continue;
    }
    std::printf("  check %-*s %s  measured %.6g  reference %.6g  error %.3g (tolerance %.3g)\n", width,
                c.name.c_str(), c.pass ? "pass" : "FAIL", c.measured, c.reference, c.error, c.tolerance);
  }
  if (!s.checks.empty()) std::printf("checks: %zu of %zu pass\n", passed, s.checks.size());
  std::printf("outputs in %s (open %s.pvd in ParaView)\n", a.out.c_str(), scene.name.c_str());
  return r.exit_code;
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"mpsfsi: fluid-structure interaction with particles (semi-implicit MPS fluid, "
               "spring-interpretation elastic and visco-plastic solids)",
               "mpsfsi"};
  app.set_version_flag("--version", std::string("mpsfsi ") + MPSFSI_VERSION);
  app.require_subcommand(1, 1);
  app.footer(kFooter);
  Args a;

  auto* run = app.add_subcommand("run", "Run a scene and write VTK frames, probes and summary.json");
  run->add_option("scene", a.scene, "Scene file (YAML); with --restart, default DIR/scene.used.yaml");
  run->add_option("--out,-o", a.out, "Output directory (created; must be empty unless --overwrite)");
  run->add_option("--set", a.sets, "Override a scene key, e.g. --set spacing=0.005 (repeatable)");
  run->add_option("--threads,-j", a.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  run->add_flag("--overwrite", a.overwrite, "Replace the results of an earlier run in --out");
  run->add_flag("--quiet,-q", a.quiet, "No progress output");
  run->add_option("--checkpoint-every", a.checkpoint_every,
                  "Write a checkpoint every SECONDS of physical (simulated) time into OUT/checkpoint/ "
                  "(0: none; with --restart the default is the interval of the interrupted run)")
      ->check(kNonNegative);
  run->add_option("--restart", a.restart,
                  "Continue the run in DIR from its latest checkpoint (bitwise identical to an "
                  "uninterrupted run of the same scene)");
  run->add_option("--max-courant", a.max_courant,
                  "Stop the run (exit 3) when a particle moves more than this many spacings in one step "
                  "(0: no limit)")
      ->check(kNonNegative);

  auto* check = app.add_subcommand("check", "Validate a scene and print what it would build");
  check->add_option("scene", a.scene, "Scene file (YAML)")->required();
  check->add_option("--set", a.sets, "Override a scene key (as for run)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "mpsfsi: %s\nRun 'mpsfsi --help' (or 'mpsfsi run --help') for usage.\n", e.what());
    return kExitBadInput;
  }
  if (a.threads > 0) omp_set_num_threads(a.threads);

  try {
    return run->parsed() ? do_run(a) : do_check(a);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "mpsfsi: %s\n", e.what());
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "mpsfsi: %s\n", e.what());
    return kExitBadInput;
  } catch (const IoError& e) {
    std::fprintf(stderr, "mpsfsi: %s\n", e.what());
    return kExitError;
  } catch (const std::bad_alloc&) {
    // A scene too large for the machine (the solid's factor grows faster than its particles:
    // docs/solid-speed.md): not a bug of mpsfsi.
    std::fprintf(stderr,
                 "mpsfsi: out of memory: the scene needs more memory than this machine gives the run; fewer "
                 "particles (a larger spacing, smaller regions) or a machine with more memory\n");
    return kExitError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mpsfsi: internal error: %s\nPlease report it with the scene file.\n", e.what());
    return kExitError;
  }
}

}  // namespace mpsfsi
