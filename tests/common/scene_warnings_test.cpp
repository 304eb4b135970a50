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
std::vector<std::string> warnings_for(const std::string& physics, bool with_solid_region = true,
                                      bool with_water_region = true, const std::string& time = "{end: 0.01, dt: 0.001}") {
  std::string text =
      "spacing: 0.01\n"
      "domain: {min: [-0.1, -0.1], max: [0.5, 0.5]}\n"
      "time: " + time + "\n"
      "materials:\n"
      "  water: {type: fluid}\n"
      "  rubber: {type: elastic, density: 1100, young: 1.0e6, poisson: 0.45}\n"
      "regions:\n"
      "  - {name: tank, shape: wall, min: [0, 0], max: [0.2, 0.2], sides: [left, right, bottom]}\n";
  if (with_water_region)
    text += "  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.1, 0.05]}\n";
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
    const auto w = warnings_for("", true, false);  // no physics and no water: nothing about a fluid
    ASSERT_EQ(w.size(), 1u);
    EXPECT_FALSE(has(w[0], "fluid")) << w[0];
  }
}

// Water with no fluid physics stays where it was built (it used to, without a word).
TEST(SceneWarnings, FluidRegionsWithoutFluidPhysicsNeverMove) {
  const auto w = warnings_for("[solid]");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(has(w[0], "regions 'water': fluid particles, but the scene has no 'fluid' physics")) << w[0];
  EXPECT_TRUE(has(w[0], "add '- fluid: {...}' to physics")) << w[0];  // the fix
  EXPECT_EQ(warnings_for("", false).size(), 1u);                      // the same, with no physics at all
}

// A time.end that is not a whole number of time.dt steps is overrun, not landed
// on with a short step (common/driver.cpp): the warning says where it ends.
TEST(SceneWarnings, TimeEndThatIsNotAWholeNumberOfSteps) {
  const auto w = warnings_for("[fluid]", false, true, "{end: 0.1001, dt: 0.0005}");
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(has(w[0], "time.end 0.1001 s is not a whole number of steps of time.dt 0.0005 s")) << w[0];
  EXPECT_TRUE(has(w[0], "ends at the first step at or after it, 0.1005 s")) << w[0];
  // Whole numbers of steps, also where the division is not exact in binary.
  for (const char* t : {"{end: 0.1, dt: 0.0005}", "{end: 0.3, dt: 0.1}", "{end: 2.5, dt: 0.00125}",
                        "{end: 1.0, dt: 1.0}", "{end: 0.25, dt: 0.001}"})
    EXPECT_TRUE(warnings_for("[fluid]", false, true, t).empty()) << t;
}

TEST(SceneWarnings, NoneForTheUsualScenes) {
  EXPECT_TRUE(warnings_for("[fluid]", false).empty());         // water and walls
  EXPECT_TRUE(warnings_for("[solid]", true, false).empty());   // a solid on its own
  EXPECT_TRUE(warnings_for("", false, false).empty());         // walls at rest
}

}  // namespace
}  // namespace mpsfsi
