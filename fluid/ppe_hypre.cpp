#include "fluid/ppe_hypre.hpp"

#ifdef MPSFSI_HAVE_HYPRE

#include <mpi.h>

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>

#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace mpsfsi {

namespace {

void finalize_mpi_at_exit() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) {
    HYPRE_Finalize();
    MPI_Finalize();
  }
}

// Initialises MPI (a program started without mpirun is a singleton of one
// process) and hypre once per process, without a global of our own: MPI
// itself records whether it was initialised. If the program initialised MPI,
// it also finalises it.
void ensure_mpi() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) return;
  int argc = 0;
  char** argv = nullptr;
  if (MPI_Init(&argc, &argv) != MPI_SUCCESS) throw std::runtime_error("amg_hypre: MPI_Init failed");
  HYPRE_Init();
  std::atexit(finalize_mpi_at_exit);
}

// The CSR column indices as HYPRE_BigInt: the array itself when the types
// agree, else a copy in buffer.
template <class Big>
const Big* column_indices(const std::vector<std::int32_t>& column, std::vector<Big>& buffer) {
  if constexpr (std::is_same_v<Big, std::int32_t>) {
    return column.data();
  } else {
    buffer.assign(column.begin(), column.end());
    return buffer.data();
  }
}

double true_relative_residual(const PpeSystem& a, const std::vector<double>& x) {
  double rr = 0.0, bb = 0.0;
  for (std::size_t i = 0; i < a.rows(); ++i) {
    double s = a.rhs[i];
    for (auto k = static_cast<std::size_t>(a.row_start[i]); k < static_cast<std::size_t>(a.row_start[i + 1]); ++k)
      s -= a.value[k] * x[static_cast<std::size_t>(a.column[k])];
    rr += s * s;
    bb += a.rhs[i] * a.rhs[i];
  }
  return bb > 0.0 ? std::sqrt(rr / bb) : std::sqrt(rr);
}

class HypreAmgSolver final : public PpeSolver {
 public:
  HypreAmgSolver(double tol, int max_it) : tol_(tol), max_it_(max_it) { ensure_mpi(); }
  std::string name() const override { return "amg_hypre"; }

  PpeSolveInfo solve(const PpeSystem& sys, std::vector<double>& x) override {
    PpeSolveInfo info;
    const std::size_t n = sys.rows();
    if (n == 0) { info.converged = true; return info; }
    const auto last = static_cast<HYPRE_BigInt>(n) - 1;
    MPI_Comm comm = MPI_COMM_WORLD;
    // Matrix: rows [0, n) on this process. The column indices go in as they
    // are when HYPRE_BigInt is 32-bit (Debian's build); otherwise through a
    // copy that is freed before the AMG setup (peak memory, issue 4).
    std::vector<HYPRE_Int> ncols(n);
    rows_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      ncols[i] = static_cast<HYPRE_Int>(sys.row_start[i + 1] - sys.row_start[i]);
      rows_[i] = static_cast<HYPRE_BigInt>(i);
    }
    HYPRE_IJMatrix ij_a;
    HYPRE_IJMatrixCreate(comm, 0, last, 0, last, &ij_a);
    HYPRE_IJMatrixSetObjectType(ij_a, HYPRE_PARCSR);
    {
      // One process owns every row, so every column is in the diagonal block:
      // sizing the blocks directly (no off-process entries) skips the IJ
      // interface's auxiliary row storage (build 6-13 -> 2.4-3.9 ms per step
      // at 24 444 particles). A distributed PPE must pass its real off-diagonal counts.
      const std::vector<HYPRE_Int> offd(n, 0);
      HYPRE_IJMatrixSetDiagOffdSizes(ij_a, ncols.data(), offd.data());
      HYPRE_IJMatrixSetMaxOffProcElmts(ij_a, 0);
    }
    HYPRE_IJMatrixInitialize(ij_a);
    {
      std::vector<HYPRE_BigInt> buffer;
      HYPRE_IJMatrixSetValues(ij_a, static_cast<HYPRE_Int>(n), ncols.data(), rows_.data(),
                              column_indices(sys.column, buffer), sys.value.data());
    }
    std::vector<HYPRE_Int>().swap(ncols);
    HYPRE_IJMatrixAssemble(ij_a);
    HYPRE_ParCSRMatrix a;
    HYPRE_IJMatrixGetObject(ij_a, reinterpret_cast<void**>(&a));
    HYPRE_IJVector ij_b, ij_x;
    HYPRE_ParVector b, xv;
    for (auto [v, data] : {std::pair{&ij_b, sys.rhs.data()}, std::pair{&ij_x, static_cast<const double*>(x.data())}}) {
      HYPRE_IJVectorCreate(comm, 0, last, v);
      HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
      HYPRE_IJVectorInitialize(*v);
      HYPRE_IJVectorSetValues(*v, static_cast<HYPRE_Int>(n), rows_.data(), data);
      HYPRE_IJVectorAssemble(*v);
    }
    HYPRE_IJVectorGetObject(ij_b, reinterpret_cast<void**>(&b));
    HYPRE_IJVectorGetObject(ij_x, reinterpret_cast<void**>(&xv));

