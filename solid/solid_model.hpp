// SolidModel: the state and solvers of one spring-model solid (§2-§3), independent of
// scenes and drivers (SolidPhysics wraps it; tests and benchmarks use it directly).
//
// Unknowns are the displacements u (dof 2k = x, 2k+1 = y of local particle k).
// Loads are kept as force per unit volume f (the f of Eq. 17), so a point load F on a
// particle of volume l0² (unit thickness) is f = F / l0² and a traction t on an edge
// with tributary length ℓ_k is f = t ℓ_k / l0².
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/checkpoint/state_stream.hpp"
#include "common/vec.hpp"
#include "solid/bonds.hpp"
#include "solid/lame.hpp"
#include "solid/spring_model.hpp"
#include "solid/spring_system.hpp"

namespace mpsfsi {

struct ViscoPlastic {
  double yield_stress = 0.0;  // σ_Y of Eq. (25), stress units
  double fluidity = 0.0;      // γ of Eq. (25), 1/(stress · time)
  double hardening = 0.0;     // H of Eq. (25), stress units
  bool active() const { return fluidity > 0.0; }
};

// Eq. (27) at one particle, generalised to a 2D stress state with von Mises yield:
// the equivalent visco-plastic strain advances by Δ, where
//   Δ/dt = γ (σ_eq − σ_Y − H (2 ε_eq,old + Δ)/2)   (Eq. 27; H = 0 gives Eq. 28)
// and the tensor increment is Δ · 3/2 s/σ_eq (s: the stress deviator, σ_z from `plane`),
// so that a uniaxial stress σ gives the paper's 1D law along the load. Returns a zero
// increment (and *yielded = false) below yield. eq_old: ε_eq,old = sqrt(2/3 ε:ε).
Sym2 viscoplastic_increment(const Sym2& stress, double eq_old, const ViscoPlastic& m, double dt,
                            Plane plane, double poisson, bool* yielded);
// sqrt(2/3 ε:ε) with the plastic incompressibility ε_zz = −(ε_xx + ε_yy).
double equivalent_strain(const Sym2& e);

class SolidModel {
 public:
  // bonds: built by build_bonds; lame, density, vp: one entry per local particle.
  SolidModel(Bonds bonds, std::vector<Lame> lame, std::vector<double> density,
             std::vector<ViscoPlastic> vp, Plane plane, std::vector<double> poisson);

  std::size_t size() const { return bonds_.size(); }
  const Bonds& bonds() const { return bonds_; }
  std::span<const Lame> lame() const { return lame_; }
  Bonds& bonds() { return bonds_; }
  double volume() const { return bonds_.l0 * bonds_.l0; }  // per particle, unit thickness

  // Constraints: fix component c (0 = x, 1 = y) of particle k to value (m).
  void fix(std::size_t k, int c, double value);
  // Forces D_k = R_k = 0 at fixed particles (Eq. 24 read literally); default: computed.
  void set_zero_dr_at_fixed(bool z) { zero_dr_at_fixed_ = z; }
  std::span<const std::uint8_t> fixed() const { return fixed_; }
  std::span<double> prescribed() { return u_fixed_; }

  // External force per unit volume, 2N entries (f of Eq. 17).
  std::span<double> force() { return f_; }
  std::span<const double> force() const { return f_; }
  void clear_force();
  void add_point_force(std::size_t k, const Vec2& F) {  // F in force units (N per unit thickness)
    f_[2 * k] += F.x / volume();
    f_[2 * k + 1] += F.y / volume();
  }

  // Uses `A` instead of the matrix of Eq. (17) over the bonds from now on (surface: ghost,
  // solid/ghost_surface.hpp; not symmetric, so factorise it with LinearSolver::umfpack, an LU).
  // A is kept as the model's matrix itself, not copied at each assembly (that copy was
  // 15 MB of fresh memory for the ghost cantilever at 4257 particles, at every factorisation).
  void set_matrix(SparseMatrixD A) {
    A_ = std::move(A);
    matrix_overridden_ = true;
  }
  // And D = Dop u + offset[0, N), R = Rop u + offset[N, 2N) in place of Eqs. (15)-(16) over
  // the bonds, for the recovered stresses (surface: ghost). The offset is the load's part
  // (dr_offset(), zeroed by clear_force()).
  void set_divergence_rotation(SparseMatrixD Dop, SparseMatrixD Rop) {
    d_op_ = std::move(Dop);
    r_op_ = std::move(Rop);
    dr_offset_.assign(2 * size(), 0.0);
  }
  std::span<double> dr_offset() { return dr_offset_; }

  // Assembles A (Eq. 17) and factorises it. Call after constraints change or bonds break.
  void prepare_static(LinearSolver solver = LinearSolver::cholmod);
  // Solves A u = f + f_vp (visco-plastic eigenstrain load) for the current force.
  void solve_static();

