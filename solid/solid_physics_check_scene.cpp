// SolidPhysics: the scene's checks and cracks against the solid they name (setup). A
// check's points lie on the solid, its beam or bar is the solid's, its edge is an edge;
// a crack cuts bonds; a creep bar's yield stress is its material's. Each mismatch is a
// SceneError at the key, instead of a run compared with another solid's theory.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "common/io/csv_number.hpp"
#include "solid/loads.hpp"
#include "solid/solid_physics.hpp"

namespace mpsfsi {

namespace {

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double s = std::clamp(dot(p - a, d) / norm2(d), 0.0, 1.0);
  return norm(p - (a + s * d));
}

}  // namespace

void SolidPhysics::check_cracks_cut(const Bonds& b) const {
  // A crack that cuts no bond (drawn off the solid, or along a row of bonds) would
  // change nothing; say so instead of running the uncracked solid.
  for (std::size_t c = 0; c < cfg_.cracks.size(); ++c) {
    bool cuts = false;
    for (std::size_t k = 0; k < b.size() && !cuts; ++k)
      for (std::size_t e = b.offset[k]; e < b.offset[k + 1] && !cuts; ++e)
        cuts = segments_cross(b.x0[k], b.x0[b.j[e]], cfg_.cracks[c].a, cfg_.cracks[c].b);
    if (!cuts)
      cfg_.crack_places[c].fail("the crack from (" + csv_number(cfg_.cracks[c].a.x) + ", " +
                                csv_number(cfg_.cracks[c].a.y) + ") to (" + csv_number(cfg_.cracks[c].b.x) + ", " +
                                csv_number(cfg_.cracks[c].b.y) +
                                ") cuts no bond of the solid: it lies off the solid or along its particles; "
                                "draw it across the solid, between rows of particles");
  }
  // A crack through a particle's centre cuts only the bonds that jump over the particle
  // (a bond that ends on the crack line is not across it), so the crack barely opens.
  for (std::size_t c = 0; c < cfg_.cracks.size(); ++c)
    for (std::size_t k = 0; k < b.size(); ++k)
      if (distance_to_segment(b.x0[k], cfg_.cracks[c].a, cfg_.cracks[c].b) <= 1e-6 * l0_)
        cfg_.crack_places[c].fail("the crack from (" + csv_number(cfg_.cracks[c].a.x) + ", " +
                                  csv_number(cfg_.cracks[c].a.y) + ") to (" + csv_number(cfg_.cracks[c].b.x) + ", " +
                                  csv_number(cfg_.cracks[c].b.y) + ") passes through the centre of particle " +
                                  std::to_string(b.particle[k]) + " at (" + csv_number(b.x0[k].x) + ", " +
                                  csv_number(b.x0[k].y) +
                                  "), which cuts only the bonds that jump over it; draw the crack between rows of "
                                  "particles (move it by half a spacing, " + csv_number(0.5 * l0_) + ")");
}

