// SolidPhysics: the scene's checks and cracks against the solid they name (setup). A
// check's points lie on the solid, its beam or bar is the solid's, its edge is an edge;
// a crack cuts bonds; a creep bar's yield stress is its material's. Each mismatch is a
// SceneError at the key, instead of a run compared with another solid's theory.
#include <algorithm>
#include <cmath>
#include <string>

#include "common/io/csv_number.hpp"
#include "solid/solid_physics.hpp"

namespace mpsfsi {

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
    if (!std::isnan(c.yield_stress) && c.yield_stress != ms.yield_stress)
      c.yield_place.fail("the check's yield stress " + csv_number(c.yield_stress) +
                         " is not that of the bar's material '" + ms.name + "' (" + csv_number(ms.yield_stress) +
                         "); the reference u(t) = l[s/E + gamma (s - sY) t] is the material's law: remove the key "
                         "(it defaults to the material's) or make the two equal");
  }
}

}  // namespace mpsfsi
