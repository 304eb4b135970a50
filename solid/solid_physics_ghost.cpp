// SolidPhysics with `surface: ghost` (solid/ghost_surface.hpp): which sides of the
// rectangle are Dirichlet (fixed or prescribed) or loaded, the ghost matrix, and the
// load that each traction puts on the particles.
#include <algorithm>
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/io/csv_number.hpp"
#include "solid/ghost_surface.hpp"
#include "solid/loads.hpp"
#include "solid/solid_physics.hpp"

namespace mpsfsi {

void SolidPhysics::setup_ghost_surface() {
  using Kind = GhostSideCondition::Kind;
  if (cfg_.scheme != SolidScheme::static_)
    fail("surface: ghost is for scheme: static (its matrix is not symmetric, which the explicit and Newmark "
         "schemes rely on); use surface: trapezoid or literal for a dynamic solid");
  if (viscoplastic_) fail("surface: ghost is for elastic solids; use surface: trapezoid or literal for viscoplastic ones");
  if (!cfg_.cracks.empty() || cfg_.fracture_strain > 0.0)
    fail("surface: ghost has no ghosts for crack faces; use surface: trapezoid or literal with cracks or fracture");
  std::unique_ptr<GhostSurface> gs;
  try {
    gs = std::make_unique<GhostSurface>(model_->bonds(), model_->lame());
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  const auto& x0 = model_->bonds().x0;
  GhostSides kinds;
  std::array<std::string, 4> owner;  // which boundary decided each side
  const auto claim = [&](int side, Kind k, const BoundarySpec& b, const std::string& what) {
    const auto s = static_cast<std::size_t>(side);
    if (!owner[s].empty() && kinds[s].kind != k)
      throw SceneError(b.select.loc, b.select.key_path,
                       std::string("surface: ghost: the ") + ghost_side_name(static_cast<GhostSide>(side)) +
                           " side is already " + owner[s] + "; it cannot also be " + what);
    kinds[s].kind = k;
    owner[s] = what;
  };
  std::vector<int> traction_side(cfg_.boundaries.size(), -1);
  for (std::size_t q = 0; q < cfg_.boundaries.size(); ++q) {
    const BoundarySpec& b = cfg_.boundaries[q];
    const auto& s = sel_[q];
    if ((b.type == BoundaryType::fixed && b.fix_x && b.fix_y) || b.type == BoundaryType::prescribed) {
      // Every particle of a side fixed in both components: a Dirichlet side.
      for (int side = 0; side < 4; ++side)
        if (gs->covers_side(static_cast<GhostSide>(side), s))
          claim(side, Kind::dirichlet, b, b.type == BoundaryType::fixed ? "fixed" : "prescribed");
    } else if (b.type == BoundaryType::traction) {
      const int side = gs->common_side(s);
      if (side < 0)
        throw SceneError(b.select.loc, b.select.key_path,
                         "surface: ghost: a traction must select particles of one side of the rectangle; this "
                         "selection is not on one side (use a box along a side)");
      traction_side[q] = side;
    }
  }
  for (std::size_t q = 0; q < cfg_.boundaries.size(); ++q)
    if (traction_side[q] >= 0 && kinds[static_cast<std::size_t>(traction_side[q])].kind != Kind::traction)
      throw SceneError(cfg_.boundaries[q].select.loc, cfg_.boundaries[q].select.key_path,
                       std::string("surface: ghost: a traction on the ") +
                           ghost_side_name(static_cast<GhostSide>(traction_side[q])) + " side, which is " +
                           owner[static_cast<std::size_t>(traction_side[q])]);
  // A side that is not Dirichlet may hold isolated point supports (a fixed particle whose
  // neighbours along the side are free, such as the tensile plate's rotation stop); a
  // stretch of fixed particles there has no ghost rule (the ghosts would assume the
  // side's traction where the support acts).
  const auto fixed = model_->fixed();
  for (int side = 0; side < 4; ++side) {
    if (kinds[static_cast<std::size_t>(side)].kind == Kind::dirichlet) continue;
    const auto ps = gs->side_particles(static_cast<GhostSide>(side));
    for (std::size_t q = 0; q + 1 < ps.size(); ++q) {
      const auto is_fixed = [&](std::size_t k) { return fixed[2 * k] || fixed[2 * k + 1]; };
      if (is_fixed(ps[q]) && is_fixed(ps[q + 1]))
        fail(std::string("surface: ghost: the ") + ghost_side_name(static_cast<GhostSide>(side)) +
             " side has a stretch of fixed particles (at " + std::to_string(x0[ps[q]].x) + ", " +
             std::to_string(x0[ps[q]].y) + " and the next); ghost surfaces cover a side that is free or loaded "
             "with at most isolated point supports, or fixed in both components along its whole length "
             "(fix the whole side, or use surface: trapezoid or literal)");
    }
  }
  // A point load on a surface particle: the ghosts beyond its side carry the side's
  // traction (zero on a free side), which the concentrated force contradicts; the answer
  // was wrong and did not converge (tip load of the cantilever: 0.0162 against 0.0252
  // with surface: trapezoid). A point load inside the solid is fine.
  for (std::size_t q = 0; q < cfg_.boundaries.size(); ++q) {
    const BoundarySpec& b = cfg_.boundaries[q];
    if (b.type != BoundaryType::point_load) continue;
    for (int side = 0; side < 4; ++side)
      for (std::size_t k : gs->side_particles(static_cast<GhostSide>(side)))
        if (std::find(sel_[q].begin(), sel_[q].end(), k) != sel_[q].end())
          throw SceneError(b.select.loc, b.select.key_path,
                           std::string("surface: ghost: a point load on the surface particle at (") +
                               csv_number(x0[k].x) + ", " + csv_number(x0[k].y) + ") of the " +
                               ghost_side_name(static_cast<GhostSide>(side)) +
                               " side; the ghosts there carry the side's traction, not a concentrated force: "
                               "give the load as a traction on the side, or use surface: trapezoid or literal");
  }
  // The matrix (the kinds alone decide it; the free sides put no load).
  GhostSurface::System base = gs->assemble(kinds);
  model_->set_matrix(std::move(base.A));
  model_->set_divergence_rotation(std::move(base.D), std::move(base.R));
  // Each traction's load on its own (a load with `until` can then be removed).
  ghost_traction_load_.assign(cfg_.boundaries.size(), {});
  ghost_traction_dr_.assign(cfg_.boundaries.size(), {});
  for (std::size_t q = 0; q < cfg_.boundaries.size(); ++q) {
    if (traction_side[q] < 0) continue;
    const BoundarySpec& b = cfg_.boundaries[q];
    std::vector<Vec2> xs;
    for (auto k : sel_[q]) xs.push_back(x0[k]);
    GhostSides one = kinds;
    one[static_cast<std::size_t>(traction_side[q])].traction = traction_profile(b.value, b.parabolic, xs, true);
    GhostSurface::System sys = gs->assemble(one, false);
    ghost_traction_load_[q] = std::move(sys.load);
    ghost_traction_dr_[q] = std::move(sys.dr_offset);
  }
}

}  // namespace mpsfsi
