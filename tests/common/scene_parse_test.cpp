// parse_scene / load_scene: values, defaults in `used`, --set overrides,
// physics sections, file-level errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/scene/scene_spec.hpp"

namespace mpsfsi {
namespace {

const std::string kExample = std::string(MPSFSI_TEST_DATA_DIR) + "/scenes/dam_break_example.yaml";

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

const char* const kMinimal =
    "spacing: 0.1\n"
    "domain: {min: [-1, -1], max: [2, 2]}\n"
    "time: {end: 1, dt: 0.01}\n";

TEST(SceneParse, ExampleValues) {
  const SceneSpec s = load_scene(kExample);
  // Exact comparisons: every value is a decimal literal read by strtod, the
  // same rounding as the C++ literal.
  EXPECT_EQ(s.name, "dam_break_example");
  EXPECT_EQ(s.spacing, 0.01);
  EXPECT_EQ(s.domain_max.x, 0.7);
  EXPECT_EQ(s.body_force.y, -9.81);
  EXPECT_EQ(s.time.end, 0.5);
  EXPECT_EQ(s.time.dt, 0.0005);
  EXPECT_EQ(s.output.every, 0.01);
  ASSERT_EQ(s.output.fields.size(), 2u);
  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[1].name, "rubber");
  EXPECT_EQ(s.materials[1].type, MaterialType::elastic);
  EXPECT_EQ(s.materials[1].young, 1.0e6);
  EXPECT_EQ(s.materials[1].poisson, 0.3);
  EXPECT_EQ(s.materials[2].type, MaterialType::viscoplastic);
  EXPECT_EQ(s.materials[2].yield_stress, 1000.0);
  EXPECT_EQ(s.materials[2].density, 1000.0);  // default
  ASSERT_EQ(s.regions.size(), 4u);
  EXPECT_EQ(s.regions[0].material_index, 0);
  EXPECT_EQ(s.regions[1].shape, Shape::wall);
  EXPECT_EQ(s.regions[1].kind, Kind::wall);  // default kind of a wall shape
  EXPECT_EQ(s.regions[1].layers, 1);
  EXPECT_EQ(s.regions[1].dummy_layers, 2);
  EXPECT_EQ(s.regions[1].sides.size(), 3u);
  EXPECT_EQ(s.regions[2].radius, 0.05);
  EXPECT_EQ(s.regions[2].velocity.y, 0.0);  // the default: a solid region takes no velocity
  EXPECT_EQ(s.regions[3].points.size(), 3u);
  EXPECT_EQ(s.regions[3].material_index, 2);
  EXPECT_EQ(s.regions[0].loc.line, 35);  // the line of "- name: column"
  ASSERT_EQ(s.probes.size(), 4u);
  EXPECT_EQ(s.probes[1].samples, 61);
  EXPECT_EQ(s.probes[3].region, "ball");
  ASSERT_EQ(s.checks.size(), 1u);
  EXPECT_FALSE(s.checks[0].relative);
  EXPECT_EQ(s.checks[0].component, 1);
  EXPECT_EQ(s.region_index("ball"), 2);
  EXPECT_EQ(s.material_index("none"), -1);
}

TEST(SceneParse, DefaultsAreFilledIntoUsed) {
  const SceneSpec s = parse_scene(std::string(kMinimal) +
                                      "materials: {w: {type: fluid}}\n"
                                      "regions:\n  - {kind: fluid, material: w, shape: rectangle, "
                                      "min: [0, 0], max: [1, 1]}\n",
                                  "m.yaml");
  EXPECT_EQ(s.name, "scene");
  EXPECT_EQ(s.regions[0].name, "region0");
  EXPECT_EQ(s.materials[0].viscosity, 1.0e-6);
  const YAML::Node& u = s.used;
  EXPECT_EQ(u["name"].as<std::string>(), "scene");
  EXPECT_EQ(u["lattice_origin"][0].as<double>(), 0.0);
  EXPECT_EQ(u["body_force"][1].as<double>(), 0.0);
  EXPECT_EQ(u["output"]["every"].as<double>(), 0.0);
  EXPECT_EQ(u["output"]["fields"].size(), 0u);
  EXPECT_EQ(u["materials"]["w"]["density"].as<double>(), 1000.0);
  EXPECT_EQ(u["materials"]["w"]["viscosity"].as<double>(), 1.0e-6);
  EXPECT_EQ(u["regions"][0]["name"].as<std::string>(), "region0");
  EXPECT_EQ(u["regions"][0]["velocity"][0].as<double>(), 0.0);
  EXPECT_TRUE(u["probes"].IsSequence());
  EXPECT_TRUE(u["physics"].IsSequence());
}

TEST(SceneParse, UsedReparsesToTheSameScene) {
  const SceneSpec a = load_scene(kExample);
  YAML::Emitter e;
  e << a.used;
  const SceneSpec b = parse_scene(e.c_str(), "used.yaml");
  EXPECT_EQ(b.spacing, a.spacing);
  EXPECT_EQ(b.regions.size(), a.regions.size());
  EXPECT_EQ(b.materials[2].hardening, a.materials[2].hardening);
  EXPECT_EQ(b.regions[1].dummy_layers, a.regions[1].dummy_layers);
  EXPECT_EQ(b.physics.size(), a.physics.size());
}

TEST(SceneParse, PhysicsSections) {
  const SceneSpec s = load_scene(kExample);
  ASSERT_EQ(s.physics.size(), 3u);
  EXPECT_EQ(s.physics[0].name, "fluid");
  EXPECT_EQ(s.physics[0].key_path, "physics[0].fluid");
  EXPECT_EQ(s.physics[0].config["solver"].as<std::string>(), "cg_ic");
  EXPECT_EQ(s.physics[1].name, "solid");  // a bare name
  EXPECT_TRUE(s.physics[1].config.IsMap());
  EXPECT_EQ(s.physics[1].config.size(), 0u);
  EXPECT_EQ(s.physics[2].name, "coupling");  // a null config
  EXPECT_TRUE(s.physics[2].config.IsMap());
  EXPECT_GT(s.physics[0].loc.line, 0);
  // Reference semantics: a module filling a default updates `used`.
  YAML::Node cfg = s.physics[1].config;
  cfg["re"] = "3";
  EXPECT_EQ(s.used["physics"][1]["solid"]["re"].as<int>(), 3);
}

TEST(SceneParse, SetOverridesByIndexAndByName) {
  const SceneSpec s = load_scene(
      kExample, {"regions.0.max=[0.25, 0.3]", "regions.ball.radius=0.04", "time.end=0.2",
                 "materials.rubber.poisson=0.45", "physics.fluid.solver=cholmod",
                 "physics.solid.re=3.1", "output.fields=[pressure]", "name=renamed"});
  EXPECT_EQ(s.regions[0].max.x, 0.25);
  EXPECT_EQ(s.regions[0].max.y, 0.3);
  EXPECT_EQ(s.regions[2].radius, 0.04);
  EXPECT_EQ(s.time.end, 0.2);
  EXPECT_EQ(s.materials[1].poisson, 0.45);
  EXPECT_EQ(s.physics[0].config["solver"].as<std::string>(), "cholmod");
  EXPECT_EQ(s.physics[1].config["re"].as<double>(), 3.1);  // `- solid` became a map
  EXPECT_EQ(s.output.fields.size(), 1u);
  EXPECT_EQ(s.name, "renamed");
  EXPECT_EQ(s.used["regions"][2]["radius"].as<double>(), 0.04);
}

TEST(SceneParse, SetIsValidatedLikeTheFile) {
  // A misspelt key is created, then caught as unknown (at the enclosing map's line).
  EXPECT_EQ(error_of([] { load_scene(kExample, {"time.ende=0.2"}); }),
            kExample + ":13: time.ende: unknown key 'ende' (did you mean 'end'?); known keys "
                       "here: end, dt");
  EXPECT_NE(error_of([] { load_scene(kExample, {"spacing=-1"}); }).find("spacing: -1 m is out of range"),
            std::string::npos);
  const std::string m = error_of([] { load_scene(kExample, {"regions.colum.max=[1,2]"}); });
  EXPECT_NE(m.find("--set 'regions.colum.max=[1,2]': 'regions' has no item named 'colum' "
                   "(did you mean 'column'?)"),
            std::string::npos)
      << m;
  EXPECT_NE(error_of([] { load_scene(kExample, {"regions.9.max=[1,2]"}); }).find("has 4 items"),
            std::string::npos);
  EXPECT_NE(error_of([] { load_scene(kExample, {"foo"}); }).find("--set 'foo': expected key.path=value"),
            std::string::npos);
  EXPECT_NE(error_of([] { load_scene(kExample, {"=3"}); }).find("--set '=3'"), std::string::npos);
  EXPECT_NE(error_of([] { load_scene(kExample, {"a..b=3"}); }).find("empty part"), std::string::npos);
  EXPECT_NE(error_of([] { load_scene(kExample, {"spacing.x=3"}); }).find("'spacing' is a value"),
            std::string::npos);
  // A line probe between one point and itself (session 22: it sampled that point N times).
  EXPECT_NE(error_of([] { load_scene(kExample, {"probes.front.to=[0,0.005]"}); })
                .find("probes[1].to: is the same point as from; a line probe samples between two different points"),
            std::string::npos);
  EXPECT_NE(error_of([] { load_scene(kExample, {"time.end=[1"}); }).find("not valid YAML"),
            std::string::npos);
}

TEST(SceneLoad, FileErrors) {
  const std::string missing = "/nonexistent/dir/scene.yaml";
  EXPECT_EQ(error_of([&] { load_scene(missing); }),
            missing + ": cannot open the scene: no such file; check the path (relative paths "
                      "are from the current directory)");
  EXPECT_NE(error_of([] { load_scene(MPSFSI_TEST_DATA_DIR); }).find("is a directory"),
            std::string::npos);
  const auto dir = std::filesystem::temp_directory_path() / "mpsfsi_scene_parse_test";
  std::filesystem::create_directories(dir);
  const std::string empty = (dir / "empty.yaml").string();
  std::ofstream(empty).close();
  EXPECT_EQ(error_of([&] { load_scene(empty); }),
            empty + ":1: the scene is empty; expected a YAML map with at least 'spacing', "
                    "'domain' and 'time' (see docs/scene-format.md)");
  std::filesystem::remove_all(dir);
}

TEST(SceneParse, MinimalSceneHasNoRegionsOrPhysics) {
  const SceneSpec s = parse_scene(kMinimal, "m.yaml");
  EXPECT_TRUE(s.regions.empty());
  EXPECT_TRUE(s.physics.empty());
  EXPECT_EQ(s.file, "m.yaml");
}

}  // namespace
}  // namespace mpsfsi

