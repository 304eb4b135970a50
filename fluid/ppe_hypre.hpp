// PPE solver "amg_hypre": hypre's PCG preconditioned by one BoomerAMG V-cycle
// (Debian libhypre-dev, MPI-based). Built only when CMake finds hypre and MPI
// (cmake/Hypre.cmake defines MPSFSI_HAVE_HYPRE for mpsfsi_fluid); otherwise
// hypre_ppe_available() is false and ppe_solver_names() omits the name.
//
// The system is handed to hypre as an IJ matrix on MPI_COMM_WORLD. Here the
// run is serial (one process owns every row); the PpeSystem rows map one to
// one to the IJ rows [0, n), so a distributed assembly only has to give each
// rank its own row range (ilower..iupper) of the same CSR layout.
#pragma once

#include <memory>

#include "fluid/amg_cycle.hpp"
#include "fluid/ppe_solver.hpp"

namespace mpsfsi {

bool hypre_ppe_available();
// nullptr when hypre is not built in. MPI is initialised on the first call
// (if the program has not done so itself) and finalised at exit.
// setup_every: build the BoomerAMG hierarchy every that many solves and keep
// it in between (1 = for every solve; see HypreAmgSolver in ppe_hypre.cpp).
// cycle: the preconditioner's cycle on that hierarchy (fluid/amg_cycle.hpp).
std::unique_ptr<PpeSolver> make_hypre_ppe_solver(double tolerance, int max_iterations, int setup_every = 1,
                                                 AmgCycle cycle = AmgCycle::additive_fine);

}  // namespace mpsfsi
