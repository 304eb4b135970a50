// Prescribed motion of wall regions: the piston wave maker of Eq. (36).
#pragma once

#include "fluid/fluid_config.hpp"

namespace mpsfsi {

// Eq. (36): A(t) = A0 sin(omega t), the piston's displacement along its
// direction, with omega = 2 pi / T (phase two_pi, linear wave-maker theory,
// the default) or omega = 1 / T (phase paper: sin(t/T) as the seed prints it).
// Symbols: A0 = cfg.amplitude (m), T = cfg.period (s). With cfg.ramp > 0 the
// amplitude grows linearly from 0 to A0 over [0, ramp] (a smooth start that
// avoids an impulsive first stroke); ramp = 0 is Eq. (36) unchanged.
double piston_omega(const MovingWallConfig& cfg);
double piston_displacement(const MovingWallConfig& cfg, double t);  // m
double piston_velocity(const MovingWallConfig& cfg, double t);      // m/s, dA/dt

}  // namespace mpsfsi
