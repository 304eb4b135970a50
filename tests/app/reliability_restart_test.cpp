// Checkpoint and restart (issue 5, item 3) and determinism (item 4): a run
// interrupted after a checkpoint and restarted gives the same bytes in every
// result file as an uninterrupted run; so do runs on 1 and 2 threads; a run
// killed with SIGKILL at arbitrary moments leaves a checkpoint that restarts.
#include <gtest/gtest.h>
#include <omp.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <fstream>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

#include "common/checkpoint/checkpoint.hpp"
#include "common/driver.hpp"
#include "tests/app/reliability_test_physics.hpp"

namespace fs = std::filesystem;
using namespace mpsfsi;
using namespace mpsfsi::testing;

namespace {

struct Interrupt : std::runtime_error {
  using std::runtime_error::runtime_error;
};

fs::path fresh_dir(const std::string& name) { return fresh_scratch_dir("mpsfsi_restart_" + name); }

RunOutcome run(const SceneSpec& scene, const fs::path& out, double checkpoint_every = 0.0, bool restart = false,
               std::int64_t stop_after_step = -1) {
  RunOptions o;
  o.out_dir = out;
  o.checkpoint_every = checkpoint_every;
  o.restart = restart;
  if (stop_after_step >= 0)
    o.progress = [stop_after_step](const ProgressInfo& p) {
      if (p.step == stop_after_step) throw Interrupt("interrupted");
    };
  return run_scene(scene, test_registry(), o);
}

void expect_same_results(const fs::path& a, const fs::path& b) {
  const auto ra = result_files(a), rb = result_files(b);
  ASSERT_EQ(ra.size(), rb.size());
  // 11 frames (t = 0, 0.02, ..., 0.2), the .pvd, two probe CSVs.
  EXPECT_EQ(ra.size(), 11u + 1u + 2u);
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].first, rb[i].first);
    // Bitwise: the same bytes (no tolerance: a restart must not change a bit).
    EXPECT_TRUE(ra[i].second == rb[i].second) << ra[i].first << " differs";
  }
}

const char* kWobble = "  - wobble: {}\n";

TEST(Restart, InterruptedAndRestartedRunIsBitwiseIdentical) {
  const SceneSpec scene = parse_scene(test_scene(kWobble), "wob.yaml");
  const fs::path ref = fresh_dir("ref"), cut = fresh_dir("cut");
  ASSERT_EQ(run(scene, ref).exit_code, kExitOk);
  // Checkpoints every 0.03 s (30 steps; not a multiple of the frame or probe
  // intervals); interrupted after step 107: the latest checkpoint is at step 90.
  EXPECT_THROW(run(scene, cut, 0.03, false, 107), Interrupt);
  const CheckpointData d = read_latest_checkpoint(cut);
  EXPECT_EQ(d.step, 90);
  EXPECT_EQ(read_checkpoint_file(previous_checkpoint_file(cut)).step, 60);
  const RunOutcome r = run(scene, cut, -1.0, true);
  ASSERT_EQ(r.exit_code, kExitOk) << r.summary.message;
  EXPECT_EQ(r.summary.steps, 200);
  expect_same_results(ref, cut);
  fs::remove_all(ref);
  fs::remove_all(cut);
}

// The test above can fail: a module that does not save its state gives a
// different continuation (its phase restarts from 0).
TEST(Restart, ModuleStateThatIsNotSavedChangesTheResults) {
  const SceneSpec scene = parse_scene(test_scene("  - wobble: {save: false}\n"), "wob.yaml");
  const fs::path ref = fresh_dir("nosave_ref"), cut = fresh_dir("nosave_cut");
  ASSERT_EQ(run(scene, ref).exit_code, kExitOk);
  EXPECT_THROW(run(scene, cut, 0.03, false, 107), Interrupt);
  ASSERT_EQ(run(scene, cut, -1.0, true).exit_code, kExitOk);
  const std::string last = "vtk/wob_000010.vtu";  // t = 0.2 s
  EXPECT_FALSE(slurp_bytes(ref / last) == slurp_bytes(cut / last))
      << "the last frame should differ without the module state";
  fs::remove_all(ref);
  fs::remove_all(cut);
}

