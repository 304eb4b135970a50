#include "fluid/moving_wall.hpp"

#include <cmath>
#include <numbers>

namespace mpsfsi {

double piston_omega(const MovingWallConfig& cfg) {
  return cfg.phase == PistonPhase::two_pi ? 2.0 * std::numbers::pi / cfg.period : 1.0 / cfg.period;
}

namespace {
// Ramp factor a(t) in [0, 1] and its derivative.
void ramp(const MovingWallConfig& cfg, double t, double& a, double& da) {
  if (cfg.ramp > 0.0 && t < cfg.ramp) {
    a = std::max(t, 0.0) / cfg.ramp;
    da = t > 0.0 ? 1.0 / cfg.ramp : 0.0;
  } else {
    a = 1.0;
    da = 0.0;
  }
}
}  // namespace

double piston_displacement(const MovingWallConfig& cfg, double t) {
  double a, da;
  ramp(cfg, t, a, da);
  return a * cfg.amplitude * std::sin(piston_omega(cfg) * t);
}

double piston_velocity(const MovingWallConfig& cfg, double t) {
  double a, da;
  ramp(cfg, t, a, da);
  const double w = piston_omega(cfg);
  return cfg.amplitude * (a * w * std::cos(w * t) + da * std::sin(w * t));
}

}  // namespace mpsfsi
