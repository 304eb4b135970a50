// scene_warnings: what a valid scene asks for that runs, but maybe not as its
// author means (common/scene/scene_warnings.hpp).
#include "common/scene/scene_warnings.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/scene/scene_spec.hpp"

namespace mpsfsi {
namespace {

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A tank of water and a solid block; `physics` is the scene's physics list.
std::vector<std::string> warnings_for(const std::string& physics, bool with_solid_region = true) {
  std::string text =
      "spacing: 0.01\n"
      "domain: {min: [-0.1, -0.1], max: [0.5, 0.5]}\n"
      "time: {end: 0.01, dt: 0.001}\n"
      "materials:\n"
      "  water: {type: fluid}\n"
      "  rubber: {type: elastic, density: 1100, young: 1.0e6, poisson: 0.45}\n"
      "regions:\n"
      "  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.1, 0.05]}\n";
  if (with_solid_region)
    text += "  - {name: block, kind: solid, material: rubber, shape: rectangle, min: [0.3, 0.3], max: [0.33, 0.33]}\n";
  if (!physics.empty()) text += "physics: " + physics + "\n";
  return scene_warnings(parse_scene(text, "w.yaml"));
}

TEST(SceneWarnings, FluidAndSolidWithoutCouplingRunUncoupled) {
  const auto w = warnings_for("[fluid, solid]");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(has(w[0], "'fluid' and 'solid' run uncoupled")) << w[0];
  EXPECT_TRUE(has(w[0], "sees the solid's particles as walls")) << w[0];
  EXPECT_TRUE(has(w[0], "no load from the water's pressure")) << w[0];
  // A coupling module in the list (none is built yet; the registry refuses
  // it, see PhysicsRegistry::create) would answer it.
  EXPECT_TRUE(warnings_for("[fluid, solid, coupling]").empty());
}

TEST(SceneWarnings, SolidRegionsWithoutSolidPhysicsNeverMove) {
  {
    const auto w = warnings_for("[fluid]");
    ASSERT_EQ(w.size(), 1u);
    EXPECT_TRUE(has(w[0], "regions 'block': solid particles")) << w[0];
    EXPECT_TRUE(has(w[0], "the fluid sees them as fixed walls")) << w[0];
    EXPECT_TRUE(has(w[0], "add '- solid: {...}' to physics")) << w[0];  // the fix
  }
  {
    const auto w = warnings_for("");  // no physics at all: nothing about a fluid
    ASSERT_EQ(w.size(), 1u);
    EXPECT_FALSE(has(w[0], "fluid")) << w[0];
  }
}

TEST(SceneWarnings, NoneForTheUsualScenes) {
  EXPECT_TRUE(warnings_for("[fluid]", false).empty());  // water and walls
  EXPECT_TRUE(warnings_for("[solid]").empty());         // a solid on its own
  EXPECT_TRUE(warnings_for("", false).empty());         // particles at rest
}

}  // namespace
}  // namespace mpsfsi
