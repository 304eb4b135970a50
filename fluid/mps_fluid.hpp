// MpsFluid: the semi-implicit MPS fluid (Koshizuka & Oka 1996; paper §6) as a
// Physics module. One step (fluid/mps_kernels.hpp for each piece):
//   1. explicit viscosity and body force with the lambda0 Laplacian -> u*
//   2. prediction r* = r + dt u*; moving walls to their position at t + dt
//   3. neighbour rebuild at r*; optional collision model
//   4. number density n*, free surface (beta n0, neighbour count)
//   5. PPE (classic or mixed source; walls in, dummies out; p = 0 on the
//      surface), solved by the scene's solver warm-started from the last p
//   6. pressure gradient Eq. (11) with the neighbourhood minimum pressure;
//      correction u = u* - dt/rho grad p, r = r* - dt^2/rho grad p.
// The neighbour lists are rebuilt once per step, at r*; step 1 of the next
// step uses them (particles have moved by dt^2/rho |grad p| since, a small
// fraction of l0; only the weights of the viscous term are affected).
// `integrator: rk2 | rk2_ssp` runs this step twice per dt (two Runge-Kutta
// stages) and combines the stages (fluid/mps_fluid_rk2.cpp); euler (the
// default) is the step above once.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/physics.hpp"
#include "fluid/fluid_config.hpp"
#include "fluid/mps_kernels.hpp"
#include "fluid/ppe_solver.hpp"

namespace mpsfsi {

struct FluidStepRecord {
  double time = 0.0;  // s, at the end of the step
  double dt = 0.0;
  int iterations = 0;
  double residual = 0.0;
  bool converged = false;
  std::size_t unknowns = 0;
  std::size_t surface = 0;
  std::size_t collisions = 0;
  double courant = 0.0;  // dt |u|max / l0 with the velocities after the step (the
                         // limit check uses those at its start)
  double kinetic_energy = 0.0;  // J/m: sum over fluid particles of rho l0^2 |u|^2 / 2 after the step
};

class MpsFluid final : public Physics {
 public:
  // Throws SceneError when the scene has no fluid material or the fluid
  // regions use different fluid materials (one fluid per run).
  MpsFluid(FluidConfig cfg, const SceneSpec& scene);

  std::string_view name() const override { return "fluid"; }
  void setup(RunContext& ctx) override;
  double max_dt(const RunContext& ctx) const override;
  void step(RunContext& ctx, double dt) override;
  std::vector<std::pair<std::string, double>> radii() const override;
  std::vector<std::string> warnings() const override { return cfg_.warnings; }
  // Settings known to blow up (fluid/blowup_hint.hpp), or empty.
  std::string blowup_hint() const override;
  void checks(const RunContext& ctx, std::vector<Check>& out) const override;
  void finish(RunContext& ctx) override;
  // Checkpoint state (common/checkpoint/state_stream.hpp): everything outside
  // the particle fields that later steps or outputs depend on, in one order:
  // the positions the neighbour lists were last built at (step 1 uses those
  // lists; the driver's setup() rebuilt them at the initial positions, so the
  // first step after load_state() rebuilds them at the saved ones), the step
  // records (fluid_ppe.csv, checks), front and gauge histories, the
  // hydrostatic averaging sums and the dt-limit counters, then the PPE
  // solver's name and what it keeps between solves (PpeSolver::save_state:
  // amg_hypre's kept hierarchy). The PPE warm start is the particle field
  // "pressure" (saved by the driver); the other buffers are rebuilt every
  // step. load_state() throws CheckpointError (via StateReader::fail) on a
  // stream that does not fit, or one written for another PPE solver.
  void save_state(StateWriter& out) const override;
  void load_state(StateReader& in) override;