void SolidPhysics::check_the_checks() const {
  for (const ParticlePoint& q : cfg_.particle_points) check_on_solid(q.at, nearest(q.at), q.place);
  // The solid's extent: its particles' bounding box.
  const auto& x0 = model_->bonds().x0;
  Vec2 lo = x0.front(), hi = lo;
  for (const Vec2& x : x0) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y)};
  }
  const double within = l0_ * (1.0 + 1e-9);  // one spacing
  // A beam check's L and h are the solid's length and depth (within a spacing): a
  // changed beam with the check left as it was compared the run with another beam's
  // theory.
  auto beam_is_the_solid = [&](double L, double h, const ScenePlace& L_place, const ScenePlace& h_place) {
    const bool l_off = std::abs(hi.x - lo.x - L) > within;
    if (l_off || std::abs(hi.y - lo.y - h) > within)
      (l_off ? L_place : h_place)
          .fail("the check's beam is " + csv_number(L) + " long and " + csv_number(h) +
                " deep, and the solid's particles span " + csv_number(hi.x - lo.x) + " in x and " +
                csv_number(hi.y - lo.y) + " in y; give the check the solid's L and h");
  };
  if (cfg_.timoshenko.enabled) {
    const TimoshenkoCheck& c = cfg_.timoshenko;
    beam_is_the_solid(c.L, c.h, c.L_place, c.h_place);
  }
  if (cfg_.frequency.enabled) {
    const FrequencyCheck& c = cfg_.frequency;
    beam_is_the_solid(c.L, c.h, c.L_place, c.h_place);
  }
  if (cfg_.timoshenko.enabled) {
    const TimoshenkoCheck& c = cfg_.timoshenko;
    const double x = c.origin.x + c.stress_x;
    if (x < lo.x - 0.5 * l0_ || x > hi.x + 0.5 * l0_)
      c.stress_x_place.fail("stress_x = " + csv_number(c.stress_x) + " (from the origin, x = " + csv_number(x) +
                            ") is outside the beam, whose particles span x = " + csv_number(lo.x) + " to " +
                            csv_number(hi.x) + "; give a section inside the beam (the default is L/2)");
  }
  if (cfg_.fe_reference.enabled) {  // every row's y lies on the edge
    const FeReferenceCheck& c = cfg_.fe_reference;
    for (const auto& row : c.rows)
      if (row[0] < lo.y - 0.5 * l0_ || row[0] > hi.y + 0.5 * l0_)
        c.file_place.fail("'" + c.file + "' has a row at y = " + csv_number(row[0]) +
                          ", off the edge (the solid's particles span y = " + csv_number(lo.y) + " to " +
                          csv_number(hi.y) + "); give the reference of this solid's edge");
  }
  if (cfg_.fe_reference.enabled) {  // the reference is the displacement of a loaded edge
    const double x = cfg_.fe_reference.x;
    if (std::abs(x - lo.x) > 0.5 * l0_ && std::abs(x - hi.x) > 0.5 * l0_)
      cfg_.fe_reference.x_place.fail("x = " + csv_number(x) + " is not an edge of the solid (its particles span x = " +
                                     csv_number(lo.x) + " to " + csv_number(hi.x) +
                                     "); the reference holds the displacements of the loaded edge: give its x");
  }
  if (cfg_.creep_bar.enabled) {
    const CreepBarCheck& c = cfg_.creep_bar;
    // The bar's length along the check's component.
    const double span = c.component == 0 ? hi.x - lo.x : hi.y - lo.y;
    if (std::abs(span - c.length) > within)
      c.length_place.fail("the check's bar is " + csv_number(c.length) + " long, and the solid's particles span " +
                          csv_number(span) + " along " + (c.component == 0 ? "x" : "y") +
                          "; give the check the bar's length");
    const MaterialSpec& ms = *mat_[nearest(c.at)];
    // The reference is the 1D law for H = 0 in uniaxial stress.
    if (ms.hardening != 0.0)
      c.place.fail("the reference u(t) = l[s/E + gamma (s - sY) t] is that of a material without hardening, and '" +
                   ms.name + "' has hardening " + csv_number(ms.hardening) +
                   "; set hardening: 0 or remove the check");
    if (cfg_.plane == Plane::strain && ms.poisson != 0.0)
      c.place.fail("the reference u(t) = l[s/E + gamma (s - sY) t] is that of a bar in uniaxial stress; in plane "
                   "strain with poisson " + csv_number(ms.poisson) +
                   " the bar is not: use plane: stress (or poisson: 0), or remove the check");
    if (!std::isnan(c.yield_stress) && c.yield_stress != ms.yield_stress)
      c.yield_place.fail("the check's yield stress " + csv_number(c.yield_stress) +
                         " is not that of the bar's material '" + ms.name + "' (" + csv_number(ms.yield_stress) +
                         "); the reference u(t) = l[s/E + gamma (s - sY) t] is the material's law: remove the key "
                         "(it defaults to the material's) or make the two equal");
  }
}

