#include "solid/solid_physics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/io/atomic_file.hpp"
#include "common/io/csv_number.hpp"
#include "solid/analytic.hpp"
#include "solid/loads.hpp"
#include "solid/register_solid.hpp"
#include "solid/surface_correction.hpp"

namespace mpsfsi {

SolidPhysics::SolidPhysics(SolidConfig cfg, const PhysicsSection& section)
    : cfg_(std::move(cfg)), section_(section) {}

void SolidPhysics::fail(const std::string& what) const {
  throw SceneError(section_.loc, section_.key_path, what);
}

// A static run's fracture stopped the solid's updates without a word: the fields and
// probes after t_f hold the last equilibrium, which read as an intact solid.
std::vector<std::string> SolidPhysics::events() const {
  if (!fracture_time_) return {};
  return {"solid: fracture at t_f = " + csv_number(*fracture_time_) +
          " s: the bonds over fracture.max_strain broke until the solid could no longer carry its load; from "
          "then on it holds its last equilibrium (the fields and probes after t_f are that state)"};
}

std::vector<std::pair<std::string, double>> SolidPhysics::radii() const {
  return {{"re", cfg_.re_spacings * l0_}};  // the bonds' r_e, printed as solid.re
}

std::size_t SolidPhysics::nearest(const Vec2& x) const {
  const auto& x0 = model_->bonds().x0;
  std::size_t best = 0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < x0.size(); ++k)
    if (norm2(x0[k] - x) < d) { d = norm2(x0[k] - x); best = k; }
  return best;
}

void SolidPhysics::check_on_solid(const Vec2& at, std::size_t k, const ScenePlace& place) const {
  const Vec2 x = model_->bonds().x0[k];
  if (norm(x - at) <= l0_ * (1.0 + 1e-9)) return;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "no solid particle within one spacing (%g) of (%g, %g); the nearest is at (%g, %g), %g away: "
                "give a point on the solid",
                l0_, at.x, at.y, x.x, x.y, norm(x - at));
  place.fail(buf);
}