  const FluidConfig& config() const { return cfg_; }
  const std::vector<FluidStepRecord>& records() const { return records_; }
  // Preconditioner setups (PpeSolveInfo::setups) and their wall time, summed
  // over the solves of this object's life (diagnostics for the benchmarks,
  // not part of the checkpoint).
  int ppe_setups() const { return ppe_setups_; }
  // Whether the last PPE was assembled with its matrix stored once
  // (PpeSystem::upper_only, for amg_hypre from 100 000 rows on).
  bool ppe_stored_once() const { return sys_.upper_only; }
  double ppe_setup_seconds() const { return ppe_setup_seconds_; }
  double n0_density() const { return n0_n_; }
  double n0_laplacian() const { return n0_lap_; }
  double lambda0() const { return lambda_lap_; }
  double density() const { return rho_; }
  double spacing() const { return l0_; }
  // Front position (dam break) or gauge elevation (wave) per step, when the
  // corresponding check is enabled: pairs (t, value).
  const std::vector<std::pair<double, double>>& front_history() const { return front_; }
  const std::vector<std::pair<double, double>>& gauge_history() const { return gauge_; }
  // Time-averaged hydrostatic-check quantities (see docs/fluid.md).
  struct HydrostaticResult {
    double profile_rms = 0.0;  // RMS(p - rho g (y_s - y)) / (rho g H) over the wall profile
    double bottom_error = 0.0; // |p_bottom - rho g (y_s - y_b)| / (rho g (y_s - y_b))
    double bottom_pressure = 0.0, bottom_reference = 0.0;
    double surface_y = 0.0;    // y_s, mean height of the top fluid row (time-averaged)
    int samples = 0;
    int profile_points = 0;
  };
  HydrostaticResult hydrostatic_result(const RunContext& ctx) const;

 private:
  void move_walls(RunContext& ctx, double t_end, double dt);
  // One semi-implicit MPS step (items 1-6 above) from ctx.time over dt: the
  // whole step of integrator euler, one stage of rk2. Fills rec's solver,
  // surface, collision and Courant fields.
  void advance(RunContext& ctx, double dt, FluidStepRecord& rec);
  void count_setups(const PpeSolveInfo& info) {
    ppe_setups_ += info.setups;
    ppe_setup_seconds_ += info.setup_seconds;
  }
  // integrator rk2 / rk2_ssp: two advance() stages and their combination
  // (fluid/mps_fluid_rk2.cpp).
  void rk2_step(RunContext& ctx, double dt, FluidStepRecord& rec);
  void accumulate_checks(RunContext& ctx);
  Check kinetic_energy_check() const;  // the hydrostatic check's kinetic_energy (mps_fluid_checks.cpp)
  // SceneError when a check's boxes hold no wall particle, the dam break's water is not
  // its column, or the wave check's depth is not the tank's (mps_fluid_checks.cpp).
  void check_the_checks(const ParticleStore& ps) const;
  // The configured pressure gradient (cfg_.gradient) of p into out.
  void gradient(const NeighbourList& nd, std::span<const Vec2> pos, std::span<const double> p, std::span<Vec2> out);

  FluidConfig cfg_;
  double l0_ = 0.0, rho_ = 1000.0, nu_ = 1e-6;
  Vec2 g_{};
  double n0_n_ = 0.0, n0_lap_ = 0.0, lambda_lap_ = 0.0;
  int lattice_neighbours_n_ = 0;
  int h_n_ = -1, h_lap_ = -1;
  std::unique_ptr<PpeSolver> solver_;
  std::vector<Role> role_;
  std::vector<Vec2> ustar_, grad_, shift_grad_;
  std::vector<Vec2> rk_x0_, rk_u0_, rk_x1_, rk_u1_;  // rk2: state at the start and after stage 1
  std::vector<double> rk_p1_;                        // rk2: pressure of stage 1
  std::vector<Vec2> rk_f1_;                          // rk2: fluid_force of stage 1
  std::vector<double> pmin_;
  std::vector<double> source_, x_;
  std::vector<double> surface_q_;  // extrapolated Dirichlet values (surface_pressure: extrapolated)
  std::vector<std::int32_t> unknown_;
  PpeSystem sys_;
  std::vector<FluidStepRecord> records_;
  int ppe_setups_ = 0;
  double ppe_setup_seconds_ = 0.0;
  std::vector<std::pair<double, double>> front_, gauge_;
  double surface_sum_ = 0.0;
  int hydro_samples_ = 0;
  std::size_t dt_violations_ = 0;
  std::string first_violation_;  // the first step that broke a limit, for blowup_hint (not in checkpoints)
  double dt_max_ = 0.0;          // time.dt, the largest step
  double max_courant_ = 0.0;
  double time_end_ = 0.0;
  std::size_t particles_ = 0;           // at setup()
  std::vector<Vec2> list_positions_;    // positions at the last rebuild of ctx.neighbours by this module
  bool rebuild_pending_ = false;        // after load_state(): rebuild at list_positions_ first
};

}  // namespace mpsfsi
