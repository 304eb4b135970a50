// Reliability of the mpsfsi binary (issue 5): every malformed scene refused
// with exit 2, one message naming file:line and no output directory; restart
// and thread-count determinism of the real fluid and solid cases; unwritable
// and full outputs end in a clear error and no truncated file.
#include <gtest/gtest.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fluid/ppe_hypre.hpp"
#include "tests/app/run_binary.hpp"

namespace fs = std::filesystem;

namespace {

using mpsfsi::test::quote;
using mpsfsi::test::run_binary;
using mpsfsi::test::slurp;
using Result = mpsfsi::test::RunResult;

fs::path fresh_dir_path(const std::string& name) {
  std::error_code ec;
  const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
  return base / ("mpsfsi_relcli_" + name);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fresh_dir_path(name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The result files (vtk/*.vtu, *.pvd, *.csv) whose bytes differ between two runs.
std::vector<std::string> differing(const fs::path& a, const fs::path& b, std::size_t* compared) {
  std::vector<std::string> diff;
  *compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), a).string();
    const std::string ext = e.path().extension().string();
    if (rel.starts_with(".") || rel.starts_with("checkpoint") || (ext != ".vtu" && ext != ".pvd" && ext != ".csv"))
      continue;
    ++*compared;
    if (slurp(e.path()) != slurp(b / rel)) diff.push_back(rel);
  }
  std::sort(diff.begin(), diff.end());
  return diff;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// --- bad input -------------------------------------------------------------

struct Header {
  int line = -1;
  std::vector<std::string> sets;
};
Header read_header(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  Header h;
  std::string l;
  while (std::getline(in, l) && l.rfind("# ", 0) == 0) {
    if (l.rfind("# line: ", 0) == 0) h.line = std::stoi(l.substr(8));
    else if (l.rfind("# set: ", 0) == 0) h.sets.push_back(l.substr(7));
  }
  return h;
}

TEST(ReliabilityCli, EveryBadSceneExits2WithOneMessageAndWritesNothing) {
  const fs::path corpus = fs::path(MPSFSI_TEST_DATA_DIR) / "bad_scenes";
  const fs::path dir = fresh_dir("bad");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(corpus))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 40u);  // the issue's minimum corpus size
  for (const fs::path& f : files) {
    const Header h = read_header(f);
    const fs::path out = dir / f.stem();
    std::string args = "run " + quote(f.string()) + " --out " + quote(out.string()) + " -q";
    for (const auto& s : h.sets) args += " --set " + quote(s);
    const Result r = run_binary(args);
    EXPECT_EQ(r.rc, 2) << f << ":\n" << r.output;
    // One message: one line, "mpsfsi: FILE:LINE: ..." (or "FILE: --set ..." for a bad --set).
    const auto lines = std::count(r.output.begin(), r.output.end(), '\n');
    EXPECT_EQ(lines, 1) << f << ":\n" << r.output;
    const std::string where =
        "mpsfsi: " + f.string() + (h.line > 0 ? ":" + std::to_string(h.line) + ": " : std::string(": --set"));
    EXPECT_EQ(r.output.rfind(where, 0), 0u) << "expected '" << where << "...', got: " << r.output;
    EXPECT_FALSE(fs::exists(out)) << f << ": an output directory was created";
  }
  fs::remove_all(dir);
}

// --- restart and determinism of the real cases -----------------------------

struct Case {
  const char* name;
  const char* scene;
  const char* sets;        // short run
  const char* checkpoint;  // interval, s
  bool needs_hypre = false;
};
const Case kCases[] = {
    {"hydrostatic", "cases/hydrostatic/scene.yaml", "--set time.end=0.03 --set output.every=0.005", "0.01"},
    {"viscoplastic_bar", "cases/viscoplastic_bar/scene.yaml", "--set output.every=0.1", "0.5"},
    // The README's default scene (a fluid with a pressure probe): its probe CSV is compared too.
    {"default", "cases/default/scene.yaml", "--set time.end=0.03 --set output.every=0.01", "0.01"},
    // Its scene names a reference file by a relative path: the restart reads it from scene.used.yaml.
    {"dam_break", "cases/dam_break/scene.yaml", "--set time.end=0.03 --set output.every=0.01", "0.01"},
    // amg_hypre keeping its hierarchy between steps: the hierarchy is in the
    // checkpoint (fluid/amg_state.hpp) and does not depend on the threads.
    {"dam_break_kept_amg", "cases/dam_break/scene.yaml",
     "--set time.end=0.03 --set output.every=0.01 --set physics.0.fluid.solver=amg_hypre "
     "--set physics.0.fluid.amg_setup_every=1000",
     "0.01", true},
};

void skip_without_hypre(const Case& c) {
  if (c.needs_hypre && !mpsfsi::hypre_ppe_available())
    GTEST_SKIP() << "built without hypre (libhypre-dev not found by CMake, or a sanitizer build)";
}

class RealCase : public ::testing::TestWithParam<Case> {};

TEST_P(RealCase, OneAndTwoThreadsGiveTheSameBytes) {
  const Case c = GetParam();
  skip_without_hypre(c);
  if (testing::Test::IsSkipped()) return;
  const fs::path dir = fresh_dir(std::string("threads_") + c.name);
  const std::string scene = quote(std::string(MPSFSI_SOURCE_DIR) + "/" + c.scene);
  for (int t : {1, 2}) {
    const Result r = run_binary("run " + scene + " " + c.sets + " -q --threads " + std::to_string(t) + " --out " +
                        quote((dir / std::to_string(t)).string()));
    ASSERT_TRUE(r.rc == 0 || r.rc == 3) << r.output;  // a failing physics check is not this test's concern
  }
  std::size_t n = 0;
  const auto diff = differing(dir / "1", dir / "2", &n);
  EXPECT_GE(n, 3u);  // frames were written and compared
  EXPECT_TRUE(diff.empty()) << "differ between 1 and 2 threads: " << join(diff);
  fs::remove_all(dir);
}

TEST_P(RealCase, RestartFromTheLastCheckpointGivesTheSameBytes) {
  const Case c = GetParam();
  skip_without_hypre(c);
  if (testing::Test::IsSkipped()) return;
  const fs::path dir = fresh_dir(std::string("restart_") + c.name);
  const std::string scene = quote(std::string(MPSFSI_SOURCE_DIR) + "/" + c.scene);
  const Result r = run_binary("run " + scene + " " + c.sets + " -q --checkpoint-every " + c.checkpoint + " --out " +
                      quote((dir / "a").string()));
  ASSERT_TRUE(r.rc == 0) << r.output;
  ASSERT_TRUE(fs::exists(dir / "a" / "checkpoint" / "state.ckpt"));
  fs::copy(dir / "a", dir / "b", fs::copy_options::recursive);
  // Continue the copy from its latest checkpoint, with the run's own scene.used.yaml.
  const Result again = run_binary("run -q --restart " + quote((dir / "b").string()));
  ASSERT_EQ(again.rc, 0) << again.output;
  std::size_t n = 0;
  const auto diff = differing(dir / "a", dir / "b", &n);
  EXPECT_GE(n, 3u);
  // Every module saves what it keeps outside the particle fields
  // (Physics::save_state), so every result file is byte-identical.
  EXPECT_TRUE(diff.empty()) << diff.size() << " of " << n << " result files differ after the restart: "
                            << join(diff);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, RealCase, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

// --- output safety -----------------------------------------------------------

const char* kScene = R"(name: big
spacing: 0.005
domain: {min: [-0.1, -0.1], max: [0.6, 0.6]}
time: {end: 0.002, dt: 0.001}
materials:
  water: {type: fluid}
regions:
  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.5, 0.5]}
)";

TEST(ReliabilityCli, UnwritableOutputIsAClearErrorNotACrash) {
  const fs::path dir = fresh_dir("unwritable");
  const fs::path scene = dir / "big.yaml";
  std::ofstream(scene) << kScene;
  // /proc refuses new directories even for root (chmod would not stop root).
  Result r = run_binary("run " + quote(scene.string()) + " -q --out /proc/mpsfsi_out");
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("mpsfsi: cannot create directory '/proc/mpsfsi_out'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;  // the fix names the option
  // A file where a directory is expected.
  std::ofstream(dir / "file") << "x";
  r = run_binary("run " + quote(scene.string()) + " -q --out " + quote((dir / "file" / "out").string()));
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("Not a directory"), std::string::npos) << r.output;
  r = run_binary("run " + quote(scene.string()) + " -q --out " + quote((dir / "file").string()));
  EXPECT_EQ(r.rc, 2) << r.output;  // a usage error: --out names a file
  EXPECT_NE(r.output.find("is not a directory"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(ReliabilityCli, RestartWithoutCheckpointOrWithOverwriteIsAUsageError) {
  const fs::path dir = fresh_dir("restart_usage");
  const fs::path scene = dir / "big.yaml", out = dir / "out";
  std::ofstream(scene) << kScene;
  ASSERT_EQ(run_binary("run " + quote(scene.string()) + " -q --out " + quote(out.string())).rc, 0);
  Result r = run_binary("run -q --restart " + quote(out.string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("cannot restart: no usable checkpoint in"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--checkpoint-every"), std::string::npos) << r.output;  // the fix
  r = run_binary("run -q --overwrite --restart " + quote(out.string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  r = run_binary("run -q --restart " + quote((dir / "nowhere").string()));
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("is not a run directory"), std::string::npos) << r.output;
  r = run_binary("run -q " + quote(scene.string()));  // neither --out nor --restart
  EXPECT_EQ(r.rc, 2) << r.output;
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// A full disk, simulated with a file-size limit (ulimit -f: 64 blocks of 512 bytes in sh; SIGXFSZ ignored so
// that write() fails with EFBIG as it fails with ENOSPC on a full disk): the
// first frame (~2 MB for 10201 particles) cannot be written.
TEST(ReliabilityCli, FullDiskIsAClearErrorAndLeavesNoTruncatedFile) {
  const fs::path dir = fresh_dir("full");
  const fs::path scene = dir / "big.yaml", out = dir / "out";
  std::ofstream(scene) << kScene;
  const Result r = run_binary("run " + quote(scene.string()) + " -q --out " + quote(out.string()), "trap '' XFSZ; ulimit -f 64;");
  const fs::path frame = out / "vtk" / "big_000000.vtu";
  // VTK's writer returns 1 for a file it could not finish (EFBIG); the VTU
  // writer must catch that (closing-tag check) and not rename the frame.
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("mpsfsi: cannot write '" + (out / "vtk" / "big_000000.vtu").string() + "'"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  // said once, by mpsfsi: not also in VTK's own error block (silence_vtk_messages)
  EXPECT_EQ(r.output.find("vtkExecutive"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("ERR|"), std::string::npos) << r.output;
  // No file under a final name is truncated: the frame does not exist at all,
  // and no temporary is left behind.
  EXPECT_FALSE(fs::exists(frame));
  std::size_t temps = 0;
  for (const auto& e : fs::recursive_directory_iterator(out))
    temps += e.path().filename().string().find(".tmp-") != std::string::npos ? 1 : 0;
  EXPECT_EQ(temps, 0u);
  // Without the limit the same run writes a complete, readable frame.
  const Result ok = run_binary("run " + quote(scene.string()) + " -q --overwrite --out " + quote(out.string()));
  ASSERT_EQ(ok.rc, 0) << ok.output;
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName((out / "vtk" / "big_000000.vtu").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 101 * 101);  // 0..0.5 at 0.005 m, ends included
  fs::remove_all(dir);
}

// A real full disk (ENOSPC): a 64 KiB tmpfs mounted for the test (needs root
// and a kernel that lets us mount; otherwise skipped with the reason). The
// first frame (~2 MB) cannot fit.
struct TmpfsMount {
  fs::path dir;
  bool mounted = false;
  std::string why;  // why it could not be mounted
  explicit TmpfsMount(const fs::path& d) : dir(d) {
    if (geteuid() != 0) {
      why = "not running as root";
      return;
    }
    fs::create_directories(dir);
    const std::string cmd = "mount -t tmpfs -o size=64k mpsfsi_test_tmpfs " + quote(dir.string()) + " 2>&1";
    const int rc = std::system(cmd.c_str());
    mounted = rc == 0;
    if (!mounted) why = "'mount -t tmpfs' failed (exit status " + std::to_string(rc) + ")";
  }
  ~TmpfsMount() {  // also when an assertion failed
    if (mounted) {
      const std::string cmd = "umount " + quote(dir.string());
      if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "warning: could not unmount %s\n", dir.c_str());
    }
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
};

TEST(ReliabilityCli, NoSpaceLeftOnDeviceIsAClearErrorAndLeavesNoTruncatedFile) {
  {  // A mount left by an earlier run of this test that was killed: fresh_dir could not remove it.
    const fs::path stale = fresh_dir_path("enospc") / "mnt";
    if (geteuid() == 0 && std::system(("mountpoint -q " + quote(stale.string()) + " 2>/dev/null").c_str()) == 0)
      (void)std::system(("umount " + quote(stale.string())).c_str());
  }
  const fs::path dir = fresh_dir("enospc");
  const fs::path scene = dir / "big.yaml";
  std::ofstream(scene) << kScene;
  {
    TmpfsMount mnt(dir / "mnt");
    if (!mnt.mounted) {
      fs::remove_all(dir);
      GTEST_SKIP() << "cannot simulate a full disk: " << mnt.why;
    }
    const fs::path out = mnt.dir / "out";
    const Result r = run_binary("run " + quote(scene.string()) + " -q --out " + quote(out.string()));
    EXPECT_EQ(r.rc, 1) << r.output;  // an output error, not a crash (-1) or a blow-up (3)
    // One message naming the file that did not fit, the system's reason and the fix.
    EXPECT_NE(r.output.find("mpsfsi: cannot write '" + out.string() + "/"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;  // the fix names the option
    // No truncated file under a final name: the frame (~2 MB) does not exist,
    // no temporary is left, and every file that does exist is complete.
    EXPECT_FALSE(fs::exists(out / "vtk" / "big_000000.vtu"));
    std::size_t temps = 0;
    for (const auto& e : fs::recursive_directory_iterator(out)) {
      if (!e.is_regular_file()) continue;
      const std::string name = e.path().filename().string();
      temps += name.find(".tmp-") != std::string::npos ? 1 : 0;
      if (name == "scene.used.yaml") {  // complete YAML: ends in a newline and holds the last key
        const std::string t = slurp(e.path());
        EXPECT_TRUE(!t.empty() && t.back() == '\n') << e.path();
        EXPECT_NE(t.find("physics"), std::string::npos) << e.path() << ":\n" << t;
      }
      if (e.path().extension() == ".json" || e.path().extension() == ".pvd") {
        const std::string t = slurp(e.path());
        const auto last = t.find_last_not_of(" \n");
        ASSERT_NE(last, std::string::npos) << e.path() << " is empty";
        EXPECT_EQ(t[last], e.path().extension() == ".json" ? '}' : '>') << e.path() << ":\n" << t;
      }
    }
    EXPECT_EQ(temps, 0u);
  }
  fs::remove_all(dir);
}

// Wall crossing (issue 5, item 2): a block falling through a one-row floor at
// 10 spacings per step stops the run with exit 3, naming the wall, after the
// last frame and the failed state are written. The driver's runaway check (at
// most 1 spacing per step, --max-courant) would stop this scene one step before
// the crossing: it is disabled here to see the crossing itself.
TEST(ReliabilityCli, FluidThroughAThinWallStopsWithExit3NamingTheWall) {
  const fs::path dir = fresh_dir("wall");
  const std::string scene =
      quote((fs::path(MPSFSI_TEST_DATA_DIR) / "scenes" / "wall_crossing_thin_floor.yaml").string());
  const std::vector<std::string> expected = {
      "mpsfsi: run stopped: fluid: step ", "particle id ",
      "crossed the bottom wall of region 'floor' (regions[1], 1 wall + 1 dummy layers)", "time step too large",
      "add layers: regions[1].layers"};
  const Result r = run_binary("run " + scene + " -q --max-courant 0 --out " + quote(dir.string() + "/out"));
  EXPECT_EQ(r.rc, 3) << r.output;
  for (const auto& part : expected)
    EXPECT_NE(r.output.find(part), std::string::npos) << "'" << part << "' missing in:\n" << r.output;
  const std::string summary = slurp(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("crossed the bottom wall of region 'floor'"), std::string::npos) << summary;
  EXPECT_TRUE(fs::exists(dir / "out" / "checkpoint" / "blowup.ckpt"));
  // Frames at t = 0 and at the failure (the state after the step that crossed).
  EXPECT_TRUE(fs::exists(dir / "out" / "vtk" / "thin_floor_000001.vtu"));
  // With the runaway check on, a block that reaches the floor in its first step
  // (bottom row at y = 0.05) is still reported as a wall crossing: the fluid
  // step checks before the driver does.
  const Result d = run_binary("run " + scene +
                              " -q --set regions.drop.min=[0.05,0.05] --set regions.drop.max=[0.09,0.09] --out " +
                              quote(dir.string() + "/first"));
  EXPECT_EQ(d.rc, 3) << d.output;
  for (const auto& part : expected)
    EXPECT_NE(d.output.find(part), std::string::npos) << "'" << part << "' missing in:\n" << d.output;
  fs::remove_all(dir);
}

}  // namespace
