#include "solid/solid_physics.hpp"

#include "solid/surface_correction.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/io/atomic_file.hpp"
#include "solid/analytic.hpp"
#include "solid/loads.hpp"
#include "solid/register_solid.hpp"
#include "solid/svg_plot.hpp"

namespace mpsfsi {

SolidPhysics::SolidPhysics(SolidConfig cfg, const PhysicsSection& section)
    : cfg_(std::move(cfg)), section_(section) {}

void SolidPhysics::fail(const std::string& what) const {
  throw SceneError(section_.loc, section_.key_path, what);
}

std::vector<std::pair<std::string, double>> SolidPhysics::radii() const {
  return {{"solid bonds (re)", cfg_.re_spacings * l0_}};
}

std::size_t SolidPhysics::nearest(const Vec2& x) const {
  const auto& x0 = model_->bonds().x0;
  std::size_t best = 0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < x0.size(); ++k)
    if (norm2(x0[k] - x) < d) { d = norm2(x0[k] - x); best = k; }
  return best;
}

std::vector<std::size_t> SolidPhysics::select(const Selection& s, const ParticleStore& p) const {
  std::vector<std::size_t> out;
  const auto& b = model_->bonds();
  if (s.has_at) return {nearest(s.at)};
  const double tol = 1e-9 * l0_;
  std::span<const std::int32_t> region;
  if (s.region >= 0) region = p.field<std::int32_t>("region");
  for (std::size_t k = 0; k < b.size(); ++k) {
    const Vec2 x = b.x0[k];
    if (s.region >= 0 && region[b.particle[k]] != s.region) continue;
    if (s.has_box && (x.x < s.box_min.x - tol || x.x > s.box_max.x + tol || x.y < s.box_min.y - tol ||
                      x.y > s.box_max.y + tol))
      continue;
    out.push_back(k);
  }
  return out;
}

