// Blow-ups (issue 5, item 2): a test module damages one particle at a known
// step; the run must stop with exit code 3, a message naming the step, the
// time, the particle and a likely cause, a last VTK frame at the failure and a
// checkpoint of the failed state.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "common/checkpoint/checkpoint.hpp"
#include "common/driver.hpp"
#include "common/io/atomic_file.hpp"
#include "tests/app/reliability_test_physics.hpp"

namespace fs = std::filesystem;
using namespace mpsfsi;
using namespace mpsfsi::testing;

namespace {

class BlowUpTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mpsfsi_blowup_" + std::string(GetParam()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// The particle with id 20 is damaged at the start of step index 7 (0-based),
// so the health check after it reports "step 8" at t = 8 * dt = 0.008 s.
TEST_P(BlowUpTest, StopsWithExitCode3MessageFrameAndCheckpoint) {
  const std::string mode = GetParam();
  const SceneSpec scene = parse_scene(
      test_scene("  - wobble: {}\n  - bomb: {at_step: 7, particle: 20, mode: " + mode + "}\n"), "blow.yaml");
  RunOptions o;
  o.out_dir = dir_;
  const RunOutcome r = run_scene(scene, test_registry(), o);
  EXPECT_EQ(r.exit_code, kExitBlowUp);
  EXPECT_EQ(r.summary.status, "failed");
  const std::string& m = r.summary.message;
  // A module that throws does so inside step index 7, before the step count
  // advances: the state is that of the start of the step, step 7.
  const bool thrown = mode == "throw" || mode == "fail";
  const std::int64_t step = thrown ? 7 : 8;
  EXPECT_NE(m.find("step " + std::to_string(step)), std::string::npos) << m;
  EXPECT_NE(m.find("likely cause"), std::string::npos) << m;
  if (mode == "fail") {
    // The driver names where (step, time), then the module that failed.
    EXPECT_EQ(m.rfind("step 7, t = ", 0), 0u) << m;
    EXPECT_NE(m.find(" s: bomb: "), std::string::npos) << m;
  }
  if (!thrown) {
    EXPECT_NE(m.find("t = 0.008 s"), std::string::npos) << m;
    EXPECT_NE(m.find("particle id 20 (fluid, region 'blob')"), std::string::npos) << m;
  }
  if (mode == "nan") {
    EXPECT_NE(m.find("non-finite"), std::string::npos) << m;
  }
  if (mode == "leave") {
    EXPECT_NE(m.find("left the domain"), std::string::npos) << m;
  }
  if (mode == "fast") {
    EXPECT_NE(m.find("runaway kinetic energy"), std::string::npos) << m;
  }
  // Frames: t = 0 and the failure (output.every = 0.02 was never reached).
  EXPECT_TRUE(fs::exists(dir_ / "vtk" / "wob_000001.vtu"));
  EXPECT_FALSE(fs::exists(dir_ / "vtk" / "wob_000002.vtu"));
  const std::string summary = slurp_bytes(dir_ / "summary.json");
  EXPECT_NE(summary.find("\"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("blowup.ckpt"), std::string::npos) << summary;
  // The checkpoint holds the failed state: its step and, for "nan", the NaN.
  const CheckpointData d = read_checkpoint_file(blowup_checkpoint_file(dir_));
  EXPECT_EQ(d.step, step);
  EXPECT_EQ(d.scene, "wob");
  EXPECT_EQ(d.particles, 12u * 8u);  // the 12 x 8 block of test_scene
  if (mode == "nan") {
    bool found = false;
    for (const auto& f : d.fields) {
      if (f.name != "velocity") continue;
      const auto* v = reinterpret_cast<const Vec2*>(f.bytes.data());
      int nans = 0;
      for (std::size_t i = 0; i < d.particles; ++i) nans += std::isnan(v[i].x) ? 1 : 0;
      EXPECT_EQ(nans, 1);  // exactly the damaged particle
      found = true;
    }
    EXPECT_TRUE(found);
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, BlowUpTest, ::testing::Values("nan", "leave", "fast", "throw", "fail"));

// Physics::blowup_hint: the driver appends each module's non-empty hint to the
// message of a blow-up, whichever module or check stopped the run; a module
// without one (wobble) adds nothing.
TEST(BlowUpHint, EachModulesHintIsAppendedToTheMessage) {
  const fs::path dir = fs::temp_directory_path() / "mpsfsi_blowup_hint_driver";
  for (const std::string mode : {"fast", "throw"}) {
    for (const bool with_hint : {false, true}) {
      fs::remove_all(dir);
      const std::string hint = with_hint ? ", hint: \"bomb.mode 'x' is known to go off; use none\"" : "";
      const SceneSpec scene = parse_scene(
          test_scene("  - wobble: {}\n  - bomb: {at_step: 7, particle: 20, mode: " + mode + hint + "}\n"),
          "h.yaml");
      RunOptions o;
      o.out_dir = dir;
      const RunOutcome r = run_scene(scene, test_registry(), o);
      EXPECT_EQ(r.exit_code, kExitBlowUp);
      const std::string& m = r.summary.message;
      const std::string tail = "; known to blow up: bomb.mode 'x' is known to go off; use none";
      if (with_hint) {
        ASSERT_GE(m.size(), tail.size()) << m;
        EXPECT_EQ(m.substr(m.size() - tail.size()), tail) << m;  // after the cause, once
        EXPECT_EQ(m.find("known to blow up"), m.size() - tail.size() + 2) << m;
      } else {
        EXPECT_EQ(m.find("known to blow up"), std::string::npos) << m;
      }
      EXPECT_NE(m.find("likely cause"), std::string::npos) << m;  // the cause stays first
    }
  }
  fs::remove_all(dir);
}

// The runaway check can be switched off: the "fast" particle (1e3 m/s, 100
// spacings per step) then runs on until it leaves the domain.
TEST(BlowUpLimits, CourantLimitOffLetsTheFastParticleLeaveTheDomain) {
  const fs::path dir = fs::temp_directory_path() / "mpsfsi_blowup_courant_off";
  fs::remove_all(dir);
  const SceneSpec scene =
      parse_scene(test_scene("  - wobble: {}\n  - bomb: {at_step: 7, particle: 20, mode: fast}\n"), "b.yaml");
  RunOptions o;
  o.out_dir = dir;
  o.max_courant = 0.0;
  const RunOutcome r = run_scene(scene, test_registry(), o);
  EXPECT_EQ(r.exit_code, kExitBlowUp);
  // 1e3 m/s * 1e-3 s = 1 m per step: out of the 0.6 m domain after the first step.
  EXPECT_NE(r.summary.message.find("left the domain"), std::string::npos) << r.summary.message;
  fs::remove_all(dir);
}

}  // namespace
