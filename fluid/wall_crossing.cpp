#include "fluid/wall_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

namespace mpsfsi {

namespace {

// The lattice tolerance of the particle builder (a point within 1e-9 h of a
// box edge is on it).
constexpr double kTol = 1e-9;

bool has_side(const RegionSpec& g, WallSide s) { return std::find(g.sides.begin(), g.sides.end(), s) != g.sides.end(); }

const char* side_name(WallSide s) {
  switch (s) {
    case WallSide::left: return "left";
    case WallSide::right: return "right";
    case WallSide::bottom: return "bottom";
    case WallSide::top: return "top";
  }
  return "?";
}

}  // namespace

double first_layer_depth(double edge, double origin, double h, int outward) {
  // Lattice depths are h (c + k), k integer, c = outward (origin - edge) / h:
  // the smallest one above the builder's tolerance.
  const double c = outward * (origin - edge) / h;
  return h * (c + std::floor(kTol - c) + 1.0);
}

std::vector<WallBand> wall_bands(const SceneSpec& scene) {
  std::vector<WallBand> bands;
  const double h = scene.spacing;
  const Vec2 o = scene.lattice_origin;
  for (std::size_t r = 0; r < scene.regions.size(); ++r) {
    const RegionSpec& g = scene.regions[r];
    if (g.shape == Shape::rectangle && (g.kind == Kind::wall || g.kind == Kind::dummy)) {
      // The outer lattice rows of the block, then half a spacing inwards.
      auto rows = [&](double a, double b, double origin, double& lo, double& hi) {
        const double first = origin + h * std::ceil((a - origin) / h - kTol);
        const double last = origin + h * std::floor((b - origin) / h + kTol);
        if (last - first >= h * (1.0 - kTol)) {
          lo = first + 0.5 * h;
          hi = last - 0.5 * h;
        } else {
          lo = hi = 0.5 * (first + last);  // one row: its centre line
        }
      };
      WallBand b;
      b.region = static_cast<int>(r);
      b.block = true;
      rows(g.min.x, g.max.x, o.x, b.lo.x, b.hi.x);
      rows(g.min.y, g.max.y, o.y, b.lo.y, b.hi.y);
      if (b.lo.x <= b.hi.x && b.lo.y <= b.hi.y) bands.push_back(b);
      continue;
    }
    if (g.shape != Shape::wall || g.layers + g.dummy_layers < 1) continue;
    const double rows = g.layers + g.dummy_layers - 1;  // rows behind the first
    // Depth of the first row and of the band's front and back, per side.
    auto first = [&](WallSide s) {
      switch (s) {
        case WallSide::left: return first_layer_depth(g.min.x, o.x, h, -1);
        case WallSide::right: return first_layer_depth(g.max.x, o.x, h, +1);
        case WallSide::bottom: return first_layer_depth(g.min.y, o.y, h, -1);
        case WallSide::top: return first_layer_depth(g.max.y, o.y, h, +1);
      }
      return h;
    };
    auto front = [&](WallSide s) { return first(s) + 0.5 * h; };
    auto back = [&](WallSide s) { return first(s) + (rows + 0.5) * h; };
    // Along a side, the band runs over the box edge and on through the
    // corners where the neighbouring side has a wall too.
    const double x0 = has_side(g, WallSide::left) ? g.min.x - back(WallSide::left) : g.min.x;
    const double x1 = has_side(g, WallSide::right) ? g.max.x + back(WallSide::right) : g.max.x;
    const double y0 = has_side(g, WallSide::bottom) ? g.min.y - back(WallSide::bottom) : g.min.y;
    const double y1 = has_side(g, WallSide::top) ? g.max.y + back(WallSide::top) : g.max.y;
    for (WallSide s : g.sides) {
      WallBand b;
      b.region = static_cast<int>(r);
      b.side = s;
      switch (s) {
        case WallSide::left:
          b.lo = {g.min.x - back(s), y0};
          b.hi = {g.min.x - front(s), y1};
          break;
        case WallSide::right:
          b.lo = {g.max.x + front(s), y0};
          b.hi = {g.max.x + back(s), y1};
          break;
        case WallSide::bottom:
          b.lo = {x0, g.min.y - back(s)};
          b.hi = {x1, g.min.y - front(s)};
          break;
        case WallSide::top:
          b.lo = {x0, g.max.y + front(s)};
          b.hi = {x1, g.max.y + back(s)};
          break;
      }
      bands.push_back(b);
    }
  }
  return bands;
}

bool segment_meets_box(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  // Liang-Barsky: the parameter range [t0, t1] of a + t (b - a) inside every slab.
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;  // parallel to the slab and outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

std::optional<WallCrossing> find_wall_crossing(std::span<const WallBand> bands, std::span<const Vec2> shift,
                                               std::span<const Kind> kind, std::span<const Vec2> pos,
                                               std::span<const Vec2> vel, double dt) {
  if (bands.empty()) return std::nullopt;
  std::vector<WallBand> moved(bands.begin(), bands.end());
  for (auto& b : moved) {
    const auto r = static_cast<std::size_t>(b.region);
    if (r < shift.size()) {
      b.lo += shift[r];
      b.hi += shift[r];
    }
  }
  const auto n = static_cast<std::ptrdiff_t>(pos.size());
  std::ptrdiff_t first = n;
#pragma omp parallel for schedule(static) reduction(min : first)
  for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (kind[i] != Kind::fluid || !is_finite(pos[i]) || !is_finite(vel[i])) continue;
    const Vec2 from = pos[i] - dt * vel[i];
    for (const auto& b : moved)
      if (segment_meets_box(from, pos[i], b.lo, b.hi)) {
        first = std::min(first, ii);
        break;
      }
  }
  if (first == n) return std::nullopt;
  WallCrossing c;
  c.index = static_cast<std::size_t>(first);
  c.to = pos[c.index];
  c.from = c.to - dt * vel[c.index];
  for (std::size_t k = 0; k < moved.size(); ++k)
    if (segment_meets_box(c.from, c.to, moved[k].lo, moved[k].hi)) {
      c.band = k;
      break;
    }
  return c;
}

void check_wall_crossing(const RunContext& ctx, double dt) {
  const SceneSpec& scene = ctx.scene;
  const std::vector<WallBand> bands = wall_bands(scene);
  if (bands.empty()) return;
  const ParticleStore& ps = ctx.particles;
  const auto pos = ps.position();
  const auto kind = ps.kind();
  const auto vel = ps.field<Vec2>("velocity");
  // Moving walls: each region's displacement from its rest position.
  std::vector<Vec2> shift;
  if (ps.has_field("fluid_wall_origin") && ps.has_field("region")) {
    const auto x0 = ps.field<Vec2>("fluid_wall_origin");
    const auto region = ps.field<std::int32_t>("region");
    shift.assign(scene.regions.size(), Vec2{});
    std::vector<bool> seen(scene.regions.size(), false);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const auto r = static_cast<std::size_t>(region[i]);
      if (region[i] < 0 || r >= seen.size() || seen[r] || kind[i] == Kind::fluid) continue;
      seen[r] = true;
      shift[r] = pos[i] - x0[i];
    }
  }
  const auto c = find_wall_crossing(bands, shift, kind, pos, vel, dt);
  if (!c) return;
  const WallBand& b = bands[c->band];
  const RegionSpec& wall = scene.regions[static_cast<std::size_t>(b.region)];
  const double speed = norm(vel[c->index]);
  const double h = scene.spacing;
  std::ostringstream m;
  m.precision(9);
  m << "fluid: step " << ctx.step << ", t = " << ctx.time << " s: particle id " << ps.id()[c->index]
    << " (fluid";
  if (ps.has_field("region")) {
    const int r = ps.field<std::int32_t>("region")[c->index];
    if (r >= 0 && static_cast<std::size_t>(r) < scene.regions.size())
      m << ", region '" << scene.regions[static_cast<std::size_t>(r)].name << "'";
  }
  if (b.block)
    m << ") entered the wall block of region '" << wall.name << "' (" << wall.key_path << ", a rectangle of kind "
      << (wall.kind == Kind::dummy ? "dummy" : "wall") << ")";
  else
    m << ") crossed the " << side_name(b.side) << " wall of region '" << wall.name << "' (" << wall.key_path
      << ", " << wall.layers << " wall + " << wall.dummy_layers << " dummy layers)";
  m << ": it moved from (" << c->from.x << ", " << c->from.y << ") to (" << c->to.x << ", " << c->to.y
    << ") in one step of " << dt << " s at " << speed << " m/s (" << speed * dt / h
    << " particle spacings); likely cause: a time step too large for the velocity (reduce time.dt or use "
       "dt: {mode: adaptive} in the fluid section) or a wall too thin for the impact ";
  if (b.block)
    m << "(make the block " << wall.key_path << " thicker)";
  else
    m << "(add layers: " << wall.key_path << ".layers / .dummy_layers)";
  throw BlowUp(m.str());
}

}  // namespace mpsfsi