void SolidPhysics::setup(RunContext& ctx) {
  const SceneSpec& scene = ctx.scene;
  ParticleStore& p = ctx.particles;
  l0_ = scene.spacing;
  body_force_ = scene.body_force;
  const auto kind = p.kind();
  const auto mat = p.field<std::int32_t>("material");
  std::vector<std::uint32_t> members;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (kind[i] == Kind::solid) members.push_back(static_cast<std::uint32_t>(i));
  if (members.empty()) fail("the scene has no solid particles; add a region with kind: solid");
  std::vector<Lame> lame;
  std::vector<double> rho, nu;
  std::vector<ViscoPlastic> vp;
  for (auto i : members) {
    const int m = mat[i];
    if (m < 0 || m >= static_cast<int>(scene.materials.size()))
      fail("solid particle " + std::to_string(i) + " has no material; give its region a material");
    const MaterialSpec& ms = scene.materials[static_cast<std::size_t>(m)];
    if (ms.type == MaterialType::fluid || !(ms.young > 0.0) || !(ms.poisson >= 0.0 && ms.poisson < 0.5))
      throw SceneError(ms.loc, "materials." + ms.name,
                       "a solid material needs type elastic or viscoplastic, young > 0 and poisson in [0, 0.5)");
    mat_.push_back(&ms);
    lame.push_back(lame_constants(ms.young, ms.poisson, cfg_.plane));
    rho.push_back(ms.density);
    nu.push_back(ms.poisson);
    ViscoPlastic v;
    if (ms.type == MaterialType::viscoplastic) {
      if (!(ms.fluidity > 0.0) || !std::isfinite(ms.yield_stress))
        throw SceneError(ms.loc, "materials." + ms.name,
                         "a viscoplastic material needs fluidity > 0 (gamma of Eq. 25) and a finite yield_stress");
      v = ViscoPlastic{ms.yield_stress, ms.fluidity, ms.hardening};
      viscoplastic_ = true;
    }
    vp.push_back(v);
  }
  Bonds bonds = build_bonds(p.position(), members, cfg_.re_spacings * l0_, l0_, cfg_.cracks);
  phi_.assign(bonds.size(), 1.0);
  if (cfg_.trapezoid_surface) phi_ = apply_trapezoid_surface(bonds);
  for (std::size_t k = 0; k < rho.size(); ++k) rho[k] *= phi_[k];  // mass of the particle's cell share
  for (std::size_t k = 0; k < bonds.size(); ++k)
    if (!(bonds.n[k] > 0.0))
      fail("solid particle " + std::to_string(bonds.particle[k]) + " at (" + std::to_string(bonds.x0[k].x) + ", " +
           std::to_string(bonds.x0[k].y) + ") has no bonds; it is isolated (by spacing or cracks)");
  model_ = std::make_unique<SolidModel>(std::move(bonds), std::move(lame), std::move(rho), std::move(vp),
                                        cfg_.plane, std::move(nu));
  model_->set_zero_dr_at_fixed(cfg_.zero_dr_at_fixed);
  model_->set_damping(cfg_.damping);
  // Boundaries.
  bool any_fixed = false;
  for (const auto& b : cfg_.boundaries) {
    std::vector<std::size_t> s;
    if (b.type == BoundaryType::body_force && b.select.describe == "all solid particles") {
      s.resize(model_->size());
      for (std::size_t k = 0; k < s.size(); ++k) s[k] = k;
    } else {
      s = select(b.select, p);
    }
    if (s.empty())
      throw SceneError(b.select.loc, b.select.key_path,
                       "the " + b.select.describe + " selects no solid particle; check the coordinates");
    if (b.type == BoundaryType::fixed) {
      for (auto k : s) {
        if (b.fix_x) model_->fix(k, 0, b.value.x);
        if (b.fix_y) model_->fix(k, 1, b.value.y);
      }
      any_fixed = true;
    } else if (b.type == BoundaryType::prescribed) {
      for (auto k : s) {
        const MaterialSpec& ms = *mat_[k];
        const TimoshenkoBeam beam{b.P, b.L, b.h, ms.young, ms.poisson, cfg_.plane};
        const Vec2 rel = model_->bonds().x0[k] - b.origin;
        const Vec2 g = beam.displacement(rel.x, rel.y);  // Eq. (31) at the support
        model_->fix(k, 0, g.x);
        model_->fix(k, 1, g.y);
      }
      any_fixed = true;
    }
    sel_.push_back(std::move(s));
  }
  if (!any_fixed && cfg_.scheme == SolidScheme::static_)
    fail("a static solid needs at least one fixed or prescribed boundary (boundaries: - {type: fixed, ...})");
  // Fields.
  p.add_field<Vec2>("displacement");
  p.add_field<double>("divergence");
  p.add_field<double>("rotation");
  p.add_field<double>("stress_xx");
  p.add_field<double>("stress_yy");
  p.add_field<double>("stress_xy");
  p.add_field<double>("von_mises");
  p.add_field<std::uint8_t>("plastic");
  // Coupling contract: other modules (coupling/) write forces on solid particles here
  // (N per unit thickness, e.g. wall pressure times wetted length); the solid adds them
  // to its loads at every step. Zero unless someone writes it.
  p.add_field<Vec2>("external_force");
  store_ = &p;
  if (cfg_.creep_bar.enabled) probe_k_ = nearest(cfg_.creep_bar.at);
  if (cfg_.frequency.enabled) probe_k_ = nearest(cfg_.frequency.at);
  if (cfg_.creep_crack.enabled) {
    probe_k_ = nearest(cfg_.creep_crack.a);
    probe_b_ = nearest(cfg_.creep_crack.b);
  }
  // Initial state and factorisation.
  try {
    if (cfg_.scheme == SolidScheme::static_) {
      apply_loads(0.0);
      model_->prepare_static(cfg_.solver);
      model_->solve_static();  // the elastic state at t = 0
    } else {
      if (cfg_.initial_static) {
        apply_loads(-std::numeric_limits<double>::infinity());
        model_->prepare_static(cfg_.solver);
        model_->solve_static();
      }
      apply_loads(0.0);
      if (cfg_.scheme == SolidScheme::explicit_) model_->prepare_explicit();
    }
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const SceneError*>(&e)) throw;
    fail(e.what());
  }
  model_->update_stress();
  write_fields(ctx);
  record(ctx.time);  // t = 0: the elastic state (ζ0 of the creep crack)
}

