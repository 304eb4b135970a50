#include "fluid/blowup_hint.hpp"

#include <sstream>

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

}  // namespace mpsfsi
