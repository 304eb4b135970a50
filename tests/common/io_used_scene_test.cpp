#include "common/io/used_scene.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace mpsfsi {
namespace {

namespace fs = std::filesystem;

TEST(UsedScene, WritesTheUsedNodeUnderAHeaderComment) {
  const fs::path d = fs::temp_directory_path() / ("mpsfsi_io_used_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  SceneSpec scene;
  scene.file = "scenes/dam.yaml";
  scene.used = YAML::Load("name: dam\nspacing: 0.01\ntime: {end: 1.5, dt: 0.0005}\nregions: [{name: water}]\n");
  write_used_scene(d / "scene.used.yaml", scene);

  std::ifstream in(d / "scene.used.yaml");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first.rfind("# ", 0), 0u) << first;
  EXPECT_NE(used_scene_text(scene).find("defaults filled in"), std::string::npos);
  EXPECT_NE(used_scene_text(scene).find("scenes/dam.yaml"), std::string::npos);

  const YAML::Node back = YAML::LoadFile((d / "scene.used.yaml").string());
  EXPECT_EQ(back["name"].as<std::string>(), "dam");
  EXPECT_EQ(back["spacing"].as<double>(), 0.01);  // exact: yaml-cpp writes round-trip digits
  EXPECT_EQ(back["time"]["dt"].as<double>(), 0.0005);
  EXPECT_EQ(back["regions"][0]["name"].as<std::string>(), "water");
  fs::remove_all(d);
}

TEST(UsedScene, EmptySceneGivesAnEmptyMap) {
  SceneSpec scene;
  const YAML::Node back = YAML::Load(used_scene_text(scene));
  EXPECT_TRUE(back.IsMap());
  EXPECT_EQ(back.size(), 0u);
}

}  // namespace
}  // namespace mpsfsi
