// SolidPhysics: the "solid" module of a scene (docs/solid.md). Wraps SolidModel:
// builds the bonds of the Kind::solid particles at setup, applies the scene's
// boundaries and loads, steps the static / explicit / Newmark / visco-plastic model,
// writes its fields and computes the checks the section asks for.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/physics.hpp"
#include "solid/consistent_traction.hpp"
#include "solid/solid_config.hpp"
#include "solid/solid_model.hpp"

namespace mpsfsi {

class SolidPhysics : public Physics {
 public:
  SolidPhysics(SolidConfig cfg, const PhysicsSection& section);
  std::string_view name() const override { return "solid"; }
  void setup(RunContext& ctx) override;
  void step(RunContext& ctx, double dt) override;
  std::vector<std::pair<std::string, double>> radii() const override;
  std::vector<std::string> events() const override;  // a fracture
  std::vector<std::string> warnings() const override;  // the config's and warn_bonds_across_gaps'
  void checks(const RunContext& ctx, std::vector<Check>& out) const override;
  void finish(RunContext& ctx) override;
  void permuted(std::span<const std::uint32_t> new_to_old) override;
  // Checkpoints: the model's state (SolidModel::save_state), the Newmark factorisation
  // step, the sub-step count, the fracture time and the recorded probe / energy series
  // (the checks and solid_probe.csv / solid_creep_crack.csv are computed from them).
  void save_state(StateWriter& w) const override;
  void load_state(StateReader& r) override;

  const SolidModel& model() const { return *model_; }
  SolidModel& model() { return *model_; }
  const SolidConfig& config() const { return cfg_; }
  // Time series recorded by the checks: (t, value) pairs.
  const std::vector<std::pair<double, double>>& probe_series() const { return series_; }
  std::optional<double> fracture_time() const { return fracture_time_; }
  int substeps_last() const { return substeps_last_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  std::vector<std::size_t> select(const Selection& s, const ParticleStore& p) const;
  std::size_t nearest(const Vec2& x) const;
  // Throws SceneError at loc/key when particle k (the nearest to `at`) is more than one
  // spacing from it.
  void check_on_solid(const Vec2& at, std::size_t k, const ScenePlace& place) const;
  // solid_physics_check_scene.cpp: SceneError for a crack that cuts no bond, and for a
  // check whose points, beam, edge, bar or yield stress are not the solid's.
  void check_cracks_cut(const Bonds& b) const;
  // A warning for two regions bonded across a gap of empty lattice rows (bonds reach r_e,
  // 3 l0: two bodies drawn apart were glued without a word).
  void warn_bonds_across_gaps(const Bonds& b, const SceneSpec& scene, std::span<const std::int32_t> region);
  void check_the_checks() const;
  // SceneError for a load (point_load, traction) on a particle fixed in the loaded component.
  void check_loads_on_supports() const;
  // Sub-steps of one driver step of dt: explicit (cfl of the stable step) and visco-plastic
  // (dt E gamma <= 1); check_substeps refuses more than kMaxSolidSubsteps at time.dt.
  double explicit_substeps(double dt) const;
  double viscoplastic_substeps(double dt) const;
  void check_substeps(const SceneSpec& scene) const;
  // BlowUp naming the first solid particle with a non-finite displacement and the likely cause.
  void check_finite(const RunContext& ctx) const;
  void apply_loads(double t);
  void write_fields(RunContext& ctx);
  void record(double t);
  void static_solve_with_fracture(double t, double dt);
  void setup_ghost_surface();  // surface: ghost (solid_physics_ghost.cpp)
  // The scene's solver, but UMFPACK for surface: ghost (its matrix is not symmetric).
  LinearSolver linear_solver() const {
    return cfg_.surface == SurfaceModel::ghost ? LinearSolver::umfpack : cfg_.solver;
  }

  SolidConfig cfg_;
  PhysicsSection section_;
  std::unique_ptr<SolidModel> model_;
  std::vector<const MaterialSpec*> mat_;       // per local particle
  std::vector<double> phi_;                    // volume fraction per local particle (surface: trapezoid)
  std::vector<std::vector<std::size_t>> sel_;  // per boundary: local indices
  std::vector<std::optional<TractionSpread>> spread_;        // per boundary: consistent traction shares (if asked)
  std::vector<std::vector<double>> ghost_traction_load_;  // surface: ghost: per boundary, its traction's load
  std::vector<std::vector<double>> ghost_traction_dr_;    // ... and its part of D and R (2N)
  double l0_ = 0.0;
  ParticleStore* store_ = nullptr;  // the run's store (external_force), set at setup
  Vec2 body_force_{};
  bool viscoplastic_ = false;
  bool newmark_ready_ = false;
  double newmark_dt_ = 0.0;
  int substeps_last_ = 0;
  std::optional<double> fracture_time_;
  std::vector<std::string> setup_warnings_;  // warn_bonds_across_gaps
  std::size_t probe_k_ = 0, probe_b_ = 0;
  std::vector<std::pair<double, double>> series_;   // probe value over time
  std::vector<std::pair<double, double>> energy_;   // total energy over time
};

}  // namespace mpsfsi
