#include "fluid/mps_fluid.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/kernel.hpp"
#include "common/operators.hpp"
#include "fluid/blowup_hint.hpp"
#include "fluid/fluid_measure.hpp"
#include "fluid/moving_wall.hpp"
#include "fluid/surface_pressure.hpp"
#include "fluid/wall_crossing.hpp"

namespace mpsfsi {

namespace {

int fluid_material(const SceneSpec& scene) {
  int m = -1;
  for (const auto& r : scene.regions) {
    if (r.kind != Kind::fluid) continue;
    if (r.material_index < 0) continue;
    if (m >= 0 && r.material_index != m && scene.materials[static_cast<std::size_t>(r.material_index)].name !=
                                               scene.materials[static_cast<std::size_t>(m)].name)
      throw SceneError(r.loc, r.key_path + ".material",
                       "the fluid module supports one fluid material per run; region '" + r.name +
                           "' uses '" + r.material + "' but another fluid region uses '" +
                           scene.materials[static_cast<std::size_t>(m)].name + "'");
    m = r.material_index;
  }
  if (m < 0) {
    for (std::size_t k = 0; k < scene.materials.size(); ++k)
      if (scene.materials[k].type == MaterialType::fluid) return static_cast<int>(k);
  }
  return m;
}

}  // namespace

MpsFluid::MpsFluid(FluidConfig cfg, const SceneSpec& scene) : cfg_(std::move(cfg)) {
  l0_ = scene.spacing;
  g_ = scene.body_force;
  dt_max_ = scene.time.dt;
  const int m = fluid_material(scene);
  if (m < 0)
    throw SceneError(SourceLoc{scene.file, 0, 0}, "materials",
                     "the fluid module needs a material of type fluid (density, viscosity)");
  rho_ = scene.materials[static_cast<std::size_t>(m)].density;
  nu_ = scene.materials[static_cast<std::size_t>(m)].viscosity;
  const LatticeConstants cn = square_lattice_constants(l0_, cfg_.re_n * l0_);
  const LatticeConstants cl = square_lattice_constants(l0_, cfg_.re_lap * l0_);
  n0_n_ = cn.n0;
  lattice_neighbours_n_ = cn.neighbours;
  n0_lap_ = cl.n0;
  lambda_lap_ = cl.lambda0;
  solver_ = make_ppe_solver(cfg_.solver, cfg_.tolerance, cfg_.max_iterations, PpeFailure::throw_error,
                            cfg_.amg_setup_every, cfg_.amg_cycle);
  time_end_ = scene.time.end;
}

std::vector<std::pair<std::string, double>> MpsFluid::radii() const {
  return {{"re_n", cfg_.re_n * l0_}, {"re_lap", cfg_.re_lap * l0_}};  // printed as fluid.re_n
}

std::string MpsFluid::blowup_hint() const {
  std::string h = known_unstable_settings(cfg_);
  auto add = [&h](const std::string& s) {
    if (!s.empty()) h += (h.empty() ? "" : "; ") + s;
  };
  if (dt_violations_ > 0 && !first_violation_.empty())
    add(first_violation_ + " (" + std::to_string(dt_violations_) +
        " steps broke a limit): use dt: {mode: adaptive} or a smaller time.dt");
  add(settings_beyond_limits(cfg_, l0_, dt_max_, lattice_neighbours_n_));
  return h;
}

void MpsFluid::setup(RunContext& ctx) {
  ParticleStore& ps = ctx.particles;
  ps.add_field<Vec2>("velocity");
  ps.add_field<double>("pressure");
  ps.add_field<Vec2>("fluid_force");  // N/m on wall particles (wall_pressure_force)
  ps.add_field<double>("number_density");
  ps.add_field<std::uint8_t>("free_surface");
  if (!cfg_.moving_walls.empty()) {
    auto x0 = ps.add_field<Vec2>("fluid_wall_origin");
    auto pos = ps.position();
    std::copy(pos.begin(), pos.end(), x0.begin());
  }
  if (cfg_.hydrostatic.enabled) ps.add_field<double>("fluid_pressure_sum");
  if (cfg_.shift) ps.add_field<double>("fluid_shift_pressure");
  h_n_ = ctx.neighbours.add_radius(cfg_.re_n * l0_);
  h_lap_ = ctx.neighbours.add_radius(cfg_.re_lap * l0_);
  ctx.neighbours.rebuild(ps.position());
  particles_ = ps.size();
  list_positions_.assign(ps.position().begin(), ps.position().end());
  rebuild_pending_ = false;
  // Initial number density and surface flags, so that the first frame has them.
  role_.resize(ps.size());
  roles_from_kinds(ps.kind(), role_);
  const NeighbourList& nd = ctx.neighbours.list(h_n_);
  number_density(nd, ps.field<double>("number_density"), cfg_.weight_cap * l0_);
  detect_free_surface(nd, role_, ps.field<double>("number_density"), cfg_.beta, n0_n_,
                      cfg_.surface_count_ratio * lattice_neighbours_n_, ps.field<std::uint8_t>("free_surface"));
  check_the_checks(ps);  // the checks' boxes, column and tank are the scene's (mps_fluid_checks.cpp)
}

double MpsFluid::max_dt(const RunContext& ctx) const {
  if (cfg_.dt_mode != DtMode::adaptive) return std::numeric_limits<double>::infinity();
  auto u = ctx.particles.field<Vec2>("velocity");
  auto kind = ctx.particles.kind();
  double umax = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i)
    if (kind[i] == Kind::fluid) umax = std::max(umax, norm(u[i]));
  double lim = nu_ > 0.0 ? cfg_.viscous_factor * l0_ * l0_ / nu_ : std::numeric_limits<double>::infinity();
  if (umax > 0.0) lim = std::min(lim, cfg_.courant * l0_ / umax);
  return lim;
}

