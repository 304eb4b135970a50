// Issue 5: a PPE solve that ends above its tolerance stops the run (exit 3,
// through the driver's blow-up path) with a message that names the solver,
// the iterations, the residual reached against the tolerance and the fix.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "common/driver.hpp"
#include "common/scene/scene_spec.hpp"
#include "fluid/ppe_solver.hpp"
#include "fluid/register_fluid.hpp"

namespace mpsfsi {
namespace {

namespace fs = std::filesystem;

class PpeNonConvergence : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    // One folder per test and solver: ctest runs the tests of a suite in parallel.
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() /
           ("mpsfsi_ppe_nonconv_" + test.substr(0, test.find('/')) + "_" + std::string(GetParam()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The hydrostatic case for two steps with the solver under test and `setting`.
  RunOutcome run_tank(const std::string& setting) const {
    const SceneSpec scene = load_scene(std::string(MPSFSI_SOURCE_DIR) + "/cases/hydrostatic/scene.yaml",
                                       {setting, "physics.fluid.solver=" + std::string(GetParam()),
                                        "time.end=0.004", "output.every=0.004"});
    PhysicsRegistry reg;
    register_fluid(reg);
    RunOptions o;
    o.out_dir = dir_;
    return run_scene(scene, reg, o);
  }
  fs::path dir_;
};

TEST_P(PpeNonConvergence, MaxIterationsOneStopsTheRunWithExit3) {
  const std::string solver = GetParam();
  // One Krylov iteration cannot reach a relative residual of 1e-8 on the tank's ~500 unknowns.
  const RunOutcome r = run_tank("physics.fluid.max_iterations=1");
  EXPECT_EQ(r.exit_code, kExitBlowUp);
  EXPECT_EQ(r.summary.status, "failed");
  const std::string& m = r.summary.message;
  std::printf("message: %s\n", m.c_str());
  EXPECT_EQ(m.rfind("step 0, t = 0 s: fluid: ", 0), 0u) << m;  // where (the first step), then the module
  EXPECT_NE(m.find("solver '" + solver + "'"), std::string::npos) << m;
  EXPECT_NE(m.find("did not converge"), std::string::npos) << m;
  EXPECT_NE(m.find("after 1 iterations (max_iterations 1)"), std::string::npos) << m;
  EXPECT_NE(m.find("above the tolerance 1.000e-08"), std::string::npos) << m;
  EXPECT_NE(m.find("raise physics.fluid.max_iterations"), std::string::npos) << m;
}

// A tolerance below what double precision reaches on the system (the cases' hydrostatic
// tank stalls at a relative residual of 2.5e-15 to 4.9e-15 with every iterative solver):
// the solve stops before max_iterations, after its restarts, and the message says that
// more iterations would not help. (CHOLMOD ignores the tolerance: a direct solve is
// exact to rounding.)
TEST_P(PpeNonConvergence, ToleranceBelowRoundingIsNamedAsSuch) {
  const RunOutcome r = run_tank("physics.fluid.tolerance=1e-17");
  EXPECT_EQ(r.exit_code, kExitBlowUp);
  const std::string& m = r.summary.message;
  std::printf("message: %s\n", m.c_str());
  EXPECT_NE(m.find("above the tolerance 1.000e-17; the residual no longer falls"), std::string::npos) << m;
  EXPECT_NE(m.find("loosen physics.fluid.tolerance"), std::string::npos) << m;
  EXPECT_EQ(m.find("raise physics.fluid.max_iterations"), std::string::npos) << m;
}

std::vector<const char*> iterative_solvers() {
  std::vector<const char*> v{"cg_ic", "cg_diag", "cg_ic_eigen"};
  for (const auto& n : ppe_solver_names())
    if (n == "amg_hypre") v.push_back("amg_hypre");
  return v;
}

INSTANTIATE_TEST_SUITE_P(Solvers, PpeNonConvergence, ::testing::ValuesIn(iterative_solvers()));

TEST(PpeNonConvergenceReport, ReportModeReturnsTheResidualInsteadOfThrowing) {
  // A 1-D Dirichlet Laplacian of 50 unknowns (tridiagonal 2, -1), b = 1: one
  // Jacobi-preconditioned CG iteration from zero (a steepest-descent step)
  // leaves a relative residual of order 1 (the solution is a parabola, the
  // first iterate a constant).
  PpeSystem sys;
  const int n = 50;
  sys.row_start = {0};
  for (int i = 0; i < n; ++i) {
    if (i > 0) { sys.column.push_back(i - 1); sys.value.push_back(-1.0); }
    sys.column.push_back(i);
    sys.value.push_back(2.0);
    if (i < n - 1) { sys.column.push_back(i + 1); sys.value.push_back(-1.0); }
    sys.row_start.push_back(static_cast<std::int64_t>(sys.column.size()));
    sys.rhs.push_back(1.0);
  }
  auto jacobi = make_ppe_solver("cg_diag", 1e-8, 1, PpeFailure::report);
  std::vector<double> y(n, 0.0);
  const PpeSolveInfo ji = jacobi->solve(sys, y);
  EXPECT_FALSE(ji.converged);
  EXPECT_EQ(ji.iterations, 1);
  EXPECT_GT(ji.residual, 1e-3);  // O(0.1-1) expected; 1e-3 is far below and still far above 1e-8
  auto throwing = make_ppe_solver("cg_diag", 1e-8, 1);
  std::vector<double> z(n, 0.0);
  EXPECT_THROW(throwing->solve(sys, z), std::runtime_error);
}

}  // namespace
}  // namespace mpsfsi
