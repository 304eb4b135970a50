// PpeSolver: solves the pressure Poisson equation A p = b assembled by
// fluid/ppe_assembly.hpp. A is symmetric positive definite (Dirichlet rows of
// free-surface particles removed). The system is handed over as plain CSR
// arrays (PpeSystem), so that a distributed implementation (e.g. hypre
// BoomerAMG over MPI) can implement the same interface later.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/checkpoint/state_stream.hpp"
#include "fluid/amg_cycle.hpp"
#include "fluid/symmetric_csr.hpp"

namespace mpsfsi {

// A square sparse system in compressed rows. Rows hold the diagonal and every
// off-diagonal entry (the matrix is symmetric, so CSR = CSC).
struct PpeSystem {
  std::vector<std::int64_t> row_start{0};  // rows() + 1
  std::vector<std::int32_t> column;        // sorted within each row if columns_sorted
  std::vector<double> value;
  // False when assemble_ppe left each row in neighbour-list order, for a
  // solver whose needs_sorted_columns() is false (sorting was half of the
  // assembly; issue 4, speed). Solvers that need sorted rows refuse it.
  bool columns_sorted = true;
  std::vector<double> rhs;
  // Optional (assemble_ppe fills them): the particle of each row, in
  // increasing order, and the number of particles. A solver may use them to
  // keep a system of fixed size and order from step to step.
  std::vector<std::int32_t> row_particle;
  std::size_t particles = 0;
  // For a solver that asks for it (PpeSolver::upper_triangle_from_rows):
  // the matrix stored once instead of in rows (upper_only; row_start, column
  // and value are then empty), whose products read half the bytes
  // (fluid/symmetric_csr.hpp). pcg_solve and amg_hypre's cycle use it.
  bool upper_only = false;
  SymmetricCsr upper;
  std::size_t rows() const { return upper_only ? upper.rows() : row_start.size() - 1; }
};

struct PpeSolveInfo {
  int iterations = 0;     // Krylov iterations (0 for a direct solve)
  double residual = 0.0;  // |b - A x| / |b| at exit
  bool converged = false;
  bool reused_preconditioner = false;  // amg_hypre: a hierarchy kept from an earlier solve served
  // Preconditioner builds in this solve and their wall time (amg_hypre: each
  // BoomerAMG setup with its IJ matrix and the copy into the cycle), so that
  // a timing can tell the setups from the iterations (bench_fluid_dam_break).
  int setups = 0;
  double setup_seconds = 0.0;
};

class PpeSolver {
 public:
  virtual ~PpeSolver() = default;
  virtual std::string name() const = 0;
  // x holds the initial guess on entry (size rows(); warm start) and the
  // solution on exit.
  virtual PpeSolveInfo solve(const PpeSystem& sys, std::vector<double>& x) = 0;
  // Whether solve() needs the columns of each row in increasing order
  // (PpeSystem::columns_sorted). True for the Eigen, CHOLMOD and IC(0)
  // solvers; amg_hypre takes any order.
  virtual bool needs_sorted_columns() const { return true; }
  // From how many rows on solve() takes a system whose matrix is stored once
  // (PpeSystem::upper_only; never by default). amg_hypre:
  // kAmgUpperTriangleRows (fluid/ppe_hypre.cpp).
  virtual std::size_t upper_triangle_from_rows() const { return static_cast<std::size_t>(-1); }
  // Checkpoints: what the solver keeps from one solve to the next that
  // changes the results of later solves (amg_hypre with amg_setup_every > 1:
  // the kept hierarchy and its rebuild count, fluid/amg_state.hpp; nothing
  // for the others, whose solves depend only on the system and the initial
  // guess). MpsFluid writes it into its own state, so that a restarted run is
  // bitwise identical to the uninterrupted one. load_state throws
  // CheckpointError (StateReader::fail) on a record that does not fit.
  virtual void save_state(StateWriter& /*out*/) const {}
  virtual void load_state(StateReader& /*in*/) {}
};

// What a solver does when a solve ends above its tolerance (after
// max_iterations, or on a breakdown).
enum class PpeFailure {
  throw_error,  // throw std::runtime_error naming the solver, the iterations, the
                // residual reached against the tolerance and the fix (issue 5: the
                // driver turns it into a blow-up, exit 3)
  report,       // return the PpeSolveInfo with converged = false
};

// Solvers by name: "cg_ic" (conjugate gradient with a zero-fill incomplete
// Cholesky preconditioner on the CSR arrays, fluid/ic_cg.hpp), "cg_diag"
// (Eigen CG, Jacobi preconditioner), "cholmod" (SuiteSparse CHOLMOD
// supernodal Cholesky; exact to rounding), "cg_ic_eigen" (Eigen CG + Eigen
// IncompleteCholesky: the former cg_ic, kept for comparison), "amg_hypre"
// (hypre PCG + BoomerAMG, fluid/ppe_hypre.hpp; only when built with hypre).
// tolerance: relative residual |b - A x| / |b|; max_iterations for the
// iterative ones. Throws std::invalid_argument for an unknown name (the scene
// reader checks names first; see ppe_solver_names()).
// amg_setup_every: amg_hypre's hierarchy is rebuilt every that many solves
// (1 = every solve); amg_cycle: the cycle amg_hypre's PCG runs on it
// (fluid/amg_cycle.hpp). Both are ignored by the other solvers.
std::unique_ptr<PpeSolver> make_ppe_solver(const std::string& name, double tolerance, int max_iterations,
                                           PpeFailure on_failure = PpeFailure::throw_error, int amg_setup_every = 1,
                                           AmgCycle amg_cycle = AmgCycle::additive_fine);
std::vector<std::string> ppe_solver_names();

}  // namespace mpsfsi
