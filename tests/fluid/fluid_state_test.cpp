// MpsFluid::save_state / load_state: a run interrupted after k steps and
// continued from its saved state (particle fields + module blob, as the
// driver's checkpoint does) must reproduce the uninterrupted run bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "common/checkpoint/checkpoint.hpp"
#include "common/checkpoint/state_stream.hpp"
#include "fluid/ppe_hypre.hpp"
#include "tests/fluid/case_runner.hpp"
#include "tests/fluid/fluid_test_util.hpp"

namespace mpsfsi {
namespace {

// Steps a fixed number of times (the CaseRun's run_to steps to a time).
void steps(test::CaseRun& run, int k) {
  for (int s = 0; s < k; ++s) {
    const double dt = std::min(run.scene.time.dt, run.fluid->max_dt(*run.ctx));
    run.fluid->step(*run.ctx, dt);
    run.ctx->time += dt;
    ++run.ctx->step;
  }
}

bool same_fields(const ParticleStore& a, const ParticleStore& b) {
  const auto fa = capture_fields(a), fb = capture_fields(b);
  if (fa.size() != fb.size()) return false;
  for (std::size_t k = 0; k < fa.size(); ++k)
    if (fa[k].name != fb[k].name || fa[k].bytes != fb[k].bytes) return false;
  return true;
}

void expect_same_fields(const ParticleStore& a, const ParticleStore& b) {
  const auto fa = capture_fields(a), fb = capture_fields(b);
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t k = 0; k < fa.size(); ++k) {
    EXPECT_EQ(fa[k].name, fb[k].name);
    // Bitwise: the restart is exact or it is wrong (no tolerance).
    EXPECT_TRUE(fa[k].bytes == fb[k].bytes) << "field " << fa[k].name << " differs after the restart";
  }
}

// A state stream of an older format: the first `bytes` bytes of `state`, with the
// format version (its first 4 bytes) set to `version`.
std::string older_stream(const std::string& state, std::size_t bytes, std::uint32_t version) {
  std::string s = state.substr(0, bytes);
  std::memcpy(s.data(), &version, sizeof version);
  return s;
}

void expect_same_checks(const test::CaseRun& a, const test::CaseRun& b) {
  std::vector<Check> ca, cb;
  a.fluid->checks(*a.ctx, ca);
  b.fluid->checks(*b.ctx, cb);
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t k = 0; k < ca.size(); ++k) {
    EXPECT_EQ(ca[k].name, cb[k].name);
    // Same bits, or both NaN (a check not measured yet).
    EXPECT_TRUE(std::memcmp(&ca[k].measured, &cb[k].measured, sizeof(double)) == 0) << ca[k].name;
  }
}

TEST(FluidState, DamBreakRestartReproducesTheRunExactly) {
  // Dam break: adaptive dt, front history, moving free surface (2 000+ particles).
  test::CaseRun a("cases/dam_break/scene.yaml");
  steps(a, 15);
  const std::string state = test::state_blob(*a.fluid);
  test::CaseRun b("cases/dam_break/scene.yaml");
  test::restore_into(a, state, b);
  EXPECT_EQ(test::state_blob(*b.fluid), state);  // the round trip gives the same bytes
  steps(a, 15);
  steps(b, 15);
  EXPECT_EQ(a.ctx->time, b.ctx->time);
  expect_same_fields(a.particles, b.particles);
  ASSERT_EQ(a.fluid->records().size(), 30u);
  ASSERT_EQ(b.fluid->records().size(), 30u);
  for (std::size_t k = 0; k < 30; ++k) {
    const auto &ra = a.fluid->records()[k], &rb = b.fluid->records()[k];
    EXPECT_EQ(ra.time, rb.time) << k;
    EXPECT_EQ(ra.iterations, rb.iterations) << k;
    EXPECT_EQ(ra.residual, rb.residual) << k;
    EXPECT_EQ(ra.courant, rb.courant) << k;
    EXPECT_EQ(ra.unknowns, rb.unknowns) << k;
    EXPECT_EQ(ra.kinetic_energy, rb.kinetic_energy) << k;
  }
  EXPECT_EQ(a.fluid->front_history(), b.fluid->front_history());
  EXPECT_EQ(a.fluid->front_history().size(), 30u);
  expect_same_checks(a, b);
  EXPECT_EQ(test::state_blob(*a.fluid), test::state_blob(*b.fluid));
}

