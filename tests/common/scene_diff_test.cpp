// first_scene_difference: the first key path where two scene trees differ.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "common/scene/scene_diff.hpp"

namespace mpsfsi {
namespace {

TEST(SceneDiff, NamesTheFirstDifferenceOrNothing) {
  const YAML::Node a = YAML::Load("{time: {end: 1, dt: 0.001}, regions: [{name: w, max: [1, 2]}], spacing: 0.01}");
  // the same tree, keys in another order and a number written another way
  EXPECT_EQ(first_scene_difference(a, YAML::Load("{spacing: 1.0e-2, regions: [{max: [1, 2], name: w}], "
                                                 "time: {dt: 0.001, end: 1}}"),
                                   ""),
            "");
  const YAML::Node b = YAML::Load("{time: {end: 2, dt: 0.001}, regions: [{name: w, max: [1, 3]}], spacing: 0.01}");
  EXPECT_EQ(first_scene_difference(a, b, ""), "regions.0.max.1: 2 -> 3");  // keys in order: regions < time
  EXPECT_EQ(first_scene_difference(a, YAML::Load("{time: {end: 2, dt: 0.001}, regions: [{name: w, max: [1, 2]}], "
                                                 "spacing: 0.01}"),
                                   "time.end"),
            "");  // the ignored key
  EXPECT_EQ(first_scene_difference(a, YAML::Load("{time: {end: 1, dt: 0.001}, regions: [{name: w, max: [1, 2]}]}"),
                                   ""),
            "spacing: 0.01 -> (none)");
  EXPECT_EQ(first_scene_difference(YAML::Load("{r: [1]}"), YAML::Load("{r: [1, 2]}"), ""), "r.1: (none) -> 2");
  EXPECT_EQ(first_scene_difference(YAML::Load("{m: {a: 1}}"), YAML::Load("{m: 3}"), ""), "m: {a: 1} -> 3");
}

}  // namespace
}  // namespace mpsfsi
