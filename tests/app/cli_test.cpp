// End-to-end tests of the mpsfsi binary: a small scene of particles at rest is
// run, its .vtu read back with VTK's reader, and bad input is refused.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/progress.hpp"
#include "tests/app/run_binary.hpp"


namespace fs = std::filesystem;

namespace {

using mpsfsi::test::quote;
using mpsfsi::test::run_binary;
using mpsfsi::test::slurp;
using Result = mpsfsi::test::RunResult;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mpsfsi_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

// 11 x 6 = 66 fluid particles (rectangle [0,0.1] x [0,0.05] at 0.01 m, points
// on the boundary included) and a 4 x 4 = 16 solid block.
const char* kScene = R"(name: rest
spacing: 0.01
domain: {min: [-0.1, -0.1], max: [0.5, 0.5]}
time: {end: 0.01, dt: 0.001}
output: {every: 0.005}
materials:
  water: {type: fluid}
  rubber: {type: elastic, density: 1100, young: 1.0e6, poisson: 0.45}
regions:
  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.1, 0.05]}
  - {name: block, kind: solid, material: rubber, shape: rectangle, min: [0.3, 0.3], max: [0.33, 0.33]}
probes:
  - {name: corner, type: particle, field: position, particle: 0}
)";

TEST_F(Cli, RunsASceneAtRestAndWritesReadableVtu) {
  const auto scene = write("rest.yaml", kScene);
  const auto out = dir_ / "out";
  const Result r = run_binary("run " + scene.string() + " --out " + out.string() + " --threads 2");
  ASSERT_EQ(r.rc, 0) << r.output;
  // Frames at t = 0, 0.005, 0.01: three .vtu files and a .pvd that lists them.
  ASSERT_TRUE(fs::exists(out / "rest.pvd"));
  const std::string pvd = slurp(out / "rest.pvd");
  EXPECT_NE(pvd.find("vtk/rest_000002.vtu"), std::string::npos) << pvd;
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName((out / "vtk" / "rest_000002.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->GetNumberOfPoints(), 66 + 16);  // counted by hand above
  EXPECT_EQ(g->GetNumberOfCells(), 66 + 16);
  vtkPointData* pd = g->GetPointData();
  for (const char* f : {"kind", "id", "velocity", "region", "material"})
    EXPECT_NE(pd->GetArray(f), nullptr) << "field " << f << " missing";
  ASSERT_NE(pd->GetArray("kind"), nullptr);
  int solids = 0;
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) solids += pd->GetArray("kind")->GetTuple1(i) == 3;
  EXPECT_EQ(solids, 16);
  // At rest: every velocity is exactly zero.
  ASSERT_NE(pd->GetArray("velocity"), nullptr);
  EXPECT_EQ(pd->GetArray("velocity")->GetNumberOfComponents(), 3);
  double vmax = 0;
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) vmax = std::max(vmax, std::abs(pd->GetArray("velocity")->GetTuple3(i)[0]));
  EXPECT_EQ(vmax, 0.0);

  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"finished\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"fluid\": 66"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"solid\": 16"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"steps\": 10"), std::string::npos) << summary;  // 0.01 / 0.001
  EXPECT_TRUE(fs::exists(out / "scene.used.yaml"));
  EXPECT_TRUE(fs::exists(out / "probes" / "corner.csv"));

  // A second run into the same directory is refused without --overwrite.
  const Result again = run_binary("run " + scene.string() + " --out " + out.string());
  EXPECT_EQ(again.rc, 2) << again.output;
  EXPECT_NE(again.output.find("--overwrite"), std::string::npos) << again.output;
  const Result over = run_binary("run " + scene.string() + " --out " + out.string() + " --overwrite -q");
  EXPECT_EQ(over.rc, 0) << over.output;
}

TEST_F(Cli, SetOverridesAnyKey) {
  const auto scene = write("rest.yaml", kScene);
  // spacing 0.005: the rectangle [0,0.1] x [0,0.05] has 21 x 11 = 231 points,
  // the block [0.3,0.33]^2 has 7 x 7 = 49.
  const Result r = run_binary("check " + scene.string() + " --set spacing=0.005");
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("fluid 231"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("solid 49"), std::string::npos) << r.output;
  const Result m = run_binary("check " + scene.string() + " --set materials.rubber.poisson=0.5");
  EXPECT_EQ(m.rc, 2) << m.output;
  EXPECT_NE(m.output.find("poisson"), std::string::npos) << m.output;
}

