// SceneReader: typed getters, defaults written into the node, bounds and the
// message format "file:line: key.path: what; expected ...".
#include "common/scene/scene_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/scene/suggest.hpp"

namespace mpsfsi {
namespace {

// Runs f and returns the SceneError message ("" if nothing was thrown).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

SceneReader reader(const std::string& text, const std::string& path = "") {
  return SceneReader(YAML::Load(text), "t.yaml", path);
}

TEST(SceneBounds, ContainsAndDescribe) {
  EXPECT_TRUE(Bounds::positive().contains(1e-300));
  EXPECT_FALSE(Bounds::positive().contains(0.0));
  EXPECT_TRUE(Bounds::non_negative().contains(0.0));
  EXPECT_FALSE(Bounds::half_open(0.0, 0.5).contains(0.5));
  EXPECT_TRUE(Bounds::half_open(0.0, 0.5).contains(0.0));
  EXPECT_FALSE(Bounds::any().contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(Bounds::any().contains(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(Bounds::positive().describe(), "a number in (0, inf)");
  EXPECT_EQ(Bounds::half_open(0.0, 0.5).describe(), "a number in [0, 0.5)");
}

TEST(SceneReader, ReadsTypedValues) {
  SceneReader r = reader("a: 0.25\nn: 7\nb: yes\ns: hello\nv: [1, -2.5]\nl: [[0,0],[1,0],[0,1]]\n"
                         "d: [1, 2, 3]\nnames: [x, y]\n");
  // Exact: these decimal literals parse to the same doubles as the C++ literals.
  EXPECT_EQ(r.get_double("a", std::nullopt), 0.25);
  EXPECT_EQ(r.get_int("n", std::nullopt), 7);
  EXPECT_TRUE(r.get_bool("b", std::nullopt));
  EXPECT_EQ(r.get_string("s", std::nullopt), "hello");
  const Vec2 v = r.get_vec2("v", std::nullopt);
  EXPECT_EQ(v.x, 1.0);
  EXPECT_EQ(v.y, -2.5);
  EXPECT_EQ(r.get_vec2_list("l", 3).size(), 3u);
  EXPECT_EQ(r.get_double_list("d", std::nullopt).size(), 3u);
  EXPECT_EQ(r.get_string_list("names", std::nullopt).at(1), "y");
  EXPECT_NO_THROW(r.finish());
}

// YAML 1.1's boolean words in each of their three cases ("on" was taken, "On" refused).
TEST(SceneReader, BooleanWordsInEachCase) {
  for (const char* t : {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"}) {
    SceneReader r = reader(std::string("b: ") + t + "\n");
    EXPECT_TRUE(r.get_bool("b", std::nullopt)) << t;
  }
  for (const char* f : {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"}) {
    SceneReader r = reader(std::string("b: ") + f + "\n");
    EXPECT_FALSE(r.get_bool("b", std::nullopt)) << f;
  }
  for (const char* bad : {"oN", "1", "y", "tRUE"}) {
    SceneReader r = reader(std::string("b: ") + bad + "\n");
    EXPECT_THROW(r.get_bool("b", std::nullopt), SceneError) << bad;
  }
}

TEST(SceneReader, DefaultsAreWrittenIntoTheNode) {
  YAML::Node n = YAML::Load("x: 1\n");
  SceneReader r(n, "t.yaml", "");
  EXPECT_EQ(r.get_double("rho", 1000.0), 1000.0);
  EXPECT_EQ(r.get_vec2("g", Vec2{0.0, -9.81}).y, -9.81);
  EXPECT_EQ(r.get_int("layers", 2), 2);
  EXPECT_EQ(r.get_string("solver", std::string("cg")), "cg");
  r.consume("x");
  r.finish();
  // The node is now "the scene as used": defaults present, reading them back
  // gives the same doubles (shortest round-trip formatting).
  ASSERT_TRUE(n["rho"].IsDefined());
  EXPECT_EQ(n["rho"].as<double>(), 1000.0);
  EXPECT_EQ(n["g"][1].as<double>(), -9.81);
  EXPECT_EQ(n["layers"].as<int>(), 2);
  EXPECT_EQ(n["solver"].as<std::string>(), "cg");
}

TEST(SceneReader, NullNodeBecomesEmptyMapInPlace) {
  YAML::Node root = YAML::Load("fluid:\n");
  SceneReader r(root["fluid"], "t.yaml", "physics[0].fluid");
  EXPECT_EQ(r.get_double("re", 2.1), 2.1);
  EXPECT_TRUE(root["fluid"].IsMap());
  EXPECT_EQ(root["fluid"]["re"].as<double>(), 2.1);
}

TEST(SceneReader, MessagesHaveFileLineAndKeyPath) {
  SceneReader r = reader("a: 1\nb: -3\nc: abc\nd: .nan\ne: 1e400\nf: [1, 2, 3]\ng: 2.5\n", "sec");
  EXPECT_EQ(error_of([&] { r.get_double("b", std::nullopt, Bounds::positive(), "m"); }),
            "t.yaml:2: sec.b: -3 m is out of range; expected a number in (0, inf) m");
  EXPECT_EQ(error_of([&] { r.get_double("c", std::nullopt); }),
            "t.yaml:3: sec.c: 'abc' is not a number; expected a finite number");
  EXPECT_NE(error_of([&] { r.get_double("d", std::nullopt); }).find("t.yaml:4: sec.d: '.nan' is not a finite"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.get_double("e", std::nullopt); }).find("t.yaml:5: sec.e: '1e400' is too large"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.get_vec2("f", std::nullopt); }).find("t.yaml:6: sec.f: expected [x, y]"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r.get_int("g", std::nullopt); }).find("t.yaml:7: sec.g: '2.5' is not an integer"),
            std::string::npos);
}

TEST(SceneReader, MissingRequiredKeyPointsAtTheEnclosingMap) {
  YAML::Node root = YAML::Load("# comment\nname: x\ntime:\n  end: 1\n");
  SceneReader top(root, "s.yaml", "");
  SceneReader t = top.child("time", true);
  EXPECT_EQ(error_of([&] { t.get_double("dt", std::nullopt, Bounds::positive(), "s"); }),
            "s.yaml:4: time.dt: required key 'dt' is missing; expected a number in (0, inf) s");
  EXPECT_EQ(error_of([&] { top.child("domain", true); }),
            "s.yaml:2: domain: required key 'domain' is missing; expected a map of keys");
}

TEST(SceneReader, UnknownKeyListsKnownKeysAndSuggests) {
  SceneReader r = reader("spacing: 0.1\nspasing: 2\n");
  r.get_double("spacing", std::nullopt);
  r.get_string("name", std::string("scene"));
  EXPECT_EQ(error_of([&] { r.finish(); }),
            "t.yaml:2: spasing: unknown key 'spasing' (did you mean 'spacing'?); known keys "
            "here: spacing, name");
  SceneReader far = reader("zzzzzz: 1\n");
  far.get_double("spacing", 1.0);
  const std::string m = error_of([&] { far.finish(); });
  EXPECT_NE(m.find("unknown key 'zzzzzz'; known keys here: spacing"), std::string::npos) << m;
}

TEST(SceneReader, AllowedStringsSuggest) {
  SceneReader r = reader("type: fluld\n");
  EXPECT_EQ(error_of([&] { r.get_string("type", std::nullopt, {"fluid", "elastic"}); }),
            "t.yaml:1: type: 'fluld' is not allowed (did you mean 'fluid'?); expected one of: "
            "fluid, elastic");
}

TEST(SceneReader, NotAMap) {
  EXPECT_NE(error_of([] { reader("- 1\n- 2\n", "physics[0].fluid"); })
                .find("t.yaml:1: physics[0].fluid: expected a map"),
            std::string::npos);
}

// get_file: relative to the scene file's folder, must exist, and the node keeps the
// absolute path (what scene.used.yaml writes, so a run from the output folder finds it).
TEST(SceneReader, FileIsResolvedAgainstTheSceneAndWrittenBackAbsolute) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mpsfsi_get_file";
  std::filesystem::create_directories(dir / "data");
  std::ofstream(dir / "data" / "curve.csv") << "x,y\n0,0\n1,1\n";
  SceneReader r(YAML::Load("reference: data/curve.csv\nmissing: data/nope.csv\n"), (dir / "scene.yaml").string(), "");
  const std::string f = r.get_file("reference", "a CSV 'x,y'");
  EXPECT_EQ(std::filesystem::path(f), (dir / "data" / "curve.csv").lexically_normal());
  EXPECT_EQ(r.node()["reference"].as<std::string>(), f);
  const std::string m = error_of([&] { r.get_file("missing", "a CSV 'x,y'"); });
  EXPECT_NE(m.find("missing: file '" + (dir / "data" / "nope.csv").string() +
                   "' does not exist or is not a file; give a CSV 'x,y'"),
            std::string::npos)
      << m;
  EXPECT_NE(error_of([&] { r.get_file("data", "a CSV"); }).find("required key 'data' is missing"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(SceneSuggest, EditDistance) {
  EXPECT_EQ(edit_distance("spacing", "spasing"), 1);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);  // the textbook example
  EXPECT_EQ(closest_name("sapcing", {"spacing", "domain"}), "spacing");  // a swap = 2 edits
  EXPECT_EQ(closest_name("xyz", {"spacing", "domain"}), "");
}

}  // namespace
}  // namespace mpsfsi