void SolidPhysics::apply_loads(double t) {
  model_->clear_force();
  const auto& x0 = model_->bonds().x0;
  // Body force of the scene (e.g. gravity) on every solid particle: f = ρ g.
  if (body_force_.x != 0.0 || body_force_.y != 0.0)
    for (std::size_t k = 0; k < model_->size(); ++k)
      model_->add_point_force(k, body_force_ * (mat_[k]->density * phi_[k] * model_->volume()));
  if (store_ && store_->has_field("external_force")) {
    const auto ext = store_->field<Vec2>("external_force");
    const auto& part = model_->bonds().particle;
    for (std::size_t k = 0; k < model_->size(); ++k)
      if (ext[part[k]].x != 0.0 || ext[part[k]].y != 0.0) model_->add_point_force(k, ext[part[k]]);
  }
  for (std::size_t q = 0; q < cfg_.boundaries.size(); ++q) {
    const BoundarySpec& b = cfg_.boundaries[q];
    if (b.until >= 0.0 && t >= b.until) continue;
    const auto& s = sel_[q];
    if (b.type == BoundaryType::point_load) {
      for (auto k : s) model_->add_point_force(k, b.value / static_cast<double>(s.size()));
    } else if (b.type == BoundaryType::body_force) {
      for (auto k : s) model_->add_point_force(k, b.value * (mat_[k]->density * phi_[k] * model_->volume()));
    } else if (b.type == BoundaryType::traction) {
      std::vector<Vec2> xs;
      for (auto k : s) xs.push_back(x0[k]);
      // Edge coordinate for the parabolic profile: along the longer extent of the selection.
      Vec2 lo = xs[0], hi = xs[0];
      for (const auto& x : xs) {
        lo = {std::min(lo.x, x.x), std::min(lo.y, x.y)};
        hi = {std::max(hi.x, x.x), std::max(hi.y, x.y)};
      }
      const bool along_y = (hi.y - lo.y) >= (hi.x - lo.x);
      const double mid = along_y ? 0.5 * (lo.y + hi.y) : 0.5 * (lo.x + hi.x);
      const double half = std::max(1e-300, 0.5 * (along_y ? hi.y - lo.y : hi.x - lo.x));
      const Vec2 val = b.value;
      const bool par = b.parabolic;
      const auto traction = [&](const Vec2& x) {
        if (!par) return val;
        const double s_ = ((along_y ? x.y : x.x) - mid) / half;
        return val * (1.0 - s_ * s_);
      };
      if (b.consistent) {
        if (spread_.size() != cfg_.boundaries.size()) spread_.resize(cfg_.boundaries.size());
        if (!spread_[q]) spread_[q] = consistent_traction_shares(model_->bonds(), model_->lame(), s);
      }
      if (!b.consistent || !spread_[q]->straight) {
        const auto F = edge_forces(xs, traction, l0_, b.resultant);
        for (std::size_t m = 0; m < s.size(); ++m) model_->add_point_force(s[m], F[m]);
        continue;
      }
      const TractionSpread& sp = *spread_[q];
      std::vector<std::pair<std::size_t, Vec2>> F;
      Vec2 sum{};
      for (const auto& sh : sp.shares) {
        const Vec2 t_k = traction(xs[sh.edge]);
        F.emplace_back(sh.j, sh.wn * dot(t_k, sp.n) + sh.ws * dot(t_k, sp.s));
        sum += F.back().second;
      }
      if (b.resultant) {  // as edge_forces: scale to the resultant's larger component
        const bool use_x = std::abs(b.resultant->x) >= std::abs(b.resultant->y);
        const double have = use_x ? sum.x : sum.y, want = use_x ? b.resultant->x : b.resultant->y;
        if (have != 0.0)
          for (auto& f : F) f.second *= want / have;
      }
      for (const auto& [j, f] : F) model_->add_point_force(j, f);
    }
  }
}

