#include "fluid/ppe_hypre.hpp"

#ifdef MPSFSI_HAVE_HYPRE

#include <mpi.h>

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_ls.h>  // hypre_ParAMGData: the hierarchy, copied into AmgHierarchy

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <span>
#include <vector>

#include "fluid/amg_hierarchy.hpp"
#include "fluid/amg_rebuild_policy.hpp"
#include "fluid/amg_state.hpp"
#include "fluid/pcg.hpp"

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

// The local rows of a ParCSR matrix as an AmgCsr. One process owns every row,
// so the off-diagonal block must be empty.
AmgCsr copy_local_rows(hypre_ParCSRMatrix* m, const char* what) {
  hypre_CSRMatrix* offd = hypre_ParCSRMatrixOffd(m);
  if (offd != nullptr && hypre_CSRMatrixNumRows(offd) > 0 && hypre_CSRMatrixI(offd) != nullptr &&
      hypre_CSRMatrixI(offd)[hypre_CSRMatrixNumRows(offd)] > 0)
    throw std::runtime_error(std::string("amg_hypre: the ") + what + " couples rows of other MPI processes; "
                             "the PPE runs on one process (start mpsfsi without mpirun)");
  hypre_CSRMatrix* d = hypre_ParCSRMatrixDiag(m);
  AmgCsr c;
  c.rows = static_cast<std::size_t>(hypre_CSRMatrixNumRows(d));
  c.cols = static_cast<std::size_t>(hypre_CSRMatrixNumCols(d));
  const HYPRE_Int* ia = hypre_CSRMatrixI(d);
  const HYPRE_Int* ja = hypre_CSRMatrixJ(d);
  const HYPRE_Real* va = hypre_CSRMatrixData(d);
  const auto nnz = static_cast<std::size_t>(ia[c.rows]);
  c.start.assign(ia, ia + c.rows + 1);
  c.column.assign(ja, ja + nnz);
  c.value.assign(va, va + nnz);
  return c;
}

// Mean of the diagonal of sys: each row's diagonal found in parallel, summed
// in row order (the same bits on any number of threads).
double mean_diagonal(const PpeSystem& sys) {
  const std::size_t n = sys.rows();
  if (sys.upper_only) {
    double sum = 0.0;
    for (double d : sys.upper.diagonal()) sum += d;
    return n > 0 ? sum / static_cast<double>(n) : 0.0;
  }
  std::vector<double> diag(n);
  const auto ns = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t rr = 0; rr < ns; ++rr) {
    const auto r = static_cast<std::size_t>(rr);
    double d = 0.0;
    for (auto k = static_cast<std::size_t>(sys.row_start[r]); k < static_cast<std::size_t>(sys.row_start[r + 1]); ++k)
      if (sys.column[k] == static_cast<std::int32_t>(r)) d = sys.value[k];
    diag[r] = d;
  }
  double sum = 0.0;
  for (double d : diag) sum += d;
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