std::vector<std::size_t> SolidPhysics::select(const Selection& s, const ParticleStore& p) const {
  std::vector<std::size_t> out;
  const auto& b = model_->bonds();
  if (s.has_at) {
    const std::size_t k = nearest(s.at);
    check_on_solid(s.at, k, {s.loc, s.key_path + ".at"});
    return {k};
  }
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
      // fluidity = 0 (the scene format's bound, [0, inf)): a material that never flows, elastic.
      if (!(ms.fluidity >= 0.0) || !std::isfinite(ms.yield_stress))
        throw SceneError(ms.loc, "materials." + ms.name,
                         "a viscoplastic material needs fluidity >= 0 (gamma of Eq. 25; 0: it never flows) and a "
                         "finite yield_stress");
      v = ViscoPlastic{ms.yield_stress, ms.fluidity, ms.hardening};
      if (ms.fluidity > 0.0) viscoplastic_ = true;
      if (ms.fluidity > 0.0 && cfg_.scheme != SolidScheme::static_)
        cfg_.scheme_place.fail("the visco-plastic material '" + ms.name + "' flows only under scheme: static (the "
                               "visco-plastic update, Eqs. 25-29, follows each equilibrium solve); with a dynamic "
                               "scheme it would stay elastic: use scheme: static, or type: elastic");
    }
    vp.push_back(v);
  }
  Bonds bonds = build_bonds(p.position(), members, cfg_.re_spacings * l0_, l0_, cfg_.cracks);
  check_cracks_cut(bonds);
  warn_bonds_across_gaps(bonds, scene, p.field<std::int32_t>("region"));
  phi_.assign(bonds.size(), 1.0);
  if (cfg_.surface == SurfaceModel::trapezoid) phi_ = apply_trapezoid_surface(bonds);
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
  // Which boundary fixed each dof: two supports that give one particle different values
  // were resolved by the last one, silently (the same value twice, a shared corner, is fine).
  std::vector<int> owner(2 * model_->size(), -1);
  const auto fix = [&](std::size_t q, std::size_t k, int c, double value) {
    const std::size_t d = 2 * k + static_cast<std::size_t>(c);
    const double was = model_->prescribed()[d];
    if (owner[d] >= 0 && std::abs(was - value) > 1e-12 * std::max(std::abs(was), std::abs(value))) {
      const BoundarySpec& b = cfg_.boundaries[q];
      const Vec2 x = model_->bonds().x0[k];
      throw SceneError(b.select.loc, b.select.key_path,
                       "this support and boundaries[" + std::to_string(owner[d]) + "] both fix u" +
                           (c == 0 ? "x" : "y") + " of particle " + std::to_string(model_->bonds().particle[k]) +
                           " at (" + csv_number(x.x) + ", " + csv_number(x.y) + "), to " + csv_number(value) +
                           " and " + csv_number(was) + "; select each particle in one support only (or give both "
                           "the same value)");
    }
    owner[d] = static_cast<int>(q);
    model_->fix(k, c, value);
  };
  for (std::size_t q = 0; q < cfg_.boundaries.size(); ++q) {
    const BoundarySpec& b = cfg_.boundaries[q];
    std::vector<std::size_t> s;
    if (b.type == BoundaryType::body_force && b.select.describe == "all solid particles") {
      s.resize(model_->size());
      for (std::size_t k = 0; k < s.size(); ++k) s[k] = k;
    } else {
      s = select(b.select, p);
    }
    if (s.empty()) {
      const RegionSpec* g = b.select.region >= 0 ? &scene.regions[static_cast<std::size_t>(b.select.region)] : nullptr;
      if (g && g->kind != Kind::solid)
        throw SceneError(b.select.loc, b.select.key_path,
                         "the " + b.select.describe + " is a " + std::string(kind_name(g->kind)) +
                             " region, not a solid one; a solid boundary selects solid particles: name a solid "
                             "region, or a box or point on the solid");
      throw SceneError(b.select.loc, b.select.key_path,
                       "the " + b.select.describe + " selects no solid particle; check the coordinates");
    }
    if (b.type == BoundaryType::traction) {
      // A traction acts on the surface: a selected particle with all its lattice
      // neighbours (n_i = n0) lies inside the solid (a box drawn over an area, not
      // along the loaded edge), and the load would be spread over the area.
      const Bonds& bo = model_->bonds();
      std::size_t inside = 0, first = 0;
      for (auto k : s)
        if (bo.n[k] >= bo.n0 * (1.0 - 1e-9) && inside++ == 0) first = k;
      if (inside > 0)
        throw SceneError(b.select.loc, b.select.key_path,
                         "a traction acts on the solid's surface, and the " + b.select.describe + " selects " +
                             std::to_string(inside) + " particle(s) inside the solid, e.g. particle " +
                             std::to_string(bo.particle[first]) + " at (" + csv_number(bo.x0[first].x) + ", " +
                             csv_number(bo.x0[first].y) +
                             "); select only the particles of the loaded edge (a box of zero width along it), "
                             "or use a body_force for a load on the volume");
    }
    if (b.type == BoundaryType::fixed) {
      for (auto k : s) {
        if (b.fix_x) fix(q, k, 0, b.value.x);
        if (b.fix_y) fix(q, k, 1, b.value.y);
      }
      any_fixed = true;
    } else if (b.type == BoundaryType::prescribed) {
      for (auto k : s) {
        const MaterialSpec& ms = *mat_[k];
        const TimoshenkoBeam beam{b.P, b.L, b.h, ms.young, ms.poisson, cfg_.plane};
        const Vec2 rel = model_->bonds().x0[k] - b.origin;
        const Vec2 g = beam.displacement(rel.x, rel.y);  // Eq. (31) at the support
        fix(q, k, 0, g.x);
        fix(q, k, 1, g.y);
      }
      any_fixed = true;
    }
    sel_.push_back(std::move(s));
  }
  if (!any_fixed && cfg_.scheme == SolidScheme::static_)
    fail("a static solid needs at least one fixed or prescribed boundary (boundaries: - {type: fixed, ...})");
  if (cfg_.surface == SurfaceModel::ghost) setup_ghost_surface();
  check_loads_on_supports();  // solid_physics_check_scene.cpp (after the ghosts' own, more specific, errors)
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
  check_the_checks();  // their points, beams and bars are the solid's (solid_physics_check_scene.cpp)
  if (cfg_.creep_bar.enabled) probe_k_ = nearest(cfg_.creep_bar.at);
  if (cfg_.frequency.enabled) probe_k_ = nearest(cfg_.frequency.at);
  if (cfg_.creep_crack.enabled) {
    probe_k_ = nearest(cfg_.creep_crack.a);
    probe_b_ = nearest(cfg_.creep_crack.b);
    if (probe_b_ == probe_k_)  // ζ would be 0 and Φ = 0/0
      cfg_.creep_crack.b_place.fail(
          "a and b name the same solid particle; zeta is the distance between two particles across the crack "
          "(Fig. 14): give b on the other side");
  }
  // Initial state and factorisation.
  try {
    if (cfg_.scheme == SolidScheme::static_) {
      apply_loads(0.0);
      model_->prepare_static(linear_solver());
      model_->solve_static();  // the elastic state at t = 0
    } else {
      if (cfg_.initial_static) {
        apply_loads(-std::numeric_limits<double>::infinity());
        model_->prepare_static(linear_solver());
        model_->solve_static();
      }
      apply_loads(0.0);
      if (cfg_.scheme == SolidScheme::explicit_) model_->prepare_explicit();
    }
    check_substeps(scene);  // solid_physics_check_scene.cpp
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const SceneError*>(&e)) throw;
    fail(std::string(e.what()) +
         (cfg_.cracks.empty() ? "" : "; with cracks, check that none cuts a part of the solid off its supports"));
  }
  model_->update_stress();
  write_fields(ctx);
  record(ctx.time);  // t = 0: the elastic state (ζ0 of the creep crack)
}

