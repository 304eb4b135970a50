#include "common/scene/scene_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mpsfsi {

std::vector<std::string> scene_warnings(const SceneSpec& scene) {
  auto has = [&](const std::string& name) {
    return std::any_of(scene.physics.begin(), scene.physics.end(),
                       [&](const PhysicsSection& s) { return s.name == name; });
  };
  std::vector<std::string> w;
  {
    // Steps are never shortened to land on the end (common/driver.cpp).
    const double n = scene.time.end / scene.time.dt, whole = std::ceil(n * (1.0 - 1e-12));
    if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n)) {
      std::ostringstream m;
      m << "time.end " << scene.time.end << " s is not a whole number of steps of time.dt " << scene.time.dt
        << " s: steps are not shortened to land on it (an MPS step's pressure scales with 1/dt^2), so the run "
        << "ends at the first step at or after it, " << whole * scene.time.dt
        << " s at steps of time.dt; give a time.end that is a multiple of time.dt to end on it";
      w.push_back(m.str());
    }
  }
  if (has("fluid") && has("solid") && !has("coupling"))
    w.push_back(
        "physics: 'fluid' and 'solid' run uncoupled (no fluid-structure coupling module is built yet): the fluid "
        "sees the solid's particles as walls where they are, and the solid gets no load from the water's "
        "pressure, only the loads of its own section's boundaries");
  // The regions of a kind, quoted: "'a', 'b'" ("" if none).
  auto regions_of = [&](Kind kind) {
    std::string names;
    for (const auto& r : scene.regions)
      if (r.kind == kind) names += (names.empty() ? "'" : ", '") + r.name + "'";
    return names;
  };
  if (!has("solid")) {
    const std::string names = regions_of(Kind::solid);
    if (!names.empty())
      w.push_back("regions " + names + ": solid particles, but the scene has no 'solid' physics, so they never " +
                  "move" + (has("fluid") ? " (the fluid sees them as fixed walls)" : "") +
                  "; add '- solid: {...}' to physics if they should deform");
  }
  if (!has("fluid")) {
    const std::string names = regions_of(Kind::fluid);
    if (!names.empty())
      w.push_back("regions " + names + ": fluid particles, but the scene has no 'fluid' physics, so they never " +
                  "move; add '- fluid: {...}' to physics if they should flow");
  }
  return w;
}

}  // namespace mpsfsi
