// MpsFluid::save_state / load_state: a run interrupted after k steps and
// continued from its saved state (particle fields + module blob, as the
// driver's checkpoint does) must reproduce the uninterrupted run bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "common/checkpoint/checkpoint.hpp"
#include "common/checkpoint/state_stream.hpp"
#include "tests/fluid/case_runner.hpp"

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
  }
  EXPECT_EQ(a.fluid->front_history(), b.fluid->front_history());
  EXPECT_EQ(a.fluid->front_history().size(), 30u);
  expect_same_checks(a, b);
  EXPECT_EQ(test::state_blob(*a.fluid), test::state_blob(*b.fluid));
}

TEST(FluidState, HydrostaticAveragesContinueAcrossTheRestart) {
  const std::vector<std::string> set = {"physics.0.fluid.checks.hydrostatic.average_from=0"};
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