// A PPE as hypre objects for BoomerAMG's setup: the IJ matrix, and
// right-hand side and solution vectors of zeros (BoomerAMGSetup ignores
// their values). With embed, the matrix is the system in the particle
// numbering (rows 0 .. sys.particles - 1): particle p with row r of sys gets
// that row, its columns mapped by sys.row_particle; a particle without a row
// gets an identity row of value d_id. It is built in chunks of rows, so no
// copy of the system is made (a system stored once, PpeSystem::upper_only,
// is first written out in rows, for the time of the build).
class IjSystem {
 public:
  IjSystem(const PpeSystem& sys, bool embed, double d_id, const std::vector<std::int32_t>& row_of) {
    std::vector<std::int64_t> full_start;
    std::vector<std::int32_t> full_column;
    std::vector<double> full_value;
    if (sys.upper_only) sys.upper.full_rows(full_start, full_column, full_value);
    const std::int64_t* row_start = sys.upper_only ? full_start.data() : sys.row_start.data();
    const std::int32_t* column = sys.upper_only ? full_column.data() : sys.column.data();
    const double* value = sys.upper_only ? full_value.data() : sys.value.data();
    const std::size_t n = embed ? sys.particles : sys.rows();
    const auto last = static_cast<HYPRE_BigInt>(n) - 1;
    MPI_Comm comm = MPI_COMM_WORLD;
    auto row_of_index = [&](std::size_t i) { return embed ? row_of[i] : static_cast<std::int32_t>(i); };
    std::vector<HYPRE_Int> ncols(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t r = row_of_index(i);
      const auto ru = static_cast<std::size_t>(r);
      ncols[i] = r < 0 ? 1 : static_cast<HYPRE_Int>(row_start[ru + 1] - row_start[ru]);
    }
    HYPRE_IJMatrixCreate(comm, 0, last, 0, last, &ij_a_);
    HYPRE_IJMatrixSetObjectType(ij_a_, HYPRE_PARCSR);
    {
      // One process owns every row, so every column is in the diagonal block:
      // sizing the blocks directly (no off-process entries) skips the IJ
      // interface's auxiliary row storage (build 6-13 -> 2.4-3.9 ms per step
      // at 24 444 particles). A distributed PPE must pass its real off-diagonal counts.
      const std::vector<HYPRE_Int> offd(n, 0);
      HYPRE_IJMatrixSetDiagOffdSizes(ij_a_, ncols.data(), offd.data());
      HYPRE_IJMatrixSetMaxOffProcElmts(ij_a_, 0);
    }
    HYPRE_IJMatrixInitialize(ij_a_);
    // Rows in chunks: their numbers, mapped columns and values (a few MB at most).
    constexpr std::size_t kChunk = 8192;
    std::vector<HYPRE_BigInt> rows, cols;
    std::vector<double> vals;
    for (std::size_t lo = 0; lo < n; lo += kChunk) {
      const std::size_t hi = std::min(n, lo + kChunk);
      rows.clear();
      cols.clear();
      vals.clear();
      for (std::size_t i = lo; i < hi; ++i) {
        rows.push_back(static_cast<HYPRE_BigInt>(i));
        const std::int32_t r = row_of_index(i);
        if (r < 0) {
          cols.push_back(static_cast<HYPRE_BigInt>(i));
          vals.push_back(d_id);
          continue;
        }
        const auto ru = static_cast<std::size_t>(r);
        for (auto k = static_cast<std::size_t>(row_start[ru]); k < static_cast<std::size_t>(row_start[ru + 1]); ++k) {
          const auto c = static_cast<std::size_t>(column[k]);
          cols.push_back(static_cast<HYPRE_BigInt>(embed ? sys.row_particle[c] : column[k]));
          vals.push_back(value[k]);
        }
      }
      HYPRE_IJMatrixSetValues(ij_a_, static_cast<HYPRE_Int>(hi - lo), ncols.data() + lo, rows.data(), cols.data(),
                              vals.data());
    }
    std::vector<HYPRE_Int>().swap(ncols);
    HYPRE_IJMatrixAssemble(ij_a_);
    HYPRE_IJMatrixGetObject(ij_a_, reinterpret_cast<void**>(&a));
    for (HYPRE_IJVector* v : {&ij_b_, &ij_x_}) {
      HYPRE_IJVectorCreate(comm, 0, last, v);
      HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
      HYPRE_IJVectorInitialize(*v);  // zeros
      HYPRE_IJVectorAssemble(*v);
    }
    HYPRE_IJVectorGetObject(ij_b_, reinterpret_cast<void**>(&b));
    HYPRE_IJVectorGetObject(ij_x_, reinterpret_cast<void**>(&x));
  }
  ~IjSystem() {
    HYPRE_IJVectorDestroy(ij_x_);
    HYPRE_IJVectorDestroy(ij_b_);
    HYPRE_IJMatrixDestroy(ij_a_);
  }
  IjSystem(const IjSystem&) = delete;
  IjSystem& operator=(const IjSystem&) = delete;