TEST(FluidState, HydrostaticAveragesContinueAcrossTheRestart) {
  // The kinetic-energy windows inside the 20 steps: the peak before the
  // restart (t <= 0.01 s, step 5), the late mean across it (t >= 0.012 s).
  const std::vector<std::string> set = {"physics.0.fluid.checks.hydrostatic.average_from=0",
                                        "physics.0.fluid.checks.hydrostatic.kinetic_energy.peak_until=0.01",
                                        "physics.0.fluid.checks.hydrostatic.kinetic_energy.late_from=0.012"};
  test::CaseRun a("cases/hydrostatic/scene.yaml", set);
  steps(a, 10);
  const std::string state = test::state_blob(*a.fluid);
  test::CaseRun b("cases/hydrostatic/scene.yaml", set);
  test::restore_into(a, state, b);
  steps(a, 10);
  steps(b, 10);
  expect_same_fields(a.particles, b.particles);
  const auto ha = a.fluid->hydrostatic_result(*a.ctx), hb = b.fluid->hydrostatic_result(*b.ctx);
  EXPECT_EQ(ha.samples, 20);  // averaged from t = 0: every step is a sample
  EXPECT_EQ(hb.samples, 20);
  EXPECT_EQ(ha.surface_y, hb.surface_y);
  EXPECT_EQ(ha.bottom_pressure, hb.bottom_pressure);
  EXPECT_EQ(ha.profile_rms, hb.profile_rms);
  expect_same_checks(a, b);
  std::vector<Check> cb;
  b.fluid->checks(*b.ctx, cb);
  ASSERT_EQ(cb.back().name, "fluid.hydrostatic.kinetic_energy_decay");
  EXPECT_TRUE(std::isfinite(cb.back().measured)) << cb.back().note;  // measured, not NaN: both windows have steps
  EXPECT_GT(cb.back().measured, 0.0);
}

TEST(FluidState, AVersion2StreamRestartsWithoutItsKineticEnergies) {
  // A checkpoint of version 2 ends before the records' kinetic energies. It
  // is still read; the run continues bitwise (the energies are output only),
  // and the kinetic-energy check, which needs the energies of the steps
  // before the restart, says that it cannot be evaluated.
  const std::vector<std::string> set = {"physics.0.fluid.checks.hydrostatic.kinetic_energy.peak_until=0.01",
                                        "physics.0.fluid.checks.hydrostatic.kinetic_energy.late_from=0.012"};
  test::CaseRun a("cases/hydrostatic/scene.yaml", set);
  steps(a, 10);
  const std::string state = test::state_blob(*a.fluid);
  // without the energies' count and values
  const std::string v2 = older_stream(state, state.size() - sizeof(std::uint64_t) - 10 * sizeof(double), 2);
  test::CaseRun b("cases/hydrostatic/scene.yaml", set);
  test::restore_into(a, v2, b);
  steps(a, 10);
  steps(b, 10);
  expect_same_fields(a.particles, b.particles);
  EXPECT_TRUE(std::isnan(b.fluid->records()[9].kinetic_energy));
  EXPECT_EQ(b.fluid->records()[10].kinetic_energy, a.fluid->records()[10].kinetic_energy);
  std::vector<Check> cb;
  b.fluid->checks(*b.ctx, cb);
  ASSERT_EQ(cb.back().name, "fluid.hydrostatic.kinetic_energy_decay");
  EXPECT_TRUE(std::isnan(cb.back().measured));
  EXPECT_FALSE(cb.back().pass);
  EXPECT_NE(cb.back().note.find("older than version 3"), std::string::npos) << cb.back().note;
}

TEST(FluidState, WithoutTheSavedNeighbourPositionsTheRestartDiffers) {
  // The guard of the test above: restoring the particle fields alone (a
  // fresh module, no load_state) does not reproduce the run, so the module
  // state is what makes it exact.
  test::CaseRun a("cases/dam_break/scene.yaml");
  steps(a, 15);
  test::CaseRun b("cases/dam_break/scene.yaml");
  restore_fields(capture_fields(a.particles), a.particles.size(), b.particles);
  b.ctx->time = a.ctx->time;
  b.ctx->step = a.ctx->step;
  steps(a, 5);
  steps(b, 5);
  EXPECT_FALSE(same_fields(a.particles, b.particles));
}

// amg_hypre keeping its hierarchy (amg_setup_every: 1000, the rebuild rule
// decides): the hierarchy and the rule's count are in the fluid's state, so
// the restarted run takes the same hierarchy for its next solves and is
// bitwise identical to the uninterrupted one.
const std::vector<std::string> kKeptAmg = {"physics.0.fluid.solver=amg_hypre",
                                           "physics.0.fluid.amg_setup_every=1000"};