void SolidPhysics::check_loads_on_supports() const {
  // A load on a particle fixed in the loaded component goes to the support's reaction:
  // a point load there vanished from the solid without a word, and so did a traction
  // whose every loaded particle is held. A support inside a loaded edge (creep_crack's
  // rigid-body stop at (0, -232)) takes its particle's share, as a support does: accepted.
  const auto fixed = model_->fixed();
  const auto& x0 = model_->bonds().x0;
  for (std::size_t q = 0; q < cfg_.boundaries.size(); ++q) {
    const BoundarySpec& b = cfg_.boundaries[q];
    if (b.type != BoundaryType::point_load && b.type != BoundaryType::traction) continue;
    std::vector<Vec2> xs;
    for (auto k : sel_[q]) xs.push_back(x0[k]);
    const auto profile = traction_profile(b.value, b.parabolic, xs);
    for (int c = 0; c < 2; ++c) {
      std::size_t loaded = 0, held = 0, first = 0;
      for (auto k : sel_[q]) {
        const Vec2 load = b.type == BoundaryType::point_load ? b.value : profile(x0[k]);
        if ((c == 0 ? load.x : load.y) == 0.0) continue;
        ++loaded;
        if (fixed[2 * k + static_cast<std::size_t>(c)] && held++ == 0) first = k;
      }
      if (held == 0 || (b.type == BoundaryType::traction && held < loaded)) continue;
      std::string by = "a support";
      for (std::size_t s = 0; s < cfg_.boundaries.size(); ++s)
        if ((cfg_.boundaries[s].type == BoundaryType::fixed || cfg_.boundaries[s].type == BoundaryType::prescribed) &&
            std::find(sel_[s].begin(), sel_[s].end(), first) != sel_[s].end())
          by = "boundaries[" + std::to_string(s) + "]";
      throw SceneError(b.select.loc, b.select.key_path,
                       std::string(b.type == BoundaryType::traction ? "every particle of the traction" : "the load") +
                           " acts on particle " + std::to_string(model_->bonds().particle[first]) + " at (" +
                           csv_number(x0[first].x) + ", " + csv_number(x0[first].y) + "), which " + by + " fixes in " +
                           (c == 0 ? "x" : "y") + ", the loaded component, so the support would take the load; load "
                           "free particles (move the load or shrink the support)");
    }
  }
}

double SolidPhysics::explicit_substeps(double dt) const {
  const double dc = cfg_.cfl * model_->critical_dt();
  if (!(dc > 0.0)) return std::numeric_limits<double>::infinity();
  return std::max(1.0, std::ceil(dt / dc - 1e-12));
}

double SolidPhysics::viscoplastic_substeps(double dt) const {
  double eg = 0.0;
  for (std::size_t k = 0; k < model_->size(); ++k) eg = std::max(eg, mat_[k]->young * mat_[k]->fluidity);
  return eg > 0.0 ? std::max(1.0, std::ceil(dt * eg - 1e-12)) : 1.0;
}

void SolidPhysics::check_substeps(const SceneSpec& scene) const {
  // One driver step that sub-cycles more than kMaxSolidSubsteps times ran for hours
  // without a word (1e8 visco-plastic sub-steps for dt = 1e7 s).
  const double dt = scene.time.dt;
  const auto refuse = [&](double n, const std::string& what, const std::string& fix) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "one step of %g s needs %.3g %s sub-steps of %.3g s, more than the %g allowed; ",
                  dt, n, what.c_str(), dt / n, kMaxSolidSubsteps);
    scene.time.dt_place.fail(buf + fix);
  };
  if (cfg_.scheme == SolidScheme::explicit_) {
    const double n = explicit_substeps(dt);
    if (n > kMaxSolidSubsteps) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "lower time.dt to %.3g s or less, or use scheme: newmark (unconditionally stable)",
                    dt * kMaxSolidSubsteps / n);
      refuse(n, "explicit (cfl times the stable step, damping included)", buf);
    }
  }
  if (viscoplastic_ && cfg_.scheme == SolidScheme::static_) {
    const double n = viscoplastic_substeps(dt);
    if (n > kMaxSolidSubsteps) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "lower time.dt to %.3g s or less", dt * kMaxSolidSubsteps / n);
      refuse(n, "visco-plastic (dt E gamma <= 1)", buf);
    }
  }
}

