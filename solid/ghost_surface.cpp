#include "solid/ghost_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace mpsfsi {

namespace {

// An affine function Σ coef · x[index] + c of the unknowns (dofs, or particles for D/R).
struct Affine {
  std::vector<std::pair<int, double>> terms;
  double c = 0.0;
  void add(const Affine& a, double f) {
    for (const auto& [i, v] : a.terms) terms.emplace_back(i, f * v);
    c += f * a.c;
  }
  static Affine unit(int i) {
    Affine a;
    a.terms.emplace_back(i, 1.0);
    return a;
  }
  static Affine constant(double c) {
    Affine a;
    a.c = c;
    return a;
  }
  void compact() {
    std::sort(terms.begin(), terms.end());
    std::size_t out = 0;
    for (std::size_t k = 0; k < terms.size(); ++k) {
      if (out > 0 && terms[out - 1].first == terms[k].first) terms[out - 1].second += terms[k].second;
      else terms[out++] = terms[k];
    }
    terms.resize(out);
  }
};

struct Ghost {
  Affine u[2];   // displacement components, over dofs
  Affine dr[2];  // D and R, over particles (constants beyond a prescribed field)
};

struct Offset {
  int a, b;
  double r, w;
  Vec2 t;
};

std::string at(const Vec2& x) { return "(" + std::to_string(x.x) + ", " + std::to_string(x.y) + ")"; }

}  // namespace

const char* ghost_side_name(GhostSide s) {
  switch (s) {
    case GhostSide::left: return "left";
    case GhostSide::right: return "right";
    case GhostSide::bottom: return "bottom";
    case GhostSide::top: return "top";
  }
  return "?";
}

GhostSurface::GhostSurface(const Bonds& b, std::span<const Lame> lame) : l0_(b.l0), re_(b.re), n0_(b.n0) {
  const std::size_t n = b.size();
  if (n == 0 || lame.size() != n) throw std::invalid_argument("surface: ghost: no solid particles");
  lame_ = lame[0];
  for (std::size_t k = 1; k < n; ++k)
    if (std::abs(lame[k].lambda - lame_.lambda) + std::abs(lame[k].mu - lame_.mu) >
        1e-12 * (std::abs(lame_.lambda) + lame_.mu))
      throw std::invalid_argument("surface: ghost needs one material for the whole solid; the particle at " +
                                  at(b.x0[k]) + " has another (use surface: literal or trapezoid)");
  origin_ = b.x0[0];
  for (const Vec2& x : b.x0) origin_ = {std::min(origin_.x, x.x), std::min(origin_.y, x.y)};
  ij_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 rel = (b.x0[k] - origin_) / l0_;
    const long i = std::lround(rel.x), j = std::lround(rel.y);
    if (std::abs(rel.x - static_cast<double>(i)) > 1e-6 || std::abs(rel.y - static_cast<double>(j)) > 1e-6)
      throw std::invalid_argument("surface: ghost needs the solid particles on the square lattice of the scene's "
                                  "spacing; the particle at " + at(b.x0[k]) + " is off it");
    ij_[k] = {static_cast<int>(i), static_cast<int>(j)};
    nx_ = std::max(nx_, static_cast<std::size_t>(i) + 1);
    ny_ = std::max(ny_, static_cast<std::size_t>(j) + 1);
  }
  if (nx_ * ny_ != n)
    throw std::invalid_argument("surface: ghost needs the solid to fill one rectangle of lattice nodes; its " +
                                std::to_string(n) + " particles do not fill their " + std::to_string(nx_) + " x " +
                                std::to_string(ny_) + " bounding box (use surface: literal or trapezoid)");
  site_.assign(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    int& s = site_[static_cast<std::size_t>(ij_[k][0]) * ny_ + static_cast<std::size_t>(ij_[k][1])];
    if (s >= 0) throw std::invalid_argument("surface: ghost: two solid particles at " + at(b.x0[k]));
    s = static_cast<int>(k);
  }
  const auto reach = static_cast<std::size_t>(std::ceil(re_ / l0_ - 1e-9));
  const std::size_t need = std::max<std::size_t>(reach, 3);
  if (nx_ < need || ny_ < need)
    throw std::invalid_argument("surface: ghost needs at least " + std::to_string(need) +
                                " particles along each side of the rectangle (re = " + std::to_string(re_ / l0_) +
                                " spacings); this one is " + std::to_string(nx_) + " x " + std::to_string(ny_));
}

int GhostSurface::side_of(std::size_t k) const {
  const auto [i, j] = ij_.at(k);
  if (i == 0) return static_cast<int>(GhostSide::left);
  if (i + 1 == static_cast<int>(nx_)) return static_cast<int>(GhostSide::right);
  if (j == 0) return static_cast<int>(GhostSide::bottom);
  if (j + 1 == static_cast<int>(ny_)) return static_cast<int>(GhostSide::top);
  return -1;
}

