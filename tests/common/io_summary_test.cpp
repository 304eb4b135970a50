#include "common/io/summary.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace mpsfsi {
namespace {

namespace fs = std::filesystem;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

RunSummary example() {
  RunSummary s;
  s.scene = "dam \"break\"\n";
  s.version = "0.1.0";
  s.status = "finished";
  s.counts = {100, 20, 40, 7};
  s.steps = 1234;
  s.physical_time = 0.5;
  s.wall_time = std::numeric_limits<double>::quiet_NaN();
  s.threads = 2;
  s.phases = {{"neighbours", 0.25}, {"ppe", 1.5}};
  s.checks.push_back(Check::make("front", 1.02, 1.0, 0.05, true, "front position"));
  s.warnings = {"physics: 'a' \"b\"", "second"};
  s.events = {"solid: fracture at t_f = 1 s"};
  s.extra = {{"solver", "\"cg\""}, {"iterations", "[3,4]"}, {"missing", ""}};
  return s;
}

TEST(Summary, WritesFieldsEscapesStringsAndNullsNonFinite) {
  const std::string j = summary_json(example());
  EXPECT_TRUE(has(j, "\"scene\": \"dam \\\"break\\\"\\n\"")) << j;  // quote and newline escaped
  EXPECT_TRUE(has(j, "\"particles\": {\"fluid\": 100, \"wall\": 20, \"dummy\": 40, \"solid\": 7, \"total\": 167}")) << j;
  EXPECT_TRUE(has(j, "\"warnings\": [\"physics: 'a' \\\"b\\\"\", \"second\"],")) << j;
  EXPECT_TRUE(has(j, "\"events\": [\"solid: fracture at t_f = 1 s\"],")) << j;
  EXPECT_TRUE(has(j, "\"steps\": 1234,")) << j;
  EXPECT_TRUE(has(j, "\"physical_time\": 0.5,")) << j;
  EXPECT_TRUE(has(j, "\"wall_time\": null,")) << j;  // NaN -> null, never "nan"
  EXPECT_FALSE(has(j, "nan")) << j;
  EXPECT_TRUE(has(j, "\"phases\": {\"neighbours\": 0.25, \"ppe\": 1.5}")) << j;
  EXPECT_TRUE(has(j, "\"measured\": 1.02, \"reference\": 1, ")) << j;
  EXPECT_TRUE(has(j, "\"pass\": true")) << j;
  EXPECT_TRUE(has(j, "\"all_checks_pass\": true")) << j;
  EXPECT_TRUE(has(j, "\"solver\": \"cg\"")) << j;
  EXPECT_TRUE(has(j, "\"iterations\": [3,4]")) << j;
  EXPECT_TRUE(has(j, "\"missing\": null")) << j;
  EXPECT_EQ(j.front(), '{');
  EXPECT_EQ(j.substr(j.size() - 2), "}\n");
}

TEST(Summary, OneFailingCheckMakesAllChecksPassFalse) {
  RunSummary s = example();
  // Measured NaN: error NaN, fails, and its numbers are written as null.
  s.checks.push_back(Check::make("height", std::numeric_limits<double>::quiet_NaN(), 2.0, 0.1, false));
  const std::string j = summary_json(s);
  EXPECT_TRUE(has(j, "\"name\": \"height\", \"measured\": null, \"reference\": 2, \"error\": null")) << j;
  EXPECT_TRUE(has(j, "\"all_checks_pass\": false")) << j;
  RunSummary none;
  none.status = "finished";
  EXPECT_TRUE(has(summary_json(none), "\"all_checks_pass\": true"));  // vacuous: no checks
  none.status = "failed";  // a blow-up: no checks ran, and none passed
  EXPECT_TRUE(has(summary_json(none), "\"all_checks_pass\": false"));
  EXPECT_TRUE(has(summary_json(none), "\"checks\": [],"));
  EXPECT_TRUE(has(summary_json(none), "\"warnings\": [],"));
}

TEST(Summary, JsonStringEscapesControlCharacters) {
  EXPECT_EQ(json_string(std::string("a\\b\t\x01") + "\xc3\xa9"), "\"a\\\\b\\t\\u0001\xc3\xa9\"");
  EXPECT_EQ(json_number(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json_number(0.1), "0.1");  // shortest round trip
}

TEST(Summary, WritesTheFile) {
  const fs::path d = fs::temp_directory_path() / ("mpsfsi_io_summary_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  write_summary_json(d / "summary.json", example());
  std::ifstream in(d / "summary.json");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), summary_json(example()));
  fs::remove_all(d);
}

}  // namespace
}  // namespace mpsfsi
