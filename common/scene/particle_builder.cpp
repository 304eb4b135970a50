// build_particles: the scene's regions on the global lattice
// lattice_origin + (a, b) * spacing, with domain and overlap checks.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/cell_grid.hpp"
#include "common/scene/scene_spec.hpp"
#include "common/scene/yaml_util.hpp"

namespace mpsfsi {

namespace {

constexpr double kLatticeTol = 1e-9;     // relative to the spacing: "on the boundary"
constexpr double kMaxRegionPoints = 4e8;  // lattice points of one bounding box

struct Built {
  std::vector<Vec2> pos;
  std::vector<Kind> kind;
  std::vector<std::int32_t> region;
};

std::string point_text(const Vec2& p) {
  return "(" + format_number(p.x) + ", " + format_number(p.y) + ")";
}

// Lattice index range [lo_i, hi_i] of the points x0 + i*h inside [lo, hi] (with tolerance),
// as doubles: the caller checks them against kMaxLatticeIndex before it converts them.
void index_range(double lo, double hi, double x0, double h, double& lo_i, double& hi_i) {
  lo_i = std::ceil((lo - x0) / h - kLatticeTol);
  hi_i = std::floor((hi - x0) / h + kLatticeTol);
}
// Lattice indices beyond this (2^53) are not exact in a double, and converting a larger one
// to an integer is undefined (the fuzz run found a region 1e34 spacings across).
constexpr double kMaxLatticeIndex = 9007199254740992.0;

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double L2 = norm2(ab);
  const double t = L2 > 0.0 ? std::clamp(dot(p - a, ab) / L2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * ab));
}

