// One run of a hydrostatic tank scene (cases/hydrostatic/*.yaml) with the
// measurements its tests assert: the kinetic energy's settling peak (t <= 0.3 s)
// and late mean (the last 0.3 s), whether a fluid particle crossed a wall, the
// hydrostatic result and the checks.
#pragma once

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "tests/fluid/case_runner.hpp"

namespace mpsfsi::test {

struct HydrostaticRun {
  std::unique_ptr<CaseRun> run;
  double ke_early_peak = 0.0, ke_late_mean = 0.0;
  bool crossed = false;
  MpsFluid::HydrostaticResult result;
  std::vector<Check> checks;
};

inline std::unique_ptr<HydrostaticRun> run_hydrostatic(const std::string& scene, const char* label) {
  auto r = std::make_unique<HydrostaticRun>();
  r->run = std::make_unique<CaseRun>(scene);
  auto& run = *r->run;
  const double l0 = run.scene.spacing, rho = run.fluid->density(), end = run.scene.time.end;
  double late = 0.0;
  int nl = 0;
  run.run_to(end, [&] {
    const double t = run.ctx->time;
    auto u = run.particles.field<Vec2>("velocity");
    auto pos = run.particles.position();
    auto kind = run.particles.kind();
    double ke = 0.0;
    for (std::size_t i = 0; i < run.particles.size(); ++i) {
      if (kind[i] != Kind::fluid) continue;
      ke += 0.5 * rho * l0 * l0 * norm2(u[i]);
      // The walls' first layers are at x = -l0, x = 0.2 + l0 and y = -l0: a
      // fluid particle beyond them has crossed a wall.
      if (pos[i].x < -l0 || pos[i].x > 0.2 + l0 || pos[i].y < -l0) r->crossed = true;
    }
    if (t <= 0.3) r->ke_early_peak = std::max(r->ke_early_peak, ke);
    if (t >= end - 0.3) { late += ke; ++nl; }
  });
  r->ke_late_mean = late / nl;
  r->result = run.fluid->hydrostatic_result(*run.ctx);
  run.fluid->checks(*run.ctx, r->checks);
  const auto& h = r->result;
  std::printf("%s: profile RMS %.4f (%d points), bottom p %.1f Pa vs %.1f Pa (%.4f), y_s %.4f m, "
              "KE peak t<=0.3 s %.3e J/m, mean over the last 0.3 s %.3e J/m\n",
              label, h.profile_rms, h.profile_points, h.bottom_pressure, h.bottom_reference, h.bottom_error,
              h.surface_y, r->ke_early_peak, r->ke_late_mean);
  return r;
}

}  // namespace mpsfsi::test
