// The malformed-scene corpus: every tests/data/bad_scenes/*.yaml must be
// rejected with a SceneError that names the file, the line and the expected
// reason. Each file starts with comment lines:
//   # expect: <substring of the message>
//   # line: <N>      the message contains "<file>:<N>:"; 0 = a --set error, which
//                    has no line in the file: "<file>: --set ..."
//   # set: <override> (any number) passed as --set to load_scene
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/scene/scene_spec.hpp"

namespace mpsfsi {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> corpus_files() {
  std::vector<std::string> out;
  const fs::path dir = fs::path(MPSFSI_TEST_DATA_DIR) / "bad_scenes";
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

struct Header {
  std::string expect;
  int line = -1;
  std::vector<std::string> sets;
};

Header read_header(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  Header h;
  std::string l;
  while (std::getline(in, l) && l.rfind("# ", 0) == 0) {
    if (l.rfind("# expect: ", 0) == 0) h.expect = l.substr(10);
    else if (l.rfind("# line: ", 0) == 0) h.line = std::stoi(l.substr(8));
    else if (l.rfind("# set: ", 0) == 0) h.sets.push_back(l.substr(7));
  }
  return h;
}

class BadSceneTest : public ::testing::TestWithParam<std::string> {};

TEST_P(BadSceneTest, IsRejectedWithFileLineAndReason) {
  const fs::path p = fs::path(MPSFSI_TEST_DATA_DIR) / "bad_scenes" / GetParam();
  const Header h = read_header(p);
  ASSERT_FALSE(h.expect.empty()) << p << ": first line must be '# expect: ...'";
  ASSERT_GE(h.line, 0) << p << ": needs a '# line: N' comment";
  std::string msg;
  try {
    const SceneSpec s = load_scene(p.string(), h.sets);
    ParticleStore store;
    build_particles(s, store);  // the build errors: overlap, outside the domain, ...
  } catch (const SceneError& e) {
    msg = e.what();
  }
  ASSERT_FALSE(msg.empty()) << p << " was accepted";
  const std::string where =
      h.line > 0 ? p.string() + ":" + std::to_string(h.line) + ": " : p.string() + ": --set '";
  EXPECT_EQ(msg.rfind(where, 0), 0u) << "message should start with '" << where << "': " << msg;
  EXPECT_NE(msg.find(h.expect), std::string::npos) << "expected '" << h.expect << "' in: " << msg;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadSceneTest, ::testing::ValuesIn(corpus_files()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param.substr(0, i.param.size() - 5);
                           std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
                           return n;
                         });

TEST(BadSceneCorpus, HasAtLeastFortyFiles) {
  EXPECT_GE(corpus_files().size(), 40u);  // the project's minimum for this corpus
}

}  // namespace
}  // namespace mpsfsi