void SolidPhysics::static_solve_with_fracture(double t, double dt) {
  if (fracture_time_) return;  // a separated solid holds its last state
  if (viscoplastic_) {
    // Eqs. (25)-(29), sub-cycled: the update uses the stress of the elastic calculation
    // (explicit in σ), stable for dt E γ < 2; sub-steps keep dt E γ <= 1.
    double eg = 0.0;
    for (std::size_t k = 0; k < model_->size(); ++k) eg = std::max(eg, mat_[k]->young * mat_[k]->fluidity);
    const int n = eg > 0.0 ? std::max(1, static_cast<int>(std::ceil(dt * eg - 1e-12))) : 1;
    for (int k = 0; k < n; ++k) model_->viscoplastic_step(dt / n);
  } else {
    model_->solve_static();
  }
  if (!(cfg_.fracture_strain > 0.0)) return;
  // Fracture: break every bond above the critical strain, re-factorise, re-solve, until
  // no bond breaks; a solid that can no longer carry its load has failed at t.
  for (int it = 0; it < 10000; ++it) {
    if (model_->break_bonds(cfg_.fracture_strain) == 0) return;
    try {
      model_->prepare_static(cfg_.solver);
    } catch (const std::runtime_error&) {
      fracture_time_ = t;
      return;
    }
    model_->solve_static();
    double umax = 0.0;
    for (const auto& u : model_->displacement()) umax = std::max(umax, norm(u));
    if (!std::isfinite(umax) || umax > 1e3 * l0_) { fracture_time_ = t; return; }
  }
}

void SolidPhysics::step(RunContext& ctx, double dt) {
  const double t1 = ctx.time + dt;
  apply_loads(t1);
  switch (cfg_.scheme) {
    case SolidScheme::static_:
      static_solve_with_fracture(t1, dt);
      substeps_last_ = 1;
      break;
    case SolidScheme::explicit_: {
      // Sub-cycling inside the driver's step, each sub-step below the stability limit.
      const double dc = cfg_.cfl * model_->critical_dt();
      const int n = std::max(1, static_cast<int>(std::ceil(dt / dc - 1e-12)));
      for (int k = 0; k < n; ++k) model_->explicit_step(dt / n);
      substeps_last_ = n;
      break;
    }
    case SolidScheme::newmark:
      if (!newmark_ready_ || std::abs(dt - newmark_dt_) > 1e-12 * dt) {
        try {
          model_->prepare_newmark(dt, cfg_.beta, cfg_.gamma, cfg_.solver);
        } catch (const std::runtime_error& e) {
          fail(e.what());
        }
        newmark_ready_ = true;
        newmark_dt_ = dt;
      }
      model_->newmark_step();
      substeps_last_ = 1;
      break;
  }
  // After fracture the solid holds its last equilibrium (the failing solve is none).
  if (fracture_time_) return;
  model_->update_stress();
  write_fields(ctx);
  record(t1);
}

void SolidPhysics::record(double t) {
  const auto u = model_->displacement();
  if (cfg_.creep_bar.enabled) {
    const Vec2 v = u[probe_k_];
    series_.emplace_back(t, cfg_.creep_bar.component == 0 ? v.x : v.y);
  } else if (cfg_.frequency.enabled) {
    series_.emplace_back(t, u[probe_k_].y);
    energy_.emplace_back(t, model_->kinetic_energy() + model_->elastic_energy());
  } else if (cfg_.creep_crack.enabled) {
    // ζ: the opening of the two probe particles along the line a -> b (Fig. 14 reading:
    // crack opening displacement at the crack centre).
    const auto& x0 = model_->bonds().x0;
    const Vec2 d = x0[probe_b_] - x0[probe_k_];
    series_.emplace_back(t, dot(u[probe_b_] - u[probe_k_], d / norm(d)));
  }
}