namespace {
bool on_side(const std::array<int, 2>& ij, GhostSide s, std::size_t nx, std::size_t ny) {
  switch (s) {
    case GhostSide::left: return ij[0] == 0;
    case GhostSide::right: return ij[0] + 1 == static_cast<int>(nx);
    case GhostSide::bottom: return ij[1] == 0;
    case GhostSide::top: return ij[1] + 1 == static_cast<int>(ny);
  }
  return false;
}
}  // namespace

bool GhostSurface::covers_side(GhostSide s, std::span<const std::size_t> particles) const {
  std::size_t count = 0;
  for (auto k : particles) count += on_side(ij_.at(k), s, nx_, ny_) ? 1 : 0;
  const std::size_t side_size = (s == GhostSide::left || s == GhostSide::right) ? ny_ : nx_;
  return count == side_size;  // particles are distinct (a selection)
}

int GhostSurface::common_side(std::span<const std::size_t> particles) const {
  for (int s = 0; s < 4; ++s) {
    bool all = !particles.empty();
    for (auto k : particles) all = all && on_side(ij_.at(k), static_cast<GhostSide>(s), nx_, ny_);
    if (all) return s;
  }
  return -1;
}

GhostSurface::System GhostSurface::assemble(const GhostSides& sides) const {
  using Kind = GhostSideCondition::Kind;
  const int it = static_cast<int>(nx_) - 1, jt = static_cast<int>(ny_) - 1;
  const double l0 = l0_, lam = lame_.lambda, mu = lame_.mu, ratio = lam / (lam + 2.0 * mu);
  const int N = static_cast<int>(ij_.size());
  constexpr double d = 2.0;  // space dimensions
  // The lattice offsets within r_e (the bonds of an interior particle, Eq. 6).
  std::vector<Offset> offs;
  const int K = static_cast<int>(std::ceil(re_ / l0 - 1e-9));
  double nsum = 0.0;
  for (int a = -K; a <= K; ++a)
    for (int b = -K; b <= K; ++b) {
      if (a == 0 && b == 0) continue;
      const double r = std::hypot(a, b) * l0;
      if (!(r < re_)) continue;
      const double w = re_ / r - 1.0;
      if (!(w > 0.0)) continue;
      offs.push_back({a, b, r, w, Vec2{a * l0 / r, b * l0 / r}});
      nsum += w;
    }
  if (std::abs(nsum - n0_) > 1e-9 * n0_) throw std::logic_error("GhostSurface: the lattice offsets miss n0");

  const auto pos = [&](int i, int j) { return Vec2{origin_.x + i * l0, origin_.y + j * l0}; };
  const auto real = [&](int i, int j) {
    if (i < 0 || j < 0 || i > it || j > jt) return -1;
    return site_[static_cast<std::size_t>(i) * ny_ + static_cast<std::size_t>(j)];
  };
  const auto field_side = [&](int i, int j) {
    if (i < 0 && sides[0].kind == Kind::field) return 0;
    if (i > it && sides[1].kind == Kind::field) return 1;
    if (j < 0 && sides[2].kind == Kind::field) return 2;
    if (j > jt && sides[3].kind == Kind::field) return 3;
    return -1;
  };
  const auto traction = [&](int s, const Vec2& x) {
    return sides[static_cast<std::size_t>(s)].traction ? sides[static_cast<std::size_t>(s)].traction(x) : Vec2{};
  };
  std::unordered_map<std::int64_t, Ghost> memo;
  std::function<const Ghost&(int, int)> ghost;
  const auto value = [&](int i, int j, int c) -> Affine {
    const int k = real(i, j);
    if (k >= 0) return Affine::unit(2 * k + c);
    return ghost(i, j).u[c];
  };
  // Derivative of component c along axis (0: x, 1: y) at the real site (i, j): central,
  // or one-sided second order where the lattice line leaves the body (and no prescribed
  // field continues it).
  const auto deriv = [&](int i, int j, int c, int axis) {
    const auto step = [&](int q) { return axis == 0 ? std::array<int, 2>{i + q, j} : std::array<int, 2>{i, j + q}; };
    const auto usable = [&](int q) {
      const auto s = step(q);
      return real(s[0], s[1]) >= 0 || field_side(s[0], s[1]) >= 0;
    };
    std::vector<std::pair<int, double>> pts;
    if (usable(1) && usable(-1)) pts = {{1, 0.5}, {-1, -0.5}};
    else if (!usable(1)) pts = {{0, 1.5}, {-1, -2.0}, {-2, 0.5}};
    else pts = {{0, -1.5}, {1, 2.0}, {2, -0.5}};
    Affine acc;
    for (const auto& [q, cf] : pts) {
      const auto s = step(q);
      acc.add(value(s[0], s[1], c), cf / l0);
    }
    return acc;
  };
  ghost = [&](int i, int j) -> const Ghost& {
    const std::int64_t key = (static_cast<std::int64_t>(i) + 1000000) * 4000000 + (j + 1000000);
    if (auto f = memo.find(key); f != memo.end()) return f->second;
    Ghost g;
    const Vec2 x = pos(i, j);
    const int fs = field_side(i, j);
    if (fs >= 0) {  // the prescribed field, its D and R by central differences
      const auto& fn = sides[static_cast<std::size_t>(fs)].field;
      const auto f = [&](const Vec2& p) { return fn ? fn(p) : Vec2{}; };
      const double e = 1e-3 * l0;
      const Vec2 u = f(x), fxp = f(x + Vec2{e, 0}), fxm = f(x - Vec2{e, 0}), fyp = f(x + Vec2{0, e}),
                 fym = f(x - Vec2{0, e});
      const double ux = (fxp.x - fxm.x) / (2 * e), vx = (fxp.y - fxm.y) / (2 * e);
      const double uy = (fyp.x - fym.x) / (2 * e), vy = (fyp.y - fym.y) / (2 * e);
      g.u[0] = Affine::constant(u.x);
      g.u[1] = Affine::constant(u.y);
      g.dr[0] = Affine::constant(ux + vy);
      g.dr[1] = Affine::constant(vx - uy);
    } else {
      const bool ox = i < 0 || i > it, oy = j < 0 || j > jt;
      const int xs = i < 0 ? 0 : 1, ys = j < 0 ? 2 : 3;  // the sides beyond which it lies
      const double nxs = i < 0 ? -1.0 : 1.0, nys = j < 0 ? -1.0 : 1.0;
      const int si = ox ? (i < 0 ? 0 : it) : i, sj = oy ? (j < 0 ? 0 : jt) : j;  // surface (or corner) particle
      const int mi = 2 * si - i, mj = 2 * sj - j;                                    // mirror particle
      const double dx = (i - si) * l0, dy = (j - sj) * l0;
      const bool fixed = (ox && sides[static_cast<std::size_t>(xs)].kind == Kind::fixed) ||
                         (oy && sides[static_cast<std::size_t>(ys)].kind == Kind::fixed);
      for (int c = 0; c < 2; ++c) g.u[c] = value(mi, mj, c);
      if (fixed) {  // odd reflection about the fixed surface value: 2 u_s − u_m
        for (int c = 0; c < 2; ++c) {
          Affine a;
          a.add(value(si, sj, c), 2.0);
          a.add(g.u[c], -1.0);
          g.u[c] = std::move(a);
        }
      } else if (ox && !oy) {  // across a side x = const: the normal derivatives from t = σ·n
        const Vec2 t = traction(xs, pos(si, sj));
        const double snn = t.x * nxs, tau = t.y * nxs;
        Affine ux = Affine::constant(snn / (lam + 2.0 * mu)), vx = Affine::constant(tau / mu);
        ux.add(deriv(si, sj, 1, 1), -ratio);
        vx.add(deriv(si, sj, 0, 1), -1.0);
        g.u[0].add(ux, 2.0 * dx);
        g.u[1].add(vx, 2.0 * dx);
      } else if (oy && !ox) {  // across a side y = const
        const Vec2 t = traction(ys, pos(si, sj));
        const double snn = t.y * nys, tau = t.x * nys;
        Affine vy = Affine::constant(snn / (lam + 2.0 * mu)), uy = Affine::constant(tau / mu);
        vy.add(deriv(si, sj, 0, 0), -ratio);
        uy.add(deriv(si, sj, 1, 0), -1.0);
        g.u[0].add(uy, 2.0 * dy);
        g.u[1].add(vy, 2.0 * dy);
      } else {  // beyond a corner: point reflection, the corner's strain from both tractions
        const Vec2 tx = traction(xs, pos(si, sj)), ty = traction(ys, pos(si, sj));
        const double sxx = tx.x * nxs, syy = ty.y * nys, tau = 0.5 * (tx.y * nxs + ty.x * nys);
        const double det = 4.0 * mu * (lam + mu);
        const double exx = ((lam + 2.0 * mu) * sxx - lam * syy) / det;
        const double eyy = ((lam + 2.0 * mu) * syy - lam * sxx) / det;
        const double gam = tau / mu;
        // The rotation (v_x − u_y)/2 from the two sides' tangential derivatives.
        const Affine vxe = deriv(si, sj, 1, 0), uye = deriv(si, sj, 0, 1);
        Affine vx = Affine::constant(0.5 * gam), uy = Affine::constant(0.5 * gam);
        vx.add(vxe, 0.5);
        vx.add(uye, -0.5);
        uy.add(vxe, -0.5);
        uy.add(uye, 0.5);
        g.u[0].c += 2.0 * dx * exx;
        g.u[0].add(uy, 2.0 * dy);
        g.u[1].add(vx, 2.0 * dx);
        g.u[1].c += 2.0 * dy * eyy;
      }
      for (int q = 0; q < 2; ++q) {  // D and R linear across the side
        g.dr[q].terms = {{real(si, sj), 2.0}, {real(mi, mj), -1.0}};
      }
    }
    for (auto& a : g.u) a.compact();
    for (auto& a : g.dr) a.compact();
    return memo.emplace(key, std::move(g)).first->second;
  };

  // D and R of the real particles (Eqs. 15-16 over the full neighbourhood, n_i = n0).
  std::vector<Affine> D(static_cast<std::size_t>(N)), R(static_cast<std::size_t>(N));
  for (int k = 0; k < N; ++k) {
    const auto [i, j] = ij_[static_cast<std::size_t>(k)];
    Affine& Dk = D[static_cast<std::size_t>(k)];
    Affine& Rk = R[static_cast<std::size_t>(k)];
    for (const Offset& o : offs) {
      const double f = d * o.w / (n0_ * o.r);
      const Vec2 s{-o.t.y, o.t.x};
      for (int c = 0; c < 2; ++c) {
        const double tc = c == 0 ? o.t.x : o.t.y, sc = c == 0 ? s.x : s.y;
        const Affine v = value(i + o.a, j + o.b, c);
        Dk.add(v, tc * f);
        Rk.add(v, sc * f);
        Dk.terms.emplace_back(2 * k + c, -tc * f);
        Rk.terms.emplace_back(2 * k + c, -sc * f);
      }
    }
    Dk.compact();
    Rk.compact();
  }
  // Eq. (17) row by row: K u + c, accumulated densely per row.
  std::vector<double> acc(static_cast<std::size_t>(2 * N), 0.0);
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(2 * N), 0);
  std::vector<int> touched;
  const auto put = [&](const Affine& a, double f, double& cst) {
    for (const auto& [col, v] : a.terms) {
      if (!seen[static_cast<std::size_t>(col)]) { seen[static_cast<std::size_t>(col)] = 1; touched.push_back(col); }
      acc[static_cast<std::size_t>(col)] += f * v;
    }
    cst += f * a.c;
  };
  // X_q (D or R) of a neighbour site as an affine function of the dofs.
  const auto dr_of = [&](int i, int j, int q, double f, double& cst) {
    const std::vector<Affine>& X = q == 0 ? D : R;
    const int k = real(i, j);
    if (k >= 0) { put(X[static_cast<std::size_t>(k)], f, cst); return; }
    const Affine& a = ghost(i, j).dr[q];
    for (const auto& [p, v] : a.terms) put(X[static_cast<std::size_t>(p)], f * v, cst);
    cst += f * a.c;
  };
  std::vector<Eigen::Triplet<double, int>> trip;
  System sys;
  sys.load.assign(static_cast<std::size_t>(2 * N), 0.0);
  for (int k = 0; k < N; ++k) {
    const auto [i, j] = ij_[static_cast<std::size_t>(k)];
    for (int c = 0; c < 2; ++c) {
      double cst = 0.0;
      touched.clear();
      for (const Offset& o : offs) {
        const double f2 = 2.0 * d / n0_ * o.w;
        const Vec2 s{-o.t.y, o.t.x};
        const double tc = c == 0 ? o.t.x : o.t.y, sc = c == 0 ? s.x : s.y;
        const double spring = 2.0 * mu / (o.r * o.r) * f2;  // Eq. (14) term
        put(value(i + o.a, j + o.b, c), spring, cst);
        put(Affine::unit(2 * k + c), -spring, cst);
        const double cd = lam * 0.5 / o.r * tc * f2, cr = -mu * 0.5 / o.r * sc * f2;  // D and R terms
        dr_of(i, j, 0, cd, cst);
        dr_of(i + o.a, j + o.b, 0, cd, cst);
        dr_of(i, j, 1, cr, cst);
        dr_of(i + o.a, j + o.b, 1, cr, cst);
      }
      std::sort(touched.begin(), touched.end());
      for (int col : touched) {
        const double v = acc[static_cast<std::size_t>(col)];
        if (v != 0.0) trip.emplace_back(2 * k + c, col, -v);  // A = −K
        acc[static_cast<std::size_t>(col)] = 0.0;
        seen[static_cast<std::size_t>(col)] = 0;
      }
      sys.load[static_cast<std::size_t>(2 * k + c)] = cst;  // −K u − c = f  =>  A u = f + c
    }
  }
  sys.A.resize(2 * N, 2 * N);
  sys.A.setFromTriplets(trip.begin(), trip.end());
  return sys;
}

}  // namespace mpsfsi