void SolidPhysics::check_finite(const RunContext& ctx) const {
  const auto u = model_->displacement();
  std::size_t bad = u.size();
  for (std::size_t k = 0; k < u.size() && bad == u.size(); ++k)
    if (!std::isfinite(u[k].x) || !std::isfinite(u[k].y)) bad = k;
  if (bad == u.size()) return;
  // The likely cause: the largest load against the softest material (u ~ F/E overflows),
  // or a step the scheme cannot take.
  double fmax = 0.0, emin = std::numeric_limits<double>::infinity();
  std::string fwhere = "none", ewhere;
  for (std::size_t q = 0; q < cfg_.boundaries.size(); ++q) {
    const BoundarySpec& b = cfg_.boundaries[q];
    if (b.type == BoundaryType::fixed || b.type == BoundaryType::prescribed) continue;
    const double f = std::max(std::abs(b.value.x), std::abs(b.value.y));  // (norm overflows at 1e308)
    if (f > fmax) { fmax = f; fwhere = "boundaries[" + std::to_string(q) + "]"; }
  }
  for (const MaterialSpec* m : mat_)
    if (m->young < emin) { emin = m->young; ewhere = "materials." + m->name + ".young"; }
  char buf[400];
  const Vec2 x = model_->bonds().x0[bad];
  std::snprintf(buf, sizeof buf,
                "step %lld, t = %.9g s: solid: particle %u at (%g, %g) has a non-finite displacement (%g, %g); "
                "likely cause: loads and stiffness beyond floating-point range (largest load %g at %s, smallest "
                "young %g at %s: check both)",
                static_cast<long long>(ctx.step), ctx.time, model_->bonds().particle[bad], x.x, x.y, u[bad].x,
                u[bad].y, fmax, fwhere.c_str(), emin, ewhere.c_str());
  std::string m = buf;
  if (cfg_.scheme == SolidScheme::explicit_) m += ", or an explicit sub-step above the stable one (lower cfl)";
  throw BlowUp(m);
}

std::vector<std::string> SolidPhysics::warnings() const {
  std::vector<std::string> w = cfg_.warnings;
  w.insert(w.end(), setup_warnings_.begin(), setup_warnings_.end());
  return w;
}

void SolidPhysics::warn_bonds_across_gaps(const Bonds& b, const SceneSpec& scene,
                                          std::span<const std::int32_t> region) {
  // Per pair of regions: the shortest bond between them. Touching regions (adjacent rows,
  // l0 apart) are one body by design; bonded only across more than 1.5 l0, there is an
  // empty row between them that the bonds bridge.
  std::map<std::pair<int, int>, std::pair<double, std::size_t>> pairs;  // -> (shortest, count)
  for (std::size_t k = 0; k < b.size(); ++k)
    for (std::size_t q = b.offset[k]; q < b.offset[k + 1]; ++q) {
      const int ra = region[b.particle[k]], rb = region[b.particle[b.j[q]]];
      if (!b.alive[q] || ra >= rb) continue;  // each pair once (ra < rb)
      auto [it, fresh] = pairs.try_emplace({ra, rb}, b.r[q], 0);
      it->second.first = std::min(it->second.first, b.r[q]);
      ++it->second.second;
    }
  for (const auto& [p, v] : pairs) {
    if (v.first <= 1.5 * l0_) continue;
    const auto name = [&](int r) { return r >= 0 ? "'" + scene.regions[static_cast<std::size_t>(r)].name + "'" : "?"; };
    setup_warnings_.push_back("solid: regions " + name(p.first) + " and " + name(p.second) + " are " +
                              csv_number(v.first / l0_) + " spacings apart and still bonded (" +
                              std::to_string(v.second) + " bonds reach across: bonds reach r_e = " +
                              csv_number(cfg_.re_spacings) + " spacings), so they deform as one body; draw "
                              "separate bodies at least r_e apart, or join them");
  }
}

}  // namespace mpsfsi