void SolidPhysics::write_fields(RunContext& ctx) {
  ParticleStore& p = ctx.particles;
  auto disp = p.field<Vec2>("displacement");
  auto dv = p.field<double>("divergence");
  auto rot = p.field<double>("rotation");
  auto sx = p.field<double>("stress_xx");
  auto sy = p.field<double>("stress_yy");
  auto sxy = p.field<double>("stress_xy");
  auto vm = p.field<double>("von_mises");
  auto pl = p.field<std::uint8_t>("plastic");
  auto pos = p.position();
  const auto& b = model_->bonds();
  const auto u = model_->displacement();
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t i = b.particle[k];
    disp[i] = u[k];
    dv[i] = model_->divergence()[k];
    rot[i] = model_->rotation()[k];
    sx[i] = model_->stress()[k].xx;
    sy[i] = model_->stress()[k].yy;
    sxy[i] = model_->stress()[k].xy;
    vm[i] = model_->von_mises_stress()[k];
    pl[i] = model_->plastic()[k];
    if (cfg_.move_particles) pos[i] = b.x0[k] + u[k];
  }
}

void SolidPhysics::permuted(std::span<const std::uint32_t> new_to_old) {
  if (!model_) return;
  std::vector<std::uint32_t> old_to_new(new_to_old.size());
  for (std::size_t i = 0; i < new_to_old.size(); ++i) old_to_new[new_to_old[i]] = static_cast<std::uint32_t>(i);
  for (auto& k : model_->bonds().particle) k = old_to_new[k];
}

namespace {

void put_series(StateWriter& w, const std::vector<std::pair<double, double>>& s) {
  std::vector<double> flat;
  flat.reserve(2 * s.size());
  for (const auto& [t, v] : s) { flat.push_back(t); flat.push_back(v); }
  w.put_vector(flat);
}

void get_series(StateReader& r, std::vector<std::pair<double, double>>& s) {
  std::vector<double> flat;
  r.get_vector(flat);
  if (flat.size() % 2 != 0) r.fail("a solid time series with an odd number of values");
  s.clear();
  for (std::size_t k = 0; k < flat.size(); k += 2) s.emplace_back(flat[k], flat[k + 1]);
}

}  // namespace

void SolidPhysics::save_state(StateWriter& w) const {
  if (!model_) return;  // not set up: nothing to save
  w.put<std::uint8_t>(newmark_ready_ ? 1 : 0);
  w.put(newmark_dt_);
  w.put(substeps_last_);
  w.put<std::uint8_t>(fracture_time_ ? 1 : 0);
  w.put(fracture_time_.value_or(0.0));
  put_series(w, series_);
  put_series(w, energy_);
  model_->save_state(w);
}

void SolidPhysics::load_state(StateReader& r) {
  if (!model_) r.fail("the solid module was not set up before its state was loaded");
  newmark_ready_ = r.get<std::uint8_t>() != 0;
  r.get(newmark_dt_);
  r.get(substeps_last_);
  const bool fractured = r.get<std::uint8_t>() != 0;
  const double tf = r.get<double>();
  fracture_time_ = fractured ? std::optional<double>(tf) : std::nullopt;
  get_series(r, series_);
  get_series(r, energy_);
  model_->load_state(r);
}

namespace {

// Zero crossings (upward) of v(t) − mean, linear interpolation; frequency in Hz.
double measured_frequency(const std::vector<std::pair<double, double>>& s) {
  if (s.size() < 4) return 0.0;
  double mean = 0.0;
  for (const auto& [t, v] : s) mean += v;
  mean /= static_cast<double>(s.size());
  std::vector<double> up;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double a = s[k - 1].second - mean, b = s[k].second - mean;
    if (a < 0.0 && b >= 0.0) up.push_back(s[k - 1].first + (s[k].first - s[k - 1].first) * (-a) / (b - a));
  }
  if (up.size() < 2) return 0.0;
  return static_cast<double>(up.size() - 1) / (up.back() - up.front());
}

}  // namespace