TEST(Restart, RefusesMissingOrCorruptCheckpoints) {
  const SceneSpec scene = parse_scene(test_scene(kWobble), "wob.yaml");
  const fs::path cut = fresh_dir("corrupt");
  // Without checkpoints: a clear usage error.
  EXPECT_THROW(run(scene, cut, 0.0, false, 50), Interrupt);
  try {
    run(scene, cut, -1.0, true);
    ADD_FAILURE() << "restart without a checkpoint was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("no usable checkpoint"), std::string::npos) << e.what();
  }
  // A flipped byte in the latest: the checksum catches it and the previous one is used.
  fs::remove_all(cut);
  EXPECT_THROW(run(scene, cut, 0.03, false, 107), Interrupt);
  {
    std::string bytes = slurp_bytes(latest_checkpoint_file(cut));
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x01);
    std::ofstream(latest_checkpoint_file(cut), std::ios::binary) << bytes;
  }
  EXPECT_THROW(read_checkpoint_file(latest_checkpoint_file(cut)), CheckpointError);
  fs::path used;
  EXPECT_EQ(read_latest_checkpoint(cut, &used).step, 60);
  EXPECT_EQ(used, previous_checkpoint_file(cut));
  // Truncated: refused with a message saying so.
  {
    const std::string bytes = slurp_bytes(previous_checkpoint_file(cut));
    std::ofstream(previous_checkpoint_file(cut), std::ios::binary) << bytes.substr(0, bytes.size() - 10);
  }
  try {
    read_checkpoint_file(previous_checkpoint_file(cut));
    ADD_FAILURE() << "a truncated checkpoint was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  // A scene with other particles does not fit the checkpoint.
  fs::remove_all(cut);
  EXPECT_THROW(run(scene, cut, 0.03, false, 40), Interrupt);
  std::string other = test_scene(kWobble);
  other.replace(other.find("max: [0.11, 0.07]"), 17, "max: [0.11, 0.09]");
  try {
    run(parse_scene(other, "wob.yaml"), cut, -1.0, true);
    ADD_FAILURE() << "a checkpoint of another scene was accepted";
  } catch (const UsageError& e) {
    // Found by comparing the scene with the run's scene.used.yaml, before the
    // checkpoint's particle count is (the test below).
    EXPECT_NE(std::string(e.what()).find("at regions.0.max.1: 0.07 -> 0.09"), std::string::npos) << e.what();
  }
  fs::remove_all(cut);
}

// A restart continues the run as it was started: only time.end may change (session
// 22: a --set of the physics ran on with it while scene.used.yaml named the old).
TEST(Restart, OnlyTimeEndMayChange) {
  const SceneSpec scene = parse_scene(test_scene(kWobble, 0.1), "wob.yaml");
  const fs::path cut = fresh_dir("changed");
  ASSERT_EQ(run(scene, cut, 0.03).exit_code, kExitOk);
  const SceneSpec other_dt = parse_scene(test_scene(kWobble, 0.1, 0.0005), "wob.yaml");
  try {
    run(other_dt, cut, -1.0, true);
    ADD_FAILURE() << "a restart with another dt was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.used.yaml at time.dt: 0.001 -> 0.0005; a restart continues the run "
                                         "as it was started, and only time.end may change"),
              std::string::npos)
        << e.what();
  }
  // A number written another way is the same scene
  std::string same_text = test_scene(kWobble, 0.1);
  same_text.replace(same_text.find("dt: 0.001"), 9, "dt: 1.0e-3");
  EXPECT_EQ(run(parse_scene(same_text, "wob.yaml"), cut, -1.0, true).exit_code, kExitOk);
  // A later end runs on, and scene.used.yaml says so.
  const RunOutcome r = run(parse_scene(test_scene(kWobble, 0.2), "wob.yaml"), cut, -1.0, true);
  ASSERT_EQ(r.exit_code, kExitOk) << r.summary.message;
  EXPECT_EQ(r.summary.steps, 200);
  EXPECT_NE(slurp_bytes(cut / "scene.used.yaml").find("end: 0.2"), std::string::npos);
  fs::remove_all(cut);
}

// A restart with a time.end before its checkpoint's time is refused, and the run's files
// are left as they were (it ran on to the checkpoint's time, reported success, and
// deleted the frames after it).
TEST(Restart, AnEndBeforeTheCheckpointIsRefused) {
  const fs::path cut = fresh_dir("earlier_end");
  ASSERT_EQ(run(parse_scene(test_scene(kWobble, 0.1), "wob.yaml"), cut, 0.03).exit_code, kExitOk);
  const auto before = result_files(cut);
  const std::string used = slurp_bytes(cut / "scene.used.yaml");
  try {
    run(parse_scene(test_scene(kWobble, 0.05), "wob.yaml"), cut, -1.0, true);  // the last checkpoint: t = 0.09
    ADD_FAILURE() << "a restart to an end before its checkpoint was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot restart: time.end 0.05 s is before the time of checkpoint"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(", 0.09 s; a restart only continues a run"), std::string::npos) << e.what();
  }
  // At the checkpoint's own time there is nothing to run (its scene checks read no sample)
  try {
    run(parse_scene(test_scene(kWobble, 0.09), "wob.yaml"), cut, -1.0, true);
    ADD_FAILURE() << "a restart to its checkpoint's time was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot restart: time.end 0.09 s is at the time of checkpoint"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(slurp_bytes(cut / "scene.used.yaml"), used);  // still end: 0.1
  EXPECT_TRUE(result_files(cut) == before);
  fs::remove_all(cut);
}