TEST_F(Cli, BadSceneIsRefusedWithFileLineAndNothingWritten) {
  std::string text = kScene;
  text.replace(text.find("spacing: 0.01"), 13, "spacing: -0.01");
  const auto scene = write("bad.yaml", text);
  const auto out = dir_ / "out";
  const Result r = run_binary("run " + scene.string() + " --out " + out.string());
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:2:"), std::string::npos) << r.output;  // spacing is on line 2
  EXPECT_NE(r.output.find("spacing"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a refused scene must not create its output directory";
}

TEST_F(Cli, UnknownPhysicsAndMissingFile) {
  std::string text = kScene;
  text += "physics:\n  - plasma: {}\n";
  const auto scene = write("plasma.yaml", text);
  const Result r = run_binary("check " + scene.string());
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("plasma"), std::string::npos) << r.output;
  const Result m = run_binary("check " + (dir_ / "nope.yaml").string());
  EXPECT_EQ(m.rc, 2) << m.output;
  EXPECT_NE(m.output.find("nope.yaml"), std::string::npos) << m.output;
}

// A scene that runs but not as its author may mean (scene_warnings): the
// warning is printed by check and run, and listed in summary.json. The
// coupling module the scene format names is refused with what to do.
TEST_F(Cli, UncoupledFluidAndSolidAreWarnedAboutAndCouplingIsNotBuiltYet) {
  std::string text = kScene;
  text += "physics:\n  - fluid: {}\n  - solid:\n      scheme: newmark\n      boundaries:\n"
          "        - {type: fixed, box: {min: [0.29, 0.29], max: [0.34, 0.305]}}\n";
  const auto scene = write("fsi.yaml", text);
  const std::string warning = "'fluid' and 'solid' run uncoupled";
  const Result c = run_binary("check " + scene.string());
  EXPECT_EQ(c.rc, 0) << c.output;
  EXPECT_NE(c.output.find("warning    physics: " + warning), std::string::npos) << c.output;
  const Result r = run_binary("run " + scene.string() + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("mpsfsi: warning: physics: " + warning), std::string::npos) << r.output;
  const std::string summary = slurp(dir_ / "out" / "summary.json");
  EXPECT_NE(summary.find("\"warnings\": [\"physics: " + warning), std::string::npos) << summary;

  const auto coupled = write("coupled.yaml", text + "  - coupling:\n");
  const Result k = run_binary("check " + coupled.string());
  EXPECT_EQ(k.rc, 2) << k.output;
  EXPECT_NE(k.output.find("unknown physics 'coupling'"), std::string::npos) << k.output;
  EXPECT_NE(k.output.find("the fluid-structure coupling is not built yet: leave it out"), std::string::npos)
      << k.output;
}

// A module's own warnings (a key of a mode it does not run, Physics::warnings) go the same
// way: printed by check and run, and in summary.json.
TEST_F(Cli, AKeyOfAModeNotRunIsWarnedAbout) {
  const auto scene = write("mixed.yaml", std::string(kScene) + "physics:\n  - fluid: {source: mixed, relaxation: 0.3}\n");
  const std::string warning = "physics[0].fluid.relaxation (" + scene.string() +
                              ":15) is not used: it applies only with source: classic";
  const Result c = run_binary("check " + scene.string());
  EXPECT_EQ(c.rc, 0) << c.output;
  EXPECT_NE(c.output.find("warning    " + warning), std::string::npos) << c.output;
  const Result r = run_binary("run " + scene.string() + " --out " + (dir_ / "mixed").string() + " --set time.end=0.002");
  EXPECT_NE(r.output.find("mpsfsi: warning: " + warning), std::string::npos) << r.output;
  EXPECT_NE(slurp(dir_ / "mixed" / "summary.json").find(warning), std::string::npos);
}

// scene.used.yaml is a scene that runs again, from wherever the output folder is: a
// check's reference file, named relative to the case's scene, is written there as an
// absolute path (SceneReader::get_file). Before, the tensile plate's scene.used.yaml
// named '../../../shared/refdata/...' relative to the output folder and was refused.
TEST_F(Cli, UsedSceneOfACaseWithAReferenceFileRunsAgainFromTheOutputFolder) {
  const std::string scene = quote(std::string(MPSFSI_SOURCE_DIR) + "/cases/tensile_plate/scene.yaml");
  const fs::path out = dir_ / "first";
  const Result r = run_binary("run " + scene + " -q --out " + quote(out.string()));
  ASSERT_EQ(r.rc, 0) << r.output;
  const std::string used = slurp(out / "scene.used.yaml");
  const auto at = used.find("fe_reference: {file: ");
  ASSERT_NE(at, std::string::npos) << used;
  EXPECT_EQ(used.compare(at + 21, 1, "/"), 0) << "the reference is not an absolute path: " << used.substr(at, 80);
  const Result again = run_binary("run " + quote((out / "scene.used.yaml").string()) + " -q --out " +
                                  quote((dir_ / "again").string()));
  EXPECT_EQ(again.rc, 0) << again.output;
  // The check ran against the file again (17 reference points on x = 32).
  EXPECT_NE(slurp(dir_ / "again" / "summary.json").find("(17 reference points"), std::string::npos);
}

// A probe of a field that no module of the run registers (here 'force': the fluid registers
// 'fluid_force') is the scene's error: check and run refuse it with exit 2, the probe's
// file:line and the fields there are, and run writes nothing. Before, check passed it and
// run stopped at the first sample as an "internal error" (exit 1) with frames written.
TEST_F(Cli, ProbeOfAFieldTheRunLacksIsRefusedBeforeAnythingRuns) {
  const auto scene = write("probe.yaml", std::string(kScene) +
                                             "  - {name: f, type: body, field: force, region: water}\n"
                                             "physics:\n  - fluid: {}\n");
  const std::string where = scene.string() + ":14: probes[1].field: no particle field 'force' in this run";
  const Result c = run_binary("check " + scene.string());
  EXPECT_EQ(c.rc, 2) << c.output;
  EXPECT_NE(c.output.find(where), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("fluid_force"), std::string::npos) << c.output;  // the fields there are
  const fs::path out = dir_ / "out";
  const Result r = run_binary("run " + scene.string() + " --out " + out.string());
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find(where), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));

  // A check of the y component of a scalar probe: refused the same way (it measured NaN
  // at the end of the run before).
  const auto scalar = write("scalar.yaml", std::string(kScene) +
                                               "  - {name: p, type: point, field: pressure, at: [0.05, 0.01]}\n"
                                               "checks:\n  - {name: c, probe: p, component: 1, reference: 1, "
                                               "tolerance: 0.1}\nphysics:\n  - fluid: {}\n");
  const Result y = run_binary("check " + scalar.string());
  EXPECT_EQ(y.rc, 2) << y.output;
  EXPECT_NE(y.output.find(scalar.string() + ":16: checks[0].component: component 1 (y) does not exist: probe 'p' "
                                            "samples the field 'pressure', which has one component"),
            std::string::npos)
      << y.output;
}