void MpsFluid::move_walls(RunContext& ctx, double t_end, double dt) {
  if (cfg_.moving_walls.empty()) return;
  ParticleStore& ps = ctx.particles;
  auto pos = ps.position();
  auto u = ps.field<Vec2>("velocity");
  auto x0 = ps.field<Vec2>("fluid_wall_origin");
  auto region = ps.field<std::int32_t>("region");
  for (const auto& mw : cfg_.moving_walls) {
    const double a = piston_displacement(mw, t_end);
    // The wall's velocity over the step: the exact mean (A(t+dt) - A(t))/dt.
    const double v = (a - piston_displacement(mw, t_end - dt)) / dt;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (region[i] != mw.region_index || role_[i] == Role::fluid) continue;
      pos[i] = x0[i] + a * mw.direction;
      u[i] = v * mw.direction;
    }
  }
}

void MpsFluid::gradient(const NeighbourList& nd, std::span<const Vec2> pos, std::span<const double> p,
                        std::span<Vec2> out) {
  switch (cfg_.gradient) {
    case PressureGradient::gc:
    case PressureGradient::gc_minimum:
      pressure_gradient_corrected(nd, role_, pos, p, n0_n_, cfg_.gradient == PressureGradient::gc_minimum, out,
                                  cfg_.weight_cap * l0_);
      break;
    case PressureGradient::minimum:
      pressure_gradient(nd, role_, pos, p, n0_n_, out, cfg_.weight_cap * l0_);
      break;
  }
}

void MpsFluid::step(RunContext& ctx, double dt) {
  ParticleStore& ps = ctx.particles;
  const std::size_t n = ps.size();
  auto u = ps.field<Vec2>("velocity");
  role_.resize(n);
  roles_from_kinds(ps.kind(), role_);
  ustar_.resize(n);
  grad_.resize(n);
  source_.resize(n);
  FluidStepRecord rec;
  rec.dt = dt;
  // The limit is judged on the state the step starts from (what max_dt sees).
  double umax0 = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (role_[i] == Role::fluid) umax0 = std::max(umax0, norm(u[i]));
  const double courant0 = dt * umax0 / l0_;
  rec.time = ctx.time + dt;
  if (cfg_.integrator == FluidIntegrator::euler)
    advance(ctx, dt, rec);
  else
    rk2_step(ctx, dt, rec);
  // A step that breaks the time-step limits is reported, not silently taken.
  const double visc = nu_ > 0.0 ? cfg_.viscous_factor * l0_ * l0_ / nu_ : std::numeric_limits<double>::infinity();
  max_courant_ = std::max(max_courant_, courant0);
  if (courant0 > cfg_.courant * (1.0 + 1e-9) || dt > visc * (1.0 + 1e-9)) {
    if (dt_violations_ == 0 && first_violation_.empty()) {
      std::ostringstream m;
      m << "step " << ctx.step + 1 << " (from t = " << ctx.time << " s) broke the time-step limit: Courant number "
        << courant0
        << " (limit " << cfg_.courant << "), dt " << dt << " s (viscous limit " << visc << " s)";
      first_violation_ = m.str();
      std::cerr << "fluid: warning: " << first_violation_ << "; use dt: {mode: adaptive} or a smaller time.dt\n";
    }
    ++dt_violations_;
  }
  // Each particle carries an l0 x l0 square of water (per unit thickness).
  double ke = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (role_[i] == Role::fluid) ke += norm2(u[i]);
  rec.kinetic_energy = 0.5 * rho_ * l0_ * l0_ * ke;
  records_.push_back(rec);
  accumulate_checks(ctx);
}