bool in_polygon(const Vec2& p, const std::vector<Vec2>& v, double tol) {
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if (segment_distance(p, v[j], v[i]) <= tol) return true;
    if ((v[i].y > p.y) != (v[j].y > p.y)) {
      const double x = v[j].x + (p.y - v[j].y) * (v[i].x - v[j].x) / (v[i].y - v[j].y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

bool has_side(const RegionSpec& g, WallSide s) {
  return std::find(g.sides.begin(), g.sides.end(), s) != g.sides.end();
}

// Bounding box of a region (for walls: including all layers).
void region_box(const RegionSpec& g, double h, Vec2& lo, Vec2& hi) {
  switch (g.shape) {
    case Shape::rectangle: lo = g.min; hi = g.max; break;
    case Shape::disk:
      lo = g.center - Vec2{g.radius, g.radius};
      hi = g.center + Vec2{g.radius, g.radius};
      break;
    case Shape::polygon:
      lo = hi = g.points[0];
      for (const auto& p : g.points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
      }
      break;
    case Shape::wall: {
      const double t = (g.layers + g.dummy_layers) * h;
      lo = g.min;
      hi = g.max;
      if (has_side(g, WallSide::left)) lo.x -= t;
      if (has_side(g, WallSide::right)) hi.x += t;
      if (has_side(g, WallSide::bottom)) lo.y -= t;
      if (has_side(g, WallSide::top)) hi.y += t;
      break;
    }
  }
}

// Kind of the lattice point p in region g, or false if p is not in it.
bool classify(const RegionSpec& g, const Vec2& p, double h, Kind& k) {
  const double tol = kLatticeTol * h;
  switch (g.shape) {
    case Shape::rectangle:
      k = g.kind;
      return true;  // the index range is the rectangle
    case Shape::disk:
      k = g.kind;
      return norm(p - g.center) <= g.radius + tol;
    case Shape::polygon:
      k = g.kind;
      return in_polygon(p, g.points, tol);
    case Shape::wall: {
      if (p.x >= g.min.x - tol && p.x <= g.max.x + tol && p.y >= g.min.y - tol &&
          p.y <= g.max.y + tol)
        return false;  // the fluid side
      double d = 0.0;  // distance outside the box, per chosen side (Chebyshev rings)
      if (has_side(g, WallSide::left)) d = std::max(d, g.min.x - p.x);
      if (has_side(g, WallSide::right)) d = std::max(d, p.x - g.max.x);
      if (has_side(g, WallSide::bottom)) d = std::max(d, g.min.y - p.y);
      if (has_side(g, WallSide::top)) d = std::max(d, p.y - g.max.y);
      const long long ring = static_cast<long long>(std::ceil(d / h - kLatticeTol));
      if (ring < 1 || ring > g.layers + g.dummy_layers) return false;
      k = ring <= g.layers ? Kind::wall : Kind::dummy;
      return true;
    }
  }
  return false;
}

void fill_region(const SceneSpec& s, std::size_t r, Built& out) {
  const RegionSpec& g = s.regions[r];
  const double h = s.spacing;
  const SourceLoc loc{s.file, g.loc.line, g.loc.column};
  Vec2 lo, hi;
  region_box(g, h, lo, hi);
  double da0, da1, db0, db1;
  index_range(lo.x, hi.x, s.lattice_origin.x, h, da0, da1);
  index_range(lo.y, hi.y, s.lattice_origin.y, h, db0, db1);
  const double n_box = (da1 >= da0 && db1 >= db0) ? (da1 - da0 + 1) * (db1 - db0 + 1) : 0.0;
  if (!(n_box <= kMaxRegionPoints))
    throw SceneError(loc, g.key_path,
                     "region '" + g.name + "' would hold up to " + format_number(n_box) +
                         " particles at spacing " + format_number(h) +
                         " m; check 'spacing' and the region's size");
  for (double v : {da0, da1, db0, db1})
    if (!(std::abs(v) <= kMaxLatticeIndex))
      throw SceneError(loc, g.key_path,
                       "region '" + g.name + "' lies " + format_number(std::abs(v)) +
                           " spacings from the lattice origin, too far to place particles exactly; "
                           "check 'spacing' and the region's coordinates");
  const auto a0 = static_cast<long long>(da0), a1 = static_cast<long long>(da1);
  const auto b0 = static_cast<long long>(db0), b1 = static_cast<long long>(db1);
  const std::size_t first = out.pos.size();
  if (g.shape != Shape::wall) {  // the box bounds the count (fewer page faults for 10^6 points)
    const auto n = static_cast<std::size_t>(n_box);
    out.pos.reserve(first + n);
    out.kind.reserve(first + n);
    out.region.reserve(first + n);
  }
  const double tol = kLatticeTol * h;
  for (long long b = b0; b <= b1; ++b) {
    for (long long a = a0; a <= a1; ++a) {
      const Vec2 p{s.lattice_origin.x + static_cast<double>(a) * h,
                   s.lattice_origin.y + static_cast<double>(b) * h};
      Kind k;
      if (!classify(g, p, h, k)) continue;
      if (p.x < s.domain_min.x - tol || p.x > s.domain_max.x + tol || p.y < s.domain_min.y - tol ||
          p.y > s.domain_max.y + tol)
        throw SceneError(loc, g.key_path,
                         "region '" + g.name + "' puts a particle at " + point_text(p) +
                             ", outside the domain " + point_text(s.domain_min) + " - " +
                             point_text(s.domain_max) +
                             "; enlarge domain.min/domain.max or move the region" +
                             (g.shape == Shape::wall ? " (a wall's layers lie outside its box)" : ""));
      out.pos.push_back(p);
      out.kind.push_back(k);
      out.region.push_back(static_cast<std::int32_t>(r));
    }
  }
  if (out.pos.size() == first)
    throw SceneError(loc, g.key_path,
                     "region '" + g.name + "' contains no lattice point: it is smaller than the "
                     "spacing (" + format_number(h) + " m) or lies between lattice points "
                     "(lattice_origin + (a, b) * spacing); make it larger or move it");
}

[[noreturn]] void throw_overlap(const SceneSpec& s, const Built& b, std::size_t first,
                               std::size_t second) {
  const RegionSpec& ra = s.regions[static_cast<std::size_t>(b.region[first])];
  const RegionSpec& rb = s.regions[static_cast<std::size_t>(b.region[second])];
  throw SceneError({s.file, rb.loc.line, rb.loc.column}, rb.key_path,
                   "regions '" + ra.name + "' (" + s.file + ":" + std::to_string(ra.loc.line) +
                       ") and '" + rb.name + "' (" + s.file + ":" + std::to_string(rb.loc.line) +
                       ") overlap at " + point_text(b.pos[second]) + "; move one or shrink it");
}

// For particles spread so far apart that a cell grid of the spacing would not
// fit in memory: every particle is a lattice point, so two particles closer
// than spacing / 2 have the same lattice indices. Sorting by them finds the
// pairs in O(N log N); reported like the grid search (smallest later index).
void check_overlaps_sorted(const SceneSpec& s, const Built& b) {
  struct Key {
    long long a, c;
    std::size_t i;
  };
  std::vector<Key> keys(b.pos.size());
  for (std::size_t i = 0; i < b.pos.size(); ++i)
    keys[i] = {std::llround((b.pos[i].x - s.lattice_origin.x) / s.spacing),
               std::llround((b.pos[i].y - s.lattice_origin.y) / s.spacing), i};
  std::sort(keys.begin(), keys.end(), [](const Key& l, const Key& r) {
    return l.a != r.a ? l.a < r.a : l.c != r.c ? l.c < r.c : l.i < r.i;
  });
  std::size_t best_first = 0, best_second = b.pos.size();
  for (std::size_t k = 1; k < keys.size(); ++k) {
    const Key& p = keys[k - 1];
    const Key& q = keys[k];
    if (p.a != q.a || p.c != q.c) continue;
    // Same lattice point: the earliest particle there against this one.
    std::size_t k0 = k - 1;
    while (k0 > 0 && keys[k0 - 1].a == q.a && keys[k0 - 1].c == q.c) --k0;
    if (b.region[keys[k0].i] != b.region[q.i] && q.i < best_second) {
      best_first = keys[k0].i;
      best_second = q.i;
    }
  }
  if (best_second < b.pos.size()) throw_overlap(s, b, best_first, best_second);
}

// First pair of particles of different regions closer than spacing / 2.
void check_overlaps(const SceneSpec& s, const Built& b) {
  const double re = 0.5 * s.spacing;
  CellGrid grid;
  try {
    grid.build(b.pos, s.spacing);
  } catch (const std::runtime_error&) {
    check_overlaps_sorted(s, b);  // too many cells for the particles' extent
    return;
  }
  const auto sorted = grid.sorted();
  for (std::size_t i = 0; i < b.pos.size(); ++i) {
    const Vec2 p = b.pos[i];
    const int cx = grid.cell_x(p.x), cy = grid.cell_y(p.y);
    std::size_t best = i;
    for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, grid.ny() - 1); ++y) {
      for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, grid.nx() - 1); ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * grid.nx() + x;
        for (std::uint32_t k = grid.start(c); k < grid.start(c + 1); ++k) {
          const std::size_t j = sorted[k];
          if (j < best && b.region[j] != b.region[i] && norm(b.pos[j] - p) < re) best = j;
        }
      }
    }
    if (best != i) throw_overlap(s, b, best, i);
  }
}

}  // namespace