namespace mpsfsi {
namespace {

// The example in docs/scene-format.md is the test scene, and builds the
// particle counts the document states.
TEST(SceneDocs, ExampleMatchesTheTestSceneAndItsCounts) {
  std::ifstream in(std::string(MPSFSI_SOURCE_DIR) + "/docs/scene-format.md");
  ASSERT_TRUE(in) << "docs/scene-format.md is missing";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::size_t a = doc.find("```yaml\n");
  ASSERT_NE(a, std::string::npos);
  const std::size_t b = doc.find("```\n", a + 8);
  const std::string block = doc.substr(a + 8, b - a - 8);
  std::ifstream f(kExample);
  std::stringstream fs;
  fs << f.rdbuf();
  EXPECT_NE(fs.str().find(block), std::string::npos) << "the docs example and " << kExample << " differ";
  const SceneSpec s = parse_scene(block, "docs/scene-format.md");
  ParticleStore store;
  build_particles(s, store);
  // The counts stated under the example, by hand: fluid 21 x 41 = 861; tank
  // wall ring 47 + 47 + 61 = 155, dummy rings (48 + 48 + 63) + (49 + 49 + 65) = 322;
  // disk r = 5 l0 about a lattice point: a^2 + b^2 <= 25 -> 81 points; wedge
  // (30,30)-(40,30)-(35,38) l0, rows from the base: 11+9+7+7+5+3+3+1+1 = 47; 81 + 47 = 128.
  EXPECT_EQ(store.count(Kind::fluid), 861u);
  EXPECT_EQ(store.count(Kind::wall), 155u);
  EXPECT_EQ(store.count(Kind::dummy), 322u);
  EXPECT_EQ(store.count(Kind::solid), 128u);
}

}  // namespace
}  // namespace mpsfsi