TEST(FluidState, KeptAmgHierarchyRestartReproducesTheRunExactly) {
  if (!hypre_ppe_available()) GTEST_SKIP() << "built without hypre (libhypre-dev not found by CMake)";
  test::CaseRun a("cases/dam_break/scene.yaml", kKeptAmg);
  steps(a, 15);
  const int setups_before = a.fluid->ppe_setups();
  const std::string state = test::state_blob(*a.fluid);
  test::CaseRun b("cases/dam_break/scene.yaml", kKeptAmg);
  test::restore_into(a, state, b);
  EXPECT_EQ(test::state_blob(*b.fluid), state);  // the hierarchy read back writes the same bytes
  steps(a, 15);
  steps(b, 15);
  expect_same_fields(a.particles, b.particles);
  for (std::size_t k = 15; k < 30; ++k) {
    EXPECT_EQ(a.fluid->records()[k].iterations, b.fluid->records()[k].iterations) << k;
    EXPECT_EQ(a.fluid->records()[k].residual, b.fluid->records()[k].residual) << k;
  }
  // Not vacuous: the uninterrupted run kept a hierarchy over most of these
  // steps (fewer setups than steps; measured: none, one hierarchy from step 1
  // to 30), and the restarted one built exactly as many, none for its first
  // step (a restart that dropped the hierarchy fails both checks above and
  // this one: checked by discarding it in load_state).
  const int setups_after = a.fluid->ppe_setups() - setups_before;
  EXPECT_LT(setups_after, 15);
  EXPECT_EQ(b.fluid->ppe_setups(), setups_after);
  EXPECT_EQ(test::state_blob(*a.fluid), test::state_blob(*b.fluid));
}

TEST(FluidState, AVersion1StreamRestartsWithAFreshSolver) {
  // A checkpoint of the previous format (version 1) ends before the solver's
  // name and state. It is still read; the solver then builds its hierarchy
  // at the first step, so the run continues to the PPE tolerance but not
  // bitwise, which is also the guard of the test above.
  if (!hypre_ppe_available()) GTEST_SKIP() << "built without hypre (libhypre-dev not found by CMake)";
  test::CaseRun a("cases/dam_break/scene.yaml", kKeptAmg);
  steps(a, 15);
  const std::string state = test::state_blob(*a.fluid);
  const std::size_t name_at = state.rfind("amg_hypre");
  ASSERT_NE(name_at, std::string::npos);
  // without the name's length, the name, the solver's state and the energies after it
  const std::string v1 = older_stream(state, name_at - sizeof(std::uint64_t), 1);
  test::CaseRun b("cases/dam_break/scene.yaml", kKeptAmg);
  test::restore_into(a, v1, b);
  steps(a, 5);
  steps(b, 5);
  EXPECT_FALSE(same_fields(a.particles, b.particles));
  // b built a hierarchy for its first step
  EXPECT_GE(b.fluid->ppe_setups(), 1);
  // ... and agrees with the uninterrupted run to about the PPE tolerance
  // (relative residual 1e-8): the largest pressure difference after 5 steps
  // was measured at 2.8e-9 of the largest pressure; 1e-6 keeps a margin of
  // 300 for the growth of differences from step to step, and fails if the
  // version-1 stream were misread.
  auto pa = a.particles.field<double>("pressure");
  auto pb = b.particles.field<double>("pressure");
  EXPECT_GT(*std::max_element(pa.begin(), pa.end()), 100.0);  // the column's weight: a pressure to compare
  EXPECT_LT(test::relative_max_difference(pb, pa), 1e-6);
}

TEST(FluidState, AStreamForAnotherSolverIsRefused) {
  test::CaseRun a("cases/dam_break/scene.yaml");  // cg_ic
  steps(a, 2);
  const std::string state = test::state_blob(*a.fluid);
  test::CaseRun b("cases/dam_break/scene.yaml", {"physics.0.fluid.solver=cholmod"});
  StateReader r(state, "test");
  try {
    b.fluid->load_state(r);
    FAIL() << "a cg_ic state was read by a cholmod run";
  } catch (const CheckpointError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'cg_ic'"), std::string::npos) << m;
    EXPECT_NE(m.find("physics.fluid.solver is 'cholmod'"), std::string::npos) << m;
  }
}

TEST(FluidState, ACorruptStreamIsRefused) {
  test::CaseRun a("cases/hydrostatic/scene.yaml");
  steps(a, 2);
  const std::string state = test::state_blob(*a.fluid);
  test::CaseRun b("cases/hydrostatic/scene.yaml");
  {
    const std::string cut = state.substr(0, state.size() - 3);
    StateReader r(cut, "test");
    EXPECT_THROW(b.fluid->load_state(r), CheckpointError);  // truncated
  }
  {
    std::string bad = state;
    bad[0] = static_cast<char>(bad[0] + 1);  // another format version
    StateReader r(bad, "test");
    EXPECT_THROW(b.fluid->load_state(r), CheckpointError);
  }
  test::CaseRun other("cases/dam_break/scene.yaml");  // another particle count
  StateReader r(state, "test");
  EXPECT_THROW(other.fluid->load_state(r), CheckpointError);
}

}  // namespace
}  // namespace mpsfsi