void SolidPhysics::apply_loads(double t) {
  model_->clear_force();
  const auto& x0 = model_->bonds().x0;
  std::span<double> f = model_->force();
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
      if (q < ghost_traction_load_.size() && !ghost_traction_load_[q].empty()) {  // surface: ghost
        for (std::size_t d = 0; d < f.size(); ++d) f[d] += ghost_traction_load_[q][d];
        std::span<double> dr = model_->dr_offset();
        for (std::size_t d = 0; d < dr.size(); ++d) dr[d] += ghost_traction_dr_[q][d];
        continue;
      }
      std::vector<Vec2> xs;
      for (auto k : s) xs.push_back(x0[k]);
      const auto traction = traction_profile(b.value, b.parabolic, xs);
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
      std::vector<Vec2> F;
      for (const auto& sh : sp.shares) {
        const Vec2 t_k = traction(xs[sh.edge]);
        F.push_back(sh.wn * dot(t_k, sp.n) + sh.ws * dot(t_k, sp.s));
      }
      if (b.resultant) scale_to_resultant(F, *b.resultant);
      for (std::size_t m = 0; m < F.size(); ++m) model_->add_point_force(sp.shares[m].j, F[m]);
    }
  }
}

void SolidPhysics::static_solve_with_fracture(double t, double dt) {
  if (fracture_time_) return;  // a separated solid holds its last state
  if (viscoplastic_) {
    // Eqs. (25)-(29), sub-cycled: the update uses the stress of the elastic calculation
    // (explicit in σ), stable for dt E γ < 2; sub-steps keep dt E γ <= 1.
    const auto n = static_cast<long long>(viscoplastic_substeps(dt));
    for (long long k = 0; k < n; ++k) model_->viscoplastic_step(dt / static_cast<double>(n));
  } else {
    model_->solve_static();
  }
  if (!(cfg_.fracture_strain > 0.0)) return;
  // Fracture: break every bond above the critical strain, re-factorise, re-solve, until
  // no bond breaks; a solid that can no longer carry its load has failed at t.
  for (int it = 0; it < 10000; ++it) {
    if (model_->break_bonds(cfg_.fracture_strain) == 0) return;
    try {
      model_->prepare_static(linear_solver());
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
      const int n = static_cast<int>(explicit_substeps(dt));  // <= kMaxSolidSubsteps (setup)
      for (int k = 0; k < n; ++k) model_->explicit_step(dt / n);
      substeps_last_ = n;
      break;
    }
    case SolidScheme::newmark:
      if (!newmark_ready_ || std::abs(dt - newmark_dt_) > 1e-12 * dt) {
        try {
          model_->prepare_newmark(dt, cfg_.beta, cfg_.gamma, linear_solver());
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
  check_finite(ctx);  // a non-finite displacement stops the run (BlowUp)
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

void register_solid(PhysicsRegistry& r) {
  r.add("solid", [](const PhysicsSection& section, const SceneSpec& scene) -> std::unique_ptr<Physics> {
    return std::make_unique<SolidPhysics>(read_solid_config(section, scene), section);
  });
}

}  // namespace mpsfsi