  HYPRE_ParCSRMatrix a = nullptr;
  HYPRE_ParVector b = nullptr, x = nullptr;

 private:
  HYPRE_IJMatrix ij_a_ = nullptr;
  HYPRE_IJVector ij_b_ = nullptr, ij_x_ = nullptr;
};

// PCG preconditioned by one V-cycle on a BoomerAMG hierarchy. hypre builds
// the hierarchy (BoomerAMGSetup); it is then copied into an AmgHierarchy and
// hypre's objects are freed, and our own PCG (fluid/pcg.hpp) and V-cycle
// (fluid/amg_hierarchy.hpp) run it on all OpenMP threads (Debian's hypre has
// no OpenMP: its PCG and V-cycle ran on one thread, 80 % of the step).
// With setup_every = 1 the hierarchy is built for every system. With
// setup_every = K > 1 it is built every K solves and kept in between (the
// PPE changes little from one step to the next; issue 4, speed). It is then
// built in the particle numbering (PpeSystem::row_particle), so that its
// size and order stay the same while particles join and leave the free
// surface: a particle without a row (surface, dummy) gets an identity row of
// twice the mean diagonal (about the l1 norm of an interior row). Each solve
// runs on the system as it is; the cycle's finest level is the current
// matrix (its l1 norms recomputed), and its rows reach the kept
// interpolation through their particles (AmgHierarchy::set_fine's map).
// A kept hierarchy whose PCG misses the tolerance is rebuilt and the solve
// repeated from the same guess; one whose iterations beyond those of the
// solve after its setup add up to amg_rebuild_iterations(cycle) (about one setup's
// cost) is rebuilt at the next solve (fluid/amg_rebuild_policy.hpp).
// The kept hierarchy and the policy's count are in the checkpoint
// (save_state, fluid/amg_state.hpp), so that with K > 1 a restarted run
// takes the same hierarchy as the uninterrupted one and is bitwise identical
// to it (session 9; before, it rebuilt the hierarchy at its first solve and
// agreed only to the tolerance).
// From this many rows on amg_hypre takes the PPE with its matrix stored once
// (PpeSystem::upper_only, fluid/symmetric_csr.hpp): the PCG's and the fine
// level's products read half the bytes, and the IJ matrix of a setup is
// built from its rows written out for the time of the build. Measured
// (session 8, bench_fluid_dam_break PER_L 6 amg_hypre 1e-8 warm 1000, 3
// interleaved pairs): at 1 008 733 particles the step 708-804 against
// 798-1 289 ms (PPE solve 429-499 against 543-884, assembly 84-100 against
// 54-97) and 2 411-2 413 against 2 603-2 605 bytes per particle; at 24 444
// particles, where the matrix is in cache, it was slower (assembly 1.8-2.0
// against 1.0 ms, PPE solve 9.0-9.3 against 8.1-8.5 ms), hence the bound.
inline constexpr std::size_t kAmgUpperTriangleRows = 100000;

class HypreAmgSolver final : public PpeSolver {
 public:
  HypreAmgSolver(double tol, int max_it, int setup_every, AmgCycle cycle)
      : tol_(tol), max_it_(max_it), setup_every_(std::max(1, setup_every)), cycle_(cycle) {
    ensure_mpi();
  }
  std::string name() const override { return "amg_hypre"; }
  // The IJ matrix, the cycle and the PCG take a row's entries in any order.
  bool needs_sorted_columns() const override { return false; }
  std::size_t upper_triangle_from_rows() const override {
    return kAmgUpperTriangleRows;
  }

  void save_state(StateWriter& w) const override {
    save_amg_hierarchy(w, hier_);
    save_rebuild_count(w, policy_);
  }
  void load_state(StateReader& r) override {
    load_amg_hierarchy(r, hier_);
    load_rebuild_count(r, policy_);
  }