void SolidPhysics::checks(const RunContext&, std::vector<Check>& out) const {
  if (!model_) return;
  const auto& b = model_->bonds();
  const auto u = model_->displacement();
  if (cfg_.timoshenko.enabled) {
    const auto& c = cfg_.timoshenko;
    const std::size_t tip = nearest(c.origin + Vec2{c.L, 0.0});
    const MaterialSpec& ms = *mat_[tip];
    const TimoshenkoBeam beam{c.P, c.L, c.h, ms.young, ms.poisson, cfg_.plane};
    const Vec2 xt = b.x0[tip] - c.origin;
    out.push_back(Check::make("solid.cantilever_tip_deflection", u[tip].y, beam.displacement(xt.x, xt.y).y, c.tolerance, true,
                              "v(L, 0) against Timoshenko PL^3/(3EI) + (1+nu)PLh^2/(4EI) (refdata README); "
                              "issue 3 asks <= 1% from about 200 particles"));
    double es = 0.0, et = 0.0, smax = 0.0, tmax = 0.0;
    const double margin = c.edge_margin * l0_;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const Vec2 x = b.x0[k] - c.origin;
      if (std::abs(x.x - c.stress_x) > 0.5 * l0_) continue;
      if (std::abs(x.y) > 0.5 * c.h - margin + 1e-9 * l0_) continue;
      const Sym2& s = model_->stress()[k];
      es = std::max(es, std::abs(s.xx - beam.sigma_xx(x.x, x.y)));
      et = std::max(et, std::abs(s.xy - beam.tau_xy(x.y)));
    }
    smax = std::abs(beam.sigma_xx(c.stress_x, 0.5 * c.h));
    tmax = std::abs(beam.tau_xy(0.0));
    out.push_back(Check::make("solid.cantilever_sigma_xx", es / smax, 0.0, c.stress_tolerance, false,
                              "max |sigma_x - theory| / max|sigma_x theory| on x = stress_x, |y| <= h/2 - margin"));
    out.push_back(Check::make("solid.cantilever_tau_xy", et / tmax, 0.0, c.stress_tolerance, false,
                              "max |tau_xy - theory| / tau_max on x = stress_x, |y| <= h/2 - margin"));
  }
  if (cfg_.fe_reference.enabled) {
    const auto& c = cfg_.fe_reference;
    std::ifstream in(c.file);
    std::string line;
    double err = 0.0, umax = 0.0;
    const std::size_t centre = nearest(c.origin);
    int matched = 0;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#' || line[0] == 'y') continue;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream ss(line);
      double y, ux, uy;
      if (!(ss >> y >> ux >> uy)) continue;
      const std::size_t k = nearest(Vec2{c.x, y});
      if (norm(b.x0[k] - Vec2{c.x, y}) > 0.5 * l0_) continue;  // no particle at this y
      const Vec2 d = u[k] - u[centre];
      err = std::max({err, std::abs(d.x - ux), std::abs(d.y - uy)});
      umax = std::max(umax, std::abs(ux));
      ++matched;
    }
    out.push_back(Check::make("solid.tensile_plate_fe_max_error", matched > 0 ? err / umax : 1e300, 0.0,
                              c.tolerance, false,
                              "max over the edge of |u - u_FE| / max|ux_FE| (" + std::to_string(matched) +
                                  " reference points; tensile_plate_fe_reference.csv)"));
  }
  if (cfg_.creep_bar.enabled && !series_.empty()) {
    const auto& c = cfg_.creep_bar;
    const MaterialSpec& ms = *mat_[probe_k_];
    double err = 0.0;
    for (const auto& [t, v] : series_) {
      if (t <= 0.0) continue;
      const double ref = c.length * (c.stress / ms.young + ms.fluidity * (c.stress - c.yield_stress) * t);
      err = std::max(err, std::abs(std::abs(v) - ref) / std::abs(ref));
    }
    out.push_back(Check::make("solid.viscoplastic_bar_end_displacement", err, 0.0, c.tolerance, false,
                              "max over output times of |u - l[s/E + gamma (s - sY) t]| / u_ref"));
  }
  if (cfg_.frequency.enabled) {
    const auto& c = cfg_.frequency;
    const MaterialSpec& ms = *mat_[probe_k_];
    const double E = cfg_.plane == Plane::stress ? ms.young : ms.young / (1.0 - ms.poisson * ms.poisson);
    const double I = c.h * c.h * c.h / 12.0, A = c.h, beta_l = 1.8751040687119611;
    const double f_eb = beta_l * beta_l / (2.0 * 3.14159265358979323846) *
                        std::sqrt(E * I / (ms.density * A * std::pow(c.L, 4)));
    out.push_back(Check::make("solid.cantilever_first_frequency", measured_frequency(series_), f_eb, c.tolerance,
                              true, "first bending frequency against Euler-Bernoulli clamped-free (1.8751^2/2pi) "
                                    "sqrt(EI/(rho A L^4))"));
    double growth = 0.0;
    if (!energy_.empty() && energy_.front().second > 0.0)
      for (const auto& [t, e] : energy_) growth = std::max(growth, e / energy_.front().second - 1.0);
    out.push_back(Check::make("solid.energy_growth", growth, 0.0, c.energy_tolerance, false,
                              "max over time of E(t)/E(0) - 1, E = kinetic + elastic"));
  }
  if (cfg_.creep_crack.enabled) {
    out.push_back(Check::make("solid.creep_crack_fractured", fracture_time_ ? 1.0 : 0.0, 1.0, 0.0, false,
                              fracture_time_ ? "fracture at t_f = " + std::to_string(*fracture_time_)
                                             : std::string("no fracture within the run")));
  }
}

