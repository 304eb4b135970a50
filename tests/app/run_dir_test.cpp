// The run directory (common/run_dir.hpp): what --overwrite removes and keeps, the run's
// lock, schedules with tiny intervals, and restarts of a run with output.every 0 or a
// --checkpoint-every longer than the run (the CLI and output bug hunt, session 23).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "common/driver.hpp"
#include "common/io/run_lock.hpp"
#include "common/run_dir.hpp"
#include "tests/app/reliability_test_physics.hpp"

namespace fs = std::filesystem;
using namespace mpsfsi;
using namespace mpsfsi::testing;

namespace {

fs::path fresh_dir(const std::string& name) { return fresh_scratch_dir("mpsfsi_run_dir_" + name); }

void touch(const fs::path& f, const std::string& text = "x") {
  fs::create_directories(f.parent_path());
  std::ofstream(f) << text;
}

RunOutcome run(const SceneSpec& scene, const fs::path& out, bool overwrite = false, double checkpoint_every = 0.0,
               bool restart = false) {
  RunOptions o;
  o.out_dir = out;
  o.overwrite = overwrite;
  o.checkpoint_every = checkpoint_every;
  o.restart = restart;
  return run_scene(scene, test_registry(), o);
}

const char* kWobble = "  - wobble: {}\n";

// --overwrite removed every hidden file and folder (.git, .env) and kept an earlier run's
// module outputs (fluid_ppe.csv) beside the new run's summary.
TEST(RunDir, OverwriteRemovesOnlyOurOutputs) {
  const fs::path d = fresh_dir("overwrite");
  touch(d / ".git" / "HEAD");
  touch(d / ".env");
  touch(d / "notes.txt");
  touch(d / "fluid_ppe.csv");         // a module's output (MODULE_*), of a module the scene does not run
  touch(d / "wobble_log.csv");        // and of one it does
  touch(d / ".probes-work" / "0");    // our scratch
  touch(d / ".summary.json.tmp-12");  // a killed run's temporary
  touch(d / "old.pvd");
  const SceneSpec scene = parse_scene(test_scene(kWobble, 0.01), "wob.yaml");
  EXPECT_THROW(run(scene, d), UsageError);  // not empty, no --overwrite
  ASSERT_EQ(run(scene, d, true).exit_code, kExitOk);
  for (const char* kept : {".git/HEAD", ".env", "notes.txt"}) EXPECT_TRUE(fs::exists(d / kept)) << kept;
  // (fluid_ppe.csv is "fluid_*", a module test_registry() does not have; wobble_* is.)
  EXPECT_TRUE(fs::exists(d / "fluid_ppe.csv"));
  for (const char* gone : {"wobble_log.csv", ".probes-work", ".summary.json.tmp-12", "old.pvd"})
    EXPECT_FALSE(fs::exists(d / gone)) << gone;
  EXPECT_TRUE(fs::exists(d / "wob.pvd"));
  fs::remove_all(d);
}

// Two runs into one directory each finished with exit 0 and left a summary that
// contradicted scene.used.yaml: the second is refused while the first holds the lock.
TEST(RunDir, ARunningRunHoldsItsDirectory) {
  const fs::path d = fresh_dir("lock");
  fs::create_directories(d);
  const SceneSpec scene = parse_scene(test_scene(kWobble, 0.01), "wob.yaml");
  {
    std::optional<RunLock> other;
    take_lock(d, other);  // as a run in another process would
    try {
      run(scene, d, true);
      ADD_FAILURE() << "a second run into a held directory was accepted";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("another mpsfsi run is writing to '" + d.string() + "'"),
                std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(fs::exists(d / "wob.pvd"));  // nothing written
  }
  // Released, the directory (holding only the lock file) counts as empty.
  EXPECT_EQ(run(scene, d).exit_code, kExitOk);
  fs::remove_all(d);
}

// The schedules' next time: one interval on for usual intervals, and a jump (not 1e17
// additions a step) for an interval far below the step.
TEST(RunDir, NextAfterJumpsOverTinyIntervals) {
  EXPECT_EQ(next_after(0.02, 0.02, 0.02), 0.04);
  EXPECT_EQ(next_after(0.02, 0.02, 0.019), 0.02);  // not yet due: unchanged
  const double t = 0.25;
  const double n = next_after(1e-20, 1e-20, t);  // below t's rounding: just past t
  EXPECT_GT(n, t);
  EXPECT_LT(n, t * (1.0 + 1e-8));
  const double m = next_after(0.0, 1e-7, t);  // 2.5e6 intervals: the next multiple
  EXPECT_GT(m, t * (1.0 + 1e-9));
  EXPECT_LE(m, t * (1.0 + 1e-9) + 1e-7 * (1.0 + 1e-9));
}

// output.every and --checkpoint-every far below the step spun for ever at 100 % CPU.
TEST(RunDir, TinyOutputIntervalsFinish) {
  const fs::path d = fresh_dir("tiny");
  std::string text = test_scene(kWobble, 0.004, 0.001, 1e-20);
  text.replace(text.find("every: 0.013"), 12, "every: 1e-20");  // the probe's too (the run's ProbeLog)
  const RunOutcome r = run(parse_scene(text, "wob.yaml"), d, false, 1e-20);
  ASSERT_EQ(r.exit_code, kExitOk) << r.summary.message;
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(d / "vtk")) frames += e.path().extension() == ".vtu";
  EXPECT_EQ(frames, 5u);  // t = 0 and every step
  std::ifstream heat(d / "probes" / "heat.csv");
  std::size_t lines = 0;
  for (std::string l; std::getline(heat, l);) ++lines;
  EXPECT_EQ(lines, 1u + 5u);  // the header and a row at t = 0 and every step
  fs::remove_all(d);
}

// With output.every 0 (first and last frame only) the checkpoint kept the old end as the
// next frame: the extended run had a frame there that the uninterrupted one has not.
TEST(RunDir, RestartWithOutputEveryZeroIsTheUninterruptedRun) {
  const fs::path whole = fresh_dir("every0_whole"), cut = fresh_dir("every0_cut");
  ASSERT_EQ(run(parse_scene(test_scene(kWobble, 0.2, 0.001, 0.0), "wob.yaml"), whole).exit_code, kExitOk);
  ASSERT_EQ(run(parse_scene(test_scene(kWobble, 0.1, 0.001, 0.0), "wob.yaml"), cut, false, 0.03).exit_code, kExitOk);
  ASSERT_EQ(run(parse_scene(test_scene(kWobble, 0.2, 0.001, 0.0), "wob.yaml"), cut, false, -1.0, true).exit_code,
            kExitOk);
  const auto a = result_files(whole), b = result_files(cut);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.size(), 2u + 1u + 2u);  // frames at 0 and 0.2, the pvd, two probes
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].first, b[i].first);
    EXPECT_TRUE(a[i].second == b[i].second) << a[i].first << " differs";  // bitwise
  }
  fs::remove_all(whole);
  fs::remove_all(cut);
}