  PpeSolveInfo solve(const PpeSystem& sys, std::vector<double>& x) override {
    PpeSolveInfo info;
    const std::size_t n = sys.rows();
    if (n == 0) { info.converged = true; return info; }
    const bool keep = setup_every_ > 1 && sys.row_particle.size() == n && sys.particles >= n;
    if (keep) guess_ = x;  // for a repeat after a kept hierarchy fails
    const std::size_t fine = keep ? sys.particles : n;
    const bool fresh = !keep || hier_.empty() || hier_.fine_rows() != fine || policy_.rebuild_due();
    if (fresh) build_hierarchy(sys, keep, info);
    PpeSolveInfo run = pcg(sys, x, keep);
    int its = run.iterations;
    auto met = [this](double residual) { return std::isfinite(residual) && residual <= tol_ * 1.0001; };
    info.residual = run.residual;  // pcg_solve's true relative residual at exit
    bool ok = met(info.residual);
    bool rebuilt = false;
    if (fresh) {
      policy_.built(its);
    } else if (!ok) {
      // The kept hierarchy no longer preconditions this system: rebuild, redo.
      rebuilt = true;
      x = guess_;
      build_hierarchy(sys, keep, info);
      run = pcg(sys, x, keep);
      const int again = run.iterations;
      policy_.built(again);
      its += again;
      info.residual = run.residual;
      ok = met(info.residual);
    } else {
      policy_.kept(its);  // worn out once its extra iterations add up to about a setup
    }
    if (!keep) hier_ = AmgHierarchy(kAmgRelaxWeight, cycle_);
    info.iterations = its;
    info.converged = ok;
    info.reused_preconditioner = !fresh && !rebuilt;
    return info;
  }