  // Dynamic (ρ ü = ∇·σ + f − c ρ u̇, damping c in 1/s):
  double critical_dt() const;              // explicit stability limit (Gershgorin bound, with the damping)
  void prepare_explicit();                  // assembles A (no factorisation)
  void explicit_step(double dt);            // velocity Verlet, one step of dt <= critical_dt()
  void prepare_newmark(double dt, double beta = 0.25, double gamma = 0.5,
                       LinearSolver solver = LinearSolver::cholmod);
  void newmark_step();                      // one step of the prefactorised dt
  void set_damping(double c) { damping_ = c; }
  // Kinetic and elastic energy (½ m v², ½ uᵀ A u V), per unit thickness.
  double kinetic_energy() const;
  double elastic_energy() const;

  // Visco-plastic step of Eqs. (25)-(29): from the current elastic solution, particles with
  // von Mises stress above σ_Y are flagged plastic and their strain ε_vp advances by dt
  // (Eq. 27), then the displacement is re-solved. Needs prepare_static().
  void viscoplastic_step(double dt);

  // D, R (Eqs. 15-16), particle stresses (Eq. 19) and von Mises stress for the current u.
  void update_stress();

  std::span<const Vec2> displacement() const { return u_; }
  std::span<Vec2> displacement() { return u_; }
  std::span<Vec2> velocity() { return v_; }
  std::span<const Vec2> velocity() const { return v_; }
  std::span<const double> divergence() const { return D_; }
  std::span<const double> rotation() const { return R_; }
  std::span<const Sym2> stress() const { return stress_; }
  std::span<const double> von_mises_stress() const { return vm_; }
  std::span<const std::uint8_t> plastic() const { return plastic_; }
  std::span<const Sym2> vp_strain() const { return eig_; }
  const SpringSolver& solver() const { return solver_; }
  const SparseMatrixD& matrix() const { return A_; }
  double assembly_seconds() const { return assembly_seconds_; }
  // Largest bond strain |(u_j − u_i)·t_ij / r_ij − ε_vp,n| over alive bonds, and breaks every
  // alive bond above max_strain (fracture criterion); returns how many broke.
  std::size_t break_bonds(double max_strain);

  // Checkpoints: everything a later step or output depends on that the constructor and
  // the constraints (fix) do not rebuild: bonds alive / n_i / particle map (broken bonds,
  // permutations), u, v, a, f, D, R, stresses, ε_vp, plastic flags, damping, the Newmark
  // parameters and which matrix was last assembled / factorised. load_state() expects a
  // model built from the same scene (same particles and constraints; throws
  // CheckpointError otherwise) and re-assembles and re-factorises what was prepared, so
  // that the next step is bitwise the one the saved run would have made.
  void save_state(StateWriter& w) const;
  void load_state(StateReader& r);

 private:
  void assemble();
  std::vector<double> flat_u() const;
  void set_u(const std::vector<double>& x);
  void eigen_load(std::vector<double>& b) const;  // adds f_vp
  void apply_prescribed();
  void factorize_newmark(LinearSolver solver);  // (A + ρ(1/(β dt²) + cγ/(β dt)))_ff

  Bonds bonds_;
  std::vector<Lame> lame_;
  std::vector<double> rho_;
  std::vector<ViscoPlastic> vp_;
  Plane plane_;
  std::vector<double> poisson_;
  bool zero_dr_at_fixed_ = false;
  std::vector<std::uint8_t> fixed_;  // 2N
  std::vector<double> u_fixed_;      // 2N
  std::vector<double> f_;            // 2N
  std::vector<Vec2> u_, v_, a_;
  std::vector<double> D_, R_, vm_;
  std::vector<Sym2> stress_, eig_;
  std::vector<std::uint8_t> plastic_;
  SparseMatrixD A_;
  bool matrix_overridden_ = false;  // A_ was given by set_matrix (else: Eq. 17 over the bonds)
  SparseMatrixD d_op_, r_op_;       // set_divergence_rotation (empty: Eqs. 15-16 over the bonds)
  std::vector<double> dr_offset_;
  SpringSolver solver_;
  double damping_ = 0.0;
  double assembly_seconds_ = 0.0;
  // Buffers of the explicit step (no allocation per sub-step).
  Eigen::VectorXd xbuf_, abuf_, fvp_;
  bool fvp_valid_ = false;
  // Newmark
  double nm_dt_ = 0.0, nm_beta_ = 0.25, nm_gamma_ = 0.5;
  // What prepare_* last did (for load_state): A assembled, and the factorisation held.
  enum class Factor : std::uint8_t { none, static_, newmark };
  bool assembled_ = false;
  Factor factor_ = Factor::none;
  LinearSolver factor_solver_ = LinearSolver::cholmod;
};

}  // namespace mpsfsi
