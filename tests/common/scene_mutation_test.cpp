// Robustness: systematic mutations of a valid scene (a line deleted, the file
// cut short, a value replaced by a wrong one) must either load and build, or
// fail with a SceneError in the project's format; never another exception.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/scene/scene_spec.hpp"

namespace mpsfsi {
namespace {

std::vector<std::string> example_lines() {
  std::ifstream in(std::string(MPSFSI_TEST_DATA_DIR) + "/scenes/dam_break_example.yaml");
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// "" if the text loads and builds or fails with a well-formed SceneError;
// otherwise a description of what went wrong.
std::string outcome(const std::string& text) {
  static const std::regex format(R"(^m\.yaml(:[0-9]+)?: .+)");
  try {
    const SceneSpec s = parse_scene(text, "m.yaml");
    ParticleStore store;
    build_particles(s, store);
  } catch (const SceneError& e) {
    if (!std::regex_search(e.what(), format)) return std::string("badly formatted: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("raw exception: ") + e.what();
  }
  return "";
}

TEST(SceneMutation, DeletedLinesAndTruncations) {
  const auto lines = example_lines();
  ASSERT_GT(lines.size(), 50u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto del = lines;
    del.erase(del.begin() + static_cast<std::ptrdiff_t>(i));
    EXPECT_EQ(outcome(join(del)), "") << "line " << i + 1 << " deleted";
    const std::vector<std::string> cut(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(i));
    EXPECT_EQ(outcome(join(cut)), "") << "cut before line " << i + 1;
  }
}

TEST(SceneMutation, ValuesReplaced) {
  const auto lines = example_lines();
  const std::vector<std::string> bad = {"-1", "0", ".nan", "1e400", "abc", "[1, 2]", "{a: 1}", "", "[]",
                                        "[1, 2, 3]", "\"\""};
  const std::regex value(R"(^(\s*(- )?[A-Za-z_]+:)\s+([^#]+?)\s*(#.*)?$)");
  int mutated = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, value)) continue;
    for (const auto& b : bad) {
      auto v = lines;
      v[i] = m[1].str() + " " + b;
      EXPECT_EQ(outcome(join(v)), "") << "line " << i + 1 << " value -> '" << b << "'";
      ++mutated;
    }
  }
  EXPECT_GT(mutated, 400);  // most of the example's ~60 value lines times 11 replacements
}

}  // namespace
}  // namespace mpsfsi