void SolidPhysics::finish(RunContext& ctx) {
  if (ctx.out_dir.empty() || series_.empty()) return;
  std::ostringstream os;
  os.precision(10);
  if (cfg_.creep_crack.enabled) {
    const double tf = fracture_time_ ? *fracture_time_ : series_.back().first;
    const double z0 = series_.front().second;
    os << "# creep crack: zeta = opening of the probe particles a, b along a->b; zeta0 = the elastic value "
          "at the first step; Phi = 0.25 (zeta - zeta0)/zeta0 (Eq. 35); t_f = fracture time\n";
    os << "t,t_over_tf,zeta,Phi\n";
    for (const auto& [t, z] : series_) os << t << ',' << t / tf << ',' << z << ',' << 0.25 * (z - z0) / z0 << '\n';
    write_file_atomic(ctx.out_dir / "solid_creep_crack.csv", os.str());
    std::vector<std::pair<double, double>> pts;
    for (const auto& [t, z] : series_) pts.emplace_back(t / tf, 0.25 * (z - z0) / z0);
    write_file_atomic(ctx.out_dir / "solid_creep_crack.svg",
                      svg_line_plot("creep crack: normalised opening (Eq. 35) against t/t_f", "t / t_f",
                                    "Phi = 0.25 (zeta - zeta0)/zeta0", pts));
  } else {
    os << "t,value\n";
    for (const auto& [t, v] : series_) os << t << ',' << v << '\n';
    write_file_atomic(ctx.out_dir / "solid_probe.csv", os.str());
  }
}

void register_solid(PhysicsRegistry& r) {
  r.add("solid", [](const PhysicsSection& section, const SceneSpec& scene) -> std::unique_ptr<Physics> {
    return std::make_unique<SolidPhysics>(read_solid_config(section, scene), section);
  });
}

}  // namespace mpsfsi