void build_particles(const SceneSpec& scene, ParticleStore& store) {
  if (store.size() != 0)
    throw std::logic_error("build_particles: the particle store must be empty");
  Built b;
  for (std::size_t r = 0; r < scene.regions.size(); ++r) fill_region(scene, r, b);
  check_overlaps(scene, b);
  for (std::size_t k = 0; k < scene.probes.size(); ++k) {
    const ProbeSpec& p = scene.probes[k];
    if (p.type == ProbeType::particle && static_cast<std::size_t>(p.particle) >= b.pos.size())
      throw SceneError({scene.file, p.loc.line, p.loc.column},
                       "probes[" + std::to_string(k) + "].particle",
                       "particle " + std::to_string(p.particle) + " does not exist: the scene has " +
                           std::to_string(b.pos.size()) + " particles (ids 0.." +
                           std::to_string(b.pos.size() - 1) + ")");
  }

  const std::size_t n = b.pos.size();
  store.resize(n);
  store.add_field<Vec2>("velocity");
  store.add_field<std::int32_t>("region", -1);
  store.add_field<std::int32_t>("material", -1);
  auto pos = store.position();
  auto kind = store.kind();
  auto vel = store.field<Vec2>("velocity");
  auto reg = store.field<std::int32_t>("region");
  auto mat = store.field<std::int32_t>("material");
  for (std::size_t i = 0; i < n; ++i) {
    const RegionSpec& g = scene.regions[static_cast<std::size_t>(b.region[i])];
    pos[i] = b.pos[i];
    kind[i] = b.kind[i];
    vel[i] = g.velocity;
    reg[i] = b.region[i];
    mat[i] = g.material_index;
  }
}

}  // namespace mpsfsi
