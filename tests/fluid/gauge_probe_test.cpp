// The scene's `gauge` probe (common/io/probes.hpp) on a real run: the wave
// tank with a gauge probe at the wave check's gauge_x reads, step by step,
// what the check wrote to fluid_gauge.csv. Both read common/gauge.hpp, so
// this checks that the probe samples the state after each step, every step,
// and writes it without loss.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/driver.hpp"
#include "fluid/register_fluid.hpp"

namespace fs = std::filesystem;

namespace mpsfsi {
namespace {

// Column `col` of a CSV file after its header; empty cells as NaN.
std::vector<double> column(const fs::path& file, int col) {
  std::ifstream in(file);
  std::vector<double> v;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (int k = 0; k <= col; ++k) std::getline(ss, cell, ',');
    v.push_back(cell.empty() ? std::nan("") : std::stod(cell));
  }
  return v;
}

// (Named *Case: a case run, left out of the sanitizer build.)
TEST(GaugeProbeCase, ReadsWhatTheWaveChecksGaugeReads) {
  const fs::path dir = fs::temp_directory_path() / "mpsfsi_gauge_probe";
  fs::remove_all(dir);
  SceneSpec scene = load_scene(std::string(MPSFSI_SOURCE_DIR) + "/cases/wave_tank/scene.yaml",
                               {"time.end=0.2", "output.every=1"});
  ProbeSpec g;
  g.name = "gauge_1m";
  g.type = ProbeType::gauge;
  g.x = 1.0;  // the scene's gauge_x
  scene.probes.push_back(g);
  PhysicsRegistry reg;
  register_fluid(reg);
  RunOptions o;
  o.out_dir = dir;
  const RunOutcome r = run_scene(scene, reg, o);
  ASSERT_EQ(r.exit_code, kExitOk) << r.summary.message;
  const auto probe = column(dir / "probes" / "gauge_1m.csv", 1);
  const auto check = column(dir / "fluid_gauge.csv", 1);
  // The probe has a row at t = 0 too (before the first step); the check one per step.
  ASSERT_EQ(probe.size(), check.size() + 1);
  EXPECT_NEAR(probe[0], 0.145, 1e-12);  // the top row y = 0.14 m + l0/2: the still water level
  for (std::size_t k = 0; k < check.size(); ++k) EXPECT_EQ(probe[k + 1], check[k]) << "step " << k + 1;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mpsfsi
