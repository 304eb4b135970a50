#include "fluid/blowup_hint.hpp"

#include <cmath>
#include <sstream>

#include "fluid/moving_wall.hpp"

namespace mpsfsi {

std::string known_unstable_settings(const FluidConfig& cfg) {
  std::ostringstream m;
  auto next = [&m]() -> std::ostringstream& {
    if (m.tellp() > 0) m << "; ";
    return m;
  };
  const bool divergence_source = cfg.source == PpeSource::mixed || cfg.source == PpeSource::hs;
  if (divergence_source && cfg.gradient == PressureGradient::minimum && cfg.hyperviscosity == 0.0)
    next() << "fluid.source '" << (cfg.source == PpeSource::mixed ? "mixed" : "hs")
           << "' with gradient 'minimum' and hyperviscosity 0 blew up "
           << (cfg.source == PpeSource::mixed
                   ? "the hydrostatic tank and the dam break at L/20 and L/40 in every run measured (mixed_gamma "
                     "0.01 to 0.1)"
                   : "the hydrostatic tank (hs_gamma 0; with 0.01 it broke the time-step limit in 46 steps)")
           << " (docs/fluid.md, \"Divergence sources\"); add gradient: gc_minimum and/or hyperviscosity "
              "(4e-7 m^4/s at l0 = 1 cm, scaled by (l0 / 1 cm)^4), or use source: classic";
  if (cfg.source == PpeSource::classic && cfg.relaxation > 0.79)
    next() << "fluid.relaxation " << cfg.relaxation
           << " is above 0.79, where the position correction overshoots the lattice's 8-spacing wave "
              "(docs/fluid.md); 1.0 blew up the dam break and the hydrostatic tank; use 0.2 (the default)";
  return m.str();
}

std::string settings_beyond_limits(const FluidConfig& cfg, double l0, double dt_max, int lattice_neighbours) {
  std::ostringstream m;
  auto next = [&m]() -> std::ostringstream& {
    if (m.tellp() > 0) m << "; ";
    return m;
  };
  const double lmax = 2.4 / (l0 * l0), nu4_max = 2.0 / (dt_max * lmax * lmax);
  if (cfg.hyperviscosity > nu4_max)
    next() << "fluid.hyperviscosity " << cfg.hyperviscosity << " m^4/s is above its explicit stability limit, about "
           << nu4_max << " m^4/s at time.dt " << dt_max << " s and l0 " << l0
           << " m (dt nu4 L_max^2 < 2, docs/fluid.md): lower it (4e-7 at l0 = 1 cm, scaled by (l0 / 1 cm)^4)";
  for (const auto& mw : cfg.moving_walls) {
    const double v = std::abs(mw.amplitude) * (piston_omega(mw) + (mw.ramp > 0.0 ? 1.0 / mw.ramp : 0.0));
    if (v * dt_max / l0 > cfg.courant)
      next() << "moving wall '" << mw.region << "' moves up to " << v * dt_max / l0
             << " spacings a step (|amplitude| (omega + 1/ramp) dt / l0), above the Courant limit " << cfg.courant
             << ": the water it pushes cannot follow; lower its amplitude or time.dt, or lengthen its period";
  }
  if (lattice_neighbours < 8)
    next() << "fluid.re_n " << cfg.re_n << " spacings reaches " << lattice_neighbours
           << " lattice neighbours, too few for the number density and the gradient: use re_n >= 1.5 (default 2.1)";
  return m.str();
}

}  // namespace mpsfsi