    // One BoomerAMG V-cycle as the preconditioner: HMIS coarsening with
    // extended+i interpolation truncated to 4 entries, one level of
    // aggressive coarsening, l1-scaled Jacobi
    // smoothing (a symmetric preconditioner, as PCG needs; see below), Gaussian
    // elimination on the coarsest level. Strength threshold 0.8: the PPE
    // couples ~46 neighbours per row with a smooth weight, so the default
    // 0.25 keeps nearly all as strong and makes dense coarse levels. Measured
    // on bench_fluid_ppe (24 444 particles, tol 1e-8, 1 thread, noisy
    // machine): theta 0.25 -> 11 iterations, ~100 ms; 0.5 -> 9, ~80 ms; 0.8
    // -> 8, ~55 ms; without aggressive coarsening 6-8 iterations but 90-165
    // ms; PMIS coarsening 14 iterations; P max 2 entries 17 iterations.
    HYPRE_Solver amg, pcg;
    HYPRE_BoomerAMGCreate(&amg);
    HYPRE_BoomerAMGSetPrintLevel(amg, 0);
    HYPRE_BoomerAMGSetCoarsenType(amg, 10);
    HYPRE_BoomerAMGSetInterpType(amg, 6);
    HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
    HYPRE_BoomerAMGSetStrongThreshold(amg, 0.8);
    HYPRE_BoomerAMGSetAggNumLevels(amg, 1);
    // l1-scaled Jacobi (18): symmetric, as PCG needs; 11 PCG iterations instead
    // of 7.2 with l1 hybrid symmetric Gauss-Seidel (8), but each is cheaper: solve
    // 24 instead of 29.5 ms per step at 24 444 particles (+6-10 % particle-steps/s,
    // 3 interleaved runs each; at 847 404: 12 iterations, 2.2e5 against 1.7e5).
    HYPRE_BoomerAMGSetRelaxType(amg, 18);
    HYPRE_BoomerAMGSetNumSweeps(amg, 1);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    HYPRE_ParCSRPCGCreate(comm, &pcg);
    HYPRE_PCGSetTol(pcg, tol_);
    HYPRE_PCGSetAbsoluteTol(pcg, 0.0);
    HYPRE_PCGSetMaxIter(pcg, max_it_);
    HYPRE_PCGSetTwoNorm(pcg, 1);  // stop on |r|_2 <= tol |b|_2, the other solvers' criterion
    HYPRE_PCGSetRelChange(pcg, 0);
    HYPRE_PCGSetPrintLevel(pcg, 0);
    HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
    HYPRE_ParCSRPCGSetup(pcg, a, b, xv);
    HYPRE_ParCSRPCGSolve(pcg, a, b, xv);
    HYPRE_Int its = 0;
    HYPRE_PCGGetNumIterations(pcg, &its);
    HYPRE_ClearAllErrors();  // a non-converged PCG sets an error flag; judged below
    HYPRE_IJVectorGetValues(ij_x, static_cast<HYPRE_Int>(n), rows_.data(), x.data());
    HYPRE_ParCSRPCGDestroy(pcg);
    HYPRE_BoomerAMGDestroy(amg);
    HYPRE_IJVectorDestroy(ij_x);
    HYPRE_IJVectorDestroy(ij_b);
    HYPRE_IJMatrixDestroy(ij_a);
    info.iterations = static_cast<int>(its);
    info.residual = true_relative_residual(sys, x);
    info.converged = std::isfinite(info.residual) && info.residual <= tol_ * 1.0001;
    return info;
  }

 private:
  double tol_;
  int max_it_;
  std::vector<HYPRE_BigInt> rows_;  // 0 .. n-1, the IJ row (and vector entry) numbers
};

}  // namespace

bool hypre_ppe_available() { return true; }

std::unique_ptr<PpeSolver> make_hypre_ppe_solver(double tolerance, int max_iterations) {
  return std::make_unique<HypreAmgSolver>(tolerance, max_iterations);
}

}  // namespace mpsfsi

#else  // built without hypre

namespace mpsfsi {

bool hypre_ppe_available() { return false; }
std::unique_ptr<PpeSolver> make_hypre_ppe_solver(double, int) { return nullptr; }

}  // namespace mpsfsi

#endif