void MpsFluid::advance(RunContext& ctx, double dt, FluidStepRecord& rec) {
  ParticleStore& ps = ctx.particles;
  const std::size_t n = ps.size();
  auto pos = ps.position();
  auto u = ps.field<Vec2>("velocity");
  auto p = ps.field<double>("pressure");
  auto nd_field = ps.field<double>("number_density");
  auto surface = ps.field<std::uint8_t>("free_surface");
  {
    auto t = ctx.timers.scope("explicit");
    // Wall velocities over this step first: they enter the viscous term.
    move_walls(ctx, ctx.time + dt, dt);
    if (rebuild_pending_) {
      // Restarted: the lists of the interrupted run were built at these positions.
      if (list_positions_.size() != n)
        throw std::runtime_error("fluid: the checkpoint's neighbour positions are for " +
                                 std::to_string(list_positions_.size()) + " particles, the run has " +
                                 std::to_string(n));
      ctx.neighbours.rebuild(list_positions_);
      rebuild_pending_ = false;
    }
    if (ctx.neighbours.list(h_lap_).particles() != n) {
      ctx.neighbours.rebuild(pos);
      list_positions_.assign(pos.begin(), pos.end());
    }
    explicit_velocity(ctx.neighbours.list(h_lap_), role_, u, nu_, g_, n0_lap_, lambda_lap_, dt, ustar_);
    if (cfg_.hyperviscosity > 0.0)
      hyperviscosity(ctx.neighbours.list(h_lap_), role_, u, cfg_.hyperviscosity, n0_lap_, lambda_lap_, dt, grad_,
                     ustar_);  // grad_ as scratch
    const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < m; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (role_[i] == Role::fluid) pos[i] += dt * ustar_[i];
    }
  }
  {
    auto t = ctx.timers.scope("neighbours");
    ctx.neighbours.rebuild(pos);
    list_positions_.assign(pos.begin(), pos.end());
  }
  const NeighbourList& nd = ctx.neighbours.list(h_n_);
  const NeighbourList& lap = ctx.neighbours.list(h_lap_);
  {
    auto t = ctx.timers.scope("explicit");
    if (cfg_.collision) {
      std::copy(ustar_.begin(), ustar_.end(), grad_.begin());  // grad_ as scratch: pre-collision u*
      rec.collisions = collide(nd, role_, pos, grad_, cfg_.collision_distance * l0_,
                               cfg_.collision_coefficient, ustar_);
      const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
      for (std::ptrdiff_t ii = 0; ii < m; ++ii) {
        const auto i = static_cast<std::size_t>(ii);
        if (role_[i] == Role::fluid) pos[i] += dt * (ustar_[i] - grad_[i]);
      }
    }
    number_density(nd, nd_field, cfg_.weight_cap * l0_);
    detect_free_surface(nd, role_, nd_field, cfg_.beta, n0_n_, cfg_.surface_count_ratio * lattice_neighbours_n_,
                        surface);
  }
  {
    auto t = ctx.timers.scope("ppe_assembly");
    if (cfg_.source == PpeSource::classic)
      classic_source(nd_field, n0_n_, rho_, dt, cfg_.relaxation, source_);
    else if (cfg_.source == PpeSource::mixed)
      mixed_source(nd, role_, pos, ustar_, nd_field, n0_n_, rho_, dt, cfg_.mixed_gamma, source_);
    else
      hs_source(nd, pos, ustar_, nd_field, n0_n_, cfg_.re_n * l0_, rho_, dt, cfg_.ecs, cfg_.hs_gamma, source_);
    if (cfg_.surface_extrapolated) {
      surface_q_.resize(n);
      extrapolated_surface_pressure(nd, role_, pos, surface, g_, rho_, cfg_.surface_depth * l0_, 0.5 * l0_,
                                    surface_q_);
    }
    assemble_ppe(lap, role_, surface, source_, n0_lap_, lambda_lap_, sys_, unknown_,
                 rho_ * cfg_.compressibility / (dt * dt),
                 cfg_.surface_extrapolated ? std::span<const double>(surface_q_) : std::span<const double>(),
                 solver_->needs_sorted_columns(), solver_->upper_triangle_from_rows());
    x_.assign(sys_.rows(), 0.0);
    if (cfg_.warm_start)
      for (std::size_t i = 0; i < n; ++i)
        if (unknown_[i] >= 0) x_[static_cast<std::size_t>(unknown_[i])] = p[i];
  }
  {
    auto t = ctx.timers.scope("ppe_solve");
    const PpeSolveInfo info = solver_->solve(sys_, x_);
    count_setups(info);
    rec.iterations = info.iterations;
    rec.residual = info.residual;
    rec.converged = info.converged;
    rec.unknowns = sys_.rows();
    if (!std::isfinite(info.residual))
      throw std::runtime_error("fluid: step " + std::to_string(ctx.step) + " (t = " + std::to_string(ctx.time) +
                               " s): the pressure Poisson solve broke down (residual not finite); "
                               "reduce time.dt or check for particles that overlap");
  }
  {
    auto t = ctx.timers.scope("correction");
    std::size_t ns = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::int32_t r = unknown_[i];
      double v = r >= 0 ? x_[static_cast<std::size_t>(r)] : (cfg_.surface_extrapolated ? surface_q_[i] : 0.0);
      if (cfg_.clip_negative && v < 0.0) v = 0.0;
      p[i] = v;
      ns += surface[i] ? 1 : 0;
    }
    rec.surface = ns;
    gradient(nd, pos, p, grad_);
    wall_pressure_force(nd, role_, pos, p, n0_n_, cfg_.weight_cap * l0_, l0_ * l0_, ps.field<Vec2>("fluid_force"));
    if (cfg_.shift) {
      // Position-only correction of the number-density error (second PPE,
      // same matrix): the velocity does not get this impulse.
      auto ps_field = ps.field<double>("fluid_shift_pressure");
      classic_source(nd_field, n0_n_, rho_, dt, cfg_.shift_relaxation, source_);
      const double scale = lambda_lap_ * n0_lap_ / (2.0 * static_cast<double>(kDim));
      for (std::size_t i = 0; i < n; ++i)
        if (unknown_[i] >= 0) {
          const auto r = static_cast<std::size_t>(unknown_[i]);
          sys_.rhs[r] = scale * source_[i];
          x_[r] = cfg_.warm_start ? ps_field[i] : 0.0;
        }
      {
        auto ts = ctx.timers.scope("ppe_solve");
        const PpeSolveInfo info = solver_->solve(sys_, x_);
        count_setups(info);
        rec.iterations += info.iterations;
        rec.residual = std::max(rec.residual, info.residual);
        rec.converged = rec.converged && info.converged;
        if (!std::isfinite(info.residual))
          throw std::runtime_error("fluid: step " + std::to_string(ctx.step) + " (t = " + std::to_string(ctx.time) +
                                   " s): the shift pressure solve broke down (residual not finite); "
                                   "reduce time.dt or shift_relaxation");
      }
      for (std::size_t i = 0; i < n; ++i) {
        const std::int32_t r = unknown_[i];
        double v = r >= 0 ? x_[static_cast<std::size_t>(r)] : 0.0;
        if (cfg_.clip_negative && v < 0.0) v = 0.0;
        ps_field[i] = v;
      }
      shift_grad_.resize(n);
      gradient(nd, pos, ps_field, shift_grad_);
    }
    const double c = dt / rho_;
    double umax2 = 0.0;
    const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) reduction(max : umax2)
    for (std::ptrdiff_t ii = 0; ii < m; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (role_[i] != Role::fluid) continue;
      const Vec2 du = -c * grad_[i];
      u[i] = ustar_[i] + du;
      pos[i] += dt * du;
      if (cfg_.shift) pos[i] -= dt * c * shift_grad_[i];
      umax2 = std::max(umax2, norm2(u[i]));
    }
    check_wall_crossing(ctx, dt);  // BlowUp for a fluid particle that passed through a wall
    const Vec2 lo = ctx.scene.domain_min, hi = ctx.scene.domain_max;
    const bool check_domain = hi.x > lo.x && hi.y > lo.y;
    for (std::size_t i = 0; i < n; ++i)
      if (role_[i] == Role::fluid && check_domain &&
          (pos[i].x < lo.x || pos[i].x > hi.x || pos[i].y < lo.y || pos[i].y > hi.y) && is_finite(pos[i]))
        throw std::runtime_error("fluid: step " + std::to_string(ctx.step) + " (t = " + std::to_string(ctx.time) +
                                 " s): particle id " + std::to_string(ps.id()[i]) + " left the domain at (" +
                                 std::to_string(pos[i].x) + ", " + std::to_string(pos[i].y) +
                                 ") with speed " + std::to_string(norm(u[i])) +
                                 " m/s. If water can leave the tank there (a splash over an open side), "
                                 "enlarge the scene's domain or raise the walls; if that speed is far above "
                                 "the flow's, the run blew up: reduce time.dt or the fluid's relaxation, or use "
                                 "dt: {mode: adaptive}" +
                                 (cfg_.weight_cap > 0.0 ? std::string()
                                                        : std::string(", and keep weight_cap > 0 (default 0.5)")));
    for (std::size_t i = 0; i < n; ++i)
      if (role_[i] == Role::fluid && !(is_finite(pos[i]) && is_finite(u[i])))
        throw std::runtime_error("fluid: step " + std::to_string(ctx.step) + " (t = " + std::to_string(ctx.time) +
                                 " s): particle id " + std::to_string(ps.id()[i]) +
                                 " has a non-finite position or velocity; reduce time.dt (Courant "
                                 "number) or enable collision");
    rec.courant = dt * std::sqrt(umax2) / l0_;
  }
}

}  // namespace mpsfsi