 private:
  // BoomerAMG's setup on sys (embed: in the particle numbering), copied into
  // hier_; hypre's objects are freed. Counted and timed in info.
  void build_hierarchy(const PpeSystem& sys, bool embed, PpeSolveInfo& info) {
    const auto t0 = std::chrono::steady_clock::now();
    build_hierarchy(sys, embed);
    ++info.setups;
    info.setup_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  void build_hierarchy(const PpeSystem& sys, bool embed) {
    hier_ = AmgHierarchy(kAmgRelaxWeight, cycle_);
    double d_id = 0.0;
    std::vector<std::int32_t> row_of;  // row of sys for each particle (-1: none)
    if (embed) {
      row_of.assign(sys.particles, -1);
      for (std::size_t r = 0; r < sys.rows(); ++r)
        row_of[static_cast<std::size_t>(sys.row_particle[r])] = static_cast<std::int32_t>(r);
      d_id = 2.0 * mean_diagonal(sys);
    }
    HYPRE_Solver amg = nullptr;
    std::vector<AmgCsr> coarse, interpolation;
    {
      IjSystem ij(sys, embed, d_id, row_of);
      // BoomerAMG's coarsening and interpolation: HMIS coarsening with
      // extended+i interpolation truncated to 4 entries, one level of
      // aggressive coarsening. The PPE couples ~46 neighbours per row with a
      // smooth weight, so the default strength threshold 0.25 keeps nearly all
      // as strong and makes dense coarse levels (session 3, hypre's own cycle:
      // theta 0.25 -> 11 iterations, ~100 ms; 0.5 -> 9, ~80 ms; 0.8 -> 8,
      // ~55 ms; without aggressive coarsening 6-8 iterations but 90-165 ms;
      // PMIS 14 iterations; P max 2 entries 17 iterations). Theta 0.6, not
      // 0.8 (session 5, this cycle, bench_fluid_dam_break, 2 threads): 0.8
      // makes only the 4 nearest neighbours strong, which coarsens well on a
      // lattice whose size has many factors of 2 (847 404 particles: 12
      // iterations) but badly on others (1 008 733: 20 iterations, coarse
      // operators with negative row sums); 0.6 gives 14 there (2.6e5 -> 3.1e5
      // particle-steps/s) and 13.7 instead of 11 at 24 444 (as fast: its setup
      // is cheaper). Aggressive interpolation 5 instead of multipass: 14.3
      // iterations at 1 008 733 but slower (2.4e5). The smoother (l1-Jacobi
      // with weight kAmgRelaxWeight) and the coarsest solve (dense Cholesky)
      // are AmgHierarchy's.
      HYPRE_BoomerAMGCreate(&amg);
      HYPRE_BoomerAMGSetPrintLevel(amg, 0);
      HYPRE_BoomerAMGSetCoarsenType(amg, 10);
      HYPRE_BoomerAMGSetInterpType(amg, 6);
      HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
      HYPRE_BoomerAMGSetStrongThreshold(amg, 0.6);
      HYPRE_BoomerAMGSetAggNumLevels(amg, 1);
      HYPRE_BoomerAMGSetMaxCoarseSize(amg, 9);
      HYPRE_BoomerAMGSetRelaxType(amg, 18);  // only what setup prepares for it; the cycle is ours
      HYPRE_BoomerAMGSetMaxIter(amg, 1);
      HYPRE_BoomerAMGSetTol(amg, 0.0);
      HYPRE_BoomerAMGSetup(amg, ij.a, ij.b, ij.x);
      HYPRE_ClearAllErrors();
      auto* data = static_cast<hypre_ParAMGData*>(static_cast<void*>(amg));
      const int levels = hypre_ParAMGDataNumLevels(data);
      try {
        for (int l = 1; l < levels; ++l) {
          interpolation.push_back(copy_local_rows(hypre_ParAMGDataPArray(data)[l - 1], "interpolation"));
          coarse.push_back(copy_local_rows(hypre_ParAMGDataAArray(data)[l], "coarse operator"));
        }
      } catch (...) {
        HYPRE_BoomerAMGDestroy(amg);
        throw;
      }
      HYPRE_BoomerAMGDestroy(amg);
    }  // the IJ matrix (BoomerAMG's finest level) is freed after the hierarchy
    hier_.set(std::move(coarse), std::move(interpolation), embed ? sys.particles : sys.rows());
  }

  // PCG to the tolerance with the current hierarchy (mapped: the system's
  // rows reach a hierarchy in the particle numbering through row_particle);
  // returns pcg_solve's iterations and true relative residual.
  PpeSolveInfo pcg(const PpeSystem& sys, std::vector<double>& x, bool mapped) {
    hier_.set_fine(sys, mapped ? std::span<const std::int32_t>(sys.row_particle) : std::span<const std::int32_t>());
    return pcg_solve(
        sys, [this, &sys](const std::vector<double>& res, std::vector<double>& z) { hier_.apply(sys, res, z); }, x,
        tol_, max_it_);
  }

  double tol_;
  int max_it_;
  int setup_every_;
  AmgCycle cycle_;
  AmgHierarchy hier_{kAmgRelaxWeight, cycle_};
  AmgRebuildPolicy policy_{setup_every_, amg_rebuild_iterations(cycle_)};
  std::vector<double> guess_;         // the initial guess, for a repeat (setup_every > 1)
};

}  // namespace

bool hypre_ppe_available() { return true; }

std::unique_ptr<PpeSolver> make_hypre_ppe_solver(double tolerance, int max_iterations, int setup_every,
                                                 AmgCycle cycle) {
  return std::make_unique<HypreAmgSolver>(tolerance, max_iterations, setup_every, cycle);
}

}  // namespace mpsfsi

#else  // built without hypre

namespace mpsfsi {

bool hypre_ppe_available() { return false; }
std::unique_ptr<PpeSolver> make_hypre_ppe_solver(double, int, int, AmgCycle) { return nullptr; }

}  // namespace mpsfsi

#endif