// A --checkpoint-every not shorter than the run writes no checkpoint: said before the
// run, not only when a restart finds none.
TEST(RunDir, ACheckpointIntervalLongerThanTheRunIsWarnedAbout) {
  const fs::path d = fresh_dir("long_interval");
  const RunOutcome r = run(parse_scene(test_scene(kWobble, 0.01), "wob.yaml"), d, false, 0.01);
  ASSERT_EQ(r.exit_code, kExitOk);
  ASSERT_FALSE(r.summary.warnings.empty());
  EXPECT_NE(r.summary.warnings.back().find("--checkpoint-every 0.01 s: no checkpoint falls before the last step "
                                           "(time.end 0.01 s, time.dt 0.001 s"),
            std::string::npos)
      << r.summary.warnings.back();
  EXPECT_FALSE(fs::exists(d / "checkpoint" / "state.ckpt"));  // so, none
  const auto warned = [&](double every) {
    const fs::path o = fresh_dir("interval");
    const RunOutcome x = run(parse_scene(test_scene(kWobble, 0.01), "wob.yaml"), o, false, every);
    bool w = false;
    for (const auto& s : x.summary.warnings) w = w || s.find("--checkpoint-every") != std::string::npos;
    EXPECT_EQ(w, !fs::exists(o / "checkpoint" / "state.ckpt")) << every;  // warned exactly when none is written
    fs::remove_all(o);
    return w;
  };
  EXPECT_TRUE(warned(0.0095));  // its first step at or after 0.0095 is the end
  EXPECT_FALSE(warned(0.009));  // written after the step to 0.009
  EXPECT_FALSE(warned(0.005));
  // A restart has the checkpoint it started from: no warning, whatever the interval.
  const fs::path c = fresh_dir("restart_interval");
  ASSERT_EQ(run(parse_scene(test_scene(kWobble, 0.1), "wob.yaml"), c, false, 0.04).exit_code, kExitOk);
  const RunOutcome again = run(parse_scene(test_scene(kWobble, 0.1), "wob.yaml"), c, false, -1.0, true);
  for (const auto& w : again.summary.warnings) EXPECT_EQ(w.find("--checkpoint-every"), std::string::npos) << w;
  fs::remove_all(c);
  fs::remove_all(d);
}

}  // namespace