// Steps are never shortened to land on time.end (an MPS step's pressure scales with
// 1/dt^2: a short last step gave a final pressure 10-200 times too large): a time.end
// that is not a whole number of steps ends at the first step after it.
TEST(TimeEnd, StepsAreNotShortenedToLandOnIt) {
  const fs::path out = fresh_dir("end_between_steps");
  const RunOutcome r = run(parse_scene(test_scene(kWobble, 0.0105), "wob.yaml"), out);
  ASSERT_EQ(r.exit_code, kExitOk) << r.summary.message;
  EXPECT_EQ(r.summary.steps, 11);
  EXPECT_NEAR(r.summary.physical_time, 0.011, 1e-15);  // 11 steps of 0.001 s (compensated sum), not 0.0105
  // and a whole number of steps lands exactly on the end
  const RunOutcome w = run(parse_scene(test_scene(kWobble, 0.01), "wob.yaml"), fresh_dir("end_on_a_step"));
  EXPECT_EQ(w.summary.steps, 10);
  EXPECT_EQ(w.summary.physical_time, 0.01);
  fs::remove_all(out);
  fs::remove_all(fresh_dir("end_on_a_step"));
}

TEST(Determinism, SameBytesOnOneAndTwoThreadsAndAcrossRuns) {
  const SceneSpec scene = parse_scene(test_scene(kWobble), "wob.yaml");
  const int threads = omp_get_max_threads();
  const fs::path a = fresh_dir("t1"), b = fresh_dir("t2"), c = fresh_dir("t2again");
  omp_set_num_threads(1);
  ASSERT_EQ(run(scene, a).exit_code, kExitOk);
  omp_set_num_threads(2);
  ASSERT_EQ(run(scene, b).exit_code, kExitOk);
  ASSERT_EQ(run(scene, c).exit_code, kExitOk);
  omp_set_num_threads(threads);
  expect_same_results(a, b);
  expect_same_results(b, c);
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

// --- SIGKILL: this test binary re-runs itself as the child. ---------------

// The child: run (or restart) the slow scene into $MPSFSI_KILL_OUT. Disabled,
// so it runs only when the parent asks for it explicitly.
TEST(ReliabilityKill, DISABLED_Child) {
  const char* out = std::getenv("MPSFSI_KILL_OUT");
  if (!out) GTEST_SKIP() << "only run as the child of ReliabilityKill.SigkillLeavesARestartableCheckpoint";
  const bool restart = std::getenv("MPSFSI_KILL_RESTART") != nullptr;
  const SceneSpec scene = parse_scene(test_scene("  - wobble: {sleep_ms: 1}\n"), "wob.yaml");
  run(scene, out, 0.002, restart);
}

pid_t spawn_child(const fs::path& out, bool restart) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("MPSFSI_KILL_OUT", out.c_str(), 1);
    if (restart) setenv("MPSFSI_KILL_RESTART", "1", 1);
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl("/proc/self/exe", "test_app", "--gtest_filter=ReliabilityKill.DISABLED_Child",
          "--gtest_also_run_disabled_tests", static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

TEST(ReliabilityKill, SigkillLeavesARestartableCheckpoint) {
  const SceneSpec scene = parse_scene(test_scene("  - wobble: {sleep_ms: 1}\n"), "wob.yaml");
  const fs::path ref = fresh_dir("kill_ref"), cut = fresh_dir("kill_cut");
  ASSERT_EQ(run(scene, ref).exit_code, kExitOk);
  // Checkpoints every 2 steps (~2-3 ms apart), so the kills land at arbitrary
  // points of the loop, checkpoint writing included. Each kill comes a
  // different time after the child's first checkpoint; every later child
  // restarts from what the previous one left.
  const int delays_ms[] = {3, 17, 41, 9};
  std::int64_t last_step = -1;
  for (int k = 0; k < 4; ++k) {
    const pid_t pid = spawn_child(cut, k > 0);
    ASSERT_GT(pid, 0);
    // Wait for a checkpoint newer than the last one (at most 20 s).
    for (int i = 0; i < 20000; ++i) {
      try {
        if (read_latest_checkpoint(cut).step > last_step) break;
      } catch (const CheckpointError&) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delays_ms[k]));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (WIFEXITED(status)) break;  // the child finished before the kill (a slow machine): still tested below
    const CheckpointData d = read_latest_checkpoint(cut);  // throws (fails the test) if none is intact
    EXPECT_GT(d.step, last_step);
    last_step = d.step;
  }
  EXPECT_GT(last_step, 0) << "no kill landed during the run";
  const RunOutcome r = run(scene, cut, -1.0, true);
  ASSERT_EQ(r.exit_code, kExitOk) << r.summary.message;
  expect_same_results(ref, cut);
  fs::remove_all(ref);
  fs::remove_all(cut);
}

}  // namespace
