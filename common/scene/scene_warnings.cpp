#include "common/scene/scene_warnings.hpp"

#include <algorithm>

namespace mpsfsi {

std::vector<std::string> scene_warnings(const SceneSpec& scene) {
  auto has = [&](const std::string& name) {
    return std::any_of(scene.physics.begin(), scene.physics.end(),
                       [&](const PhysicsSection& s) { return s.name == name; });
  };
  std::vector<std::string> w;
  if (has("fluid") && has("solid") && !has("coupling"))
    w.push_back(
        "physics: 'fluid' and 'solid' run uncoupled (no fluid-structure coupling module is built yet): the fluid "
        "sees the solid's particles as walls where they are, and the solid gets no load from the water's "
        "pressure, only the loads of its own section's boundaries");
  if (!has("solid")) {
    std::string names;
    for (const auto& r : scene.regions)
      if (r.kind == Kind::solid) names += (names.empty() ? "'" : ", '") + r.name + "'";
    if (!names.empty())
      w.push_back("regions " + names + ": solid particles, but the scene has no 'solid' physics, so they never " +
                  "move" + (has("fluid") ? " (the fluid sees them as fixed walls)" : "") +
                  "; add '- solid: {...}' to physics if they should deform");
  }
  return w;
}

}  // namespace mpsfsi