TEST_F(Cli, VersionHelpAndUsageErrors) {
  const Result v = run_binary("--version");
  EXPECT_EQ(v.rc, 0);
  EXPECT_NE(v.output.find(MPSFSI_VERSION), std::string::npos) << v.output;
  const Result h = run_binary("--help");
  EXPECT_EQ(h.rc, 0);
  EXPECT_NE(h.output.find("run"), std::string::npos);
  EXPECT_NE(h.output.find("Exit codes"), std::string::npos);
  const Result u = run_binary("run");  // no scene, no --out
  EXPECT_EQ(u.rc, 2) << u.output;
  const Result t = run_binary("run x.yaml --out y --threads 0");
  EXPECT_EQ(t.rc, 2) << t.output;
  // Interval options: a finite number >= 0, said in a line (the range check printed
  // its bound, 1.8e308, in full, and let nan through).
  for (const char* bad : {"--checkpoint-every -1", "--max-courant nan", "--max-courant 1x"}) {
    const Result r = run_binary(std::string("run x.yaml --out y ") + bad);
    EXPECT_EQ(r.rc, 2) << bad << ": " << r.output;
    EXPECT_TRUE(r.output.find("must be a finite number >= 0") != std::string::npos ||
                r.output.find("is not a number") != std::string::npos)
        << bad << ": " << r.output;
    EXPECT_EQ(r.output.find("179769"), std::string::npos) << r.output;
  }
}

TEST(Progress, LineShowsTimeRateAndEta) {
  const mpsfsi::ProgressInfo p{0.25, 1.0, 100, 2.0};
  const std::string s = mpsfsi::ProgressReporter::line(p, true);
  EXPECT_NE(s.find("25.0%"), std::string::npos) << s;
  EXPECT_NE(s.find("50.0 steps/s"), std::string::npos) << s;  // 100 steps in 2 s
  EXPECT_NE(s.find("ETA 00:06"), std::string::npos) << s;     // 2 s for 25 %: 6 s left
  EXPECT_NE(s.find("[#######."), std::string::npos) << s;     // 30 * 0.25 = 7 marks
}

}  // namespace
