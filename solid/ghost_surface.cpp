// The ghost-extended Eq. (17) of solid/ghost_surface.hpp (the lattice and its sides:
// solid/ghost_lattice.cpp).
#include "solid/ghost_surface.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include <omp.h>

#include "common/thread_placement.hpp"
#include "solid/affine_terms.hpp"
#include "solid/csr_rows.hpp"

namespace mpsfsi {

namespace {

struct Ghost {
  Affine u[2];   // displacement components, over dofs
  Affine dr[2];  // D and R, over particles
};

struct Offset {
  int a, b;
  double r, w;
  Vec2 t;
};

}  // namespace

GhostSurface::System GhostSurface::assemble(const GhostSides& sides, bool with_matrices) const {
  // Each thread on a core of its own while the ghost system is assembled: a fresh process's
  // first parallel phases otherwise ran 2x slower in about half of the runs (the two
  // threads on one core; common/thread_placement.hpp).
  const PinnedThreads pinned;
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
  const auto dirichlet = [&](int s) { return sides[static_cast<std::size_t>(s)].kind == Kind::dirichlet; };
  // The traction t = σ·n of side s at x, as (σ_nn, τ_ns) in the global axes of that side
  // (x sides: (σxx, τxy); y sides: (σyy, τxy)), and its second derivative along the side.
  const auto stress_of = [&](int s, const Vec2& x) {
    const auto& fn = sides[static_cast<std::size_t>(s)].traction;
    const Vec2 t = fn ? fn(x) : Vec2{};
    const double n = (s == 0 || s == 2) ? -1.0 : 1.0;
    return s < 2 ? Vec2{t.x * n, t.y * n} : Vec2{t.y * n, t.x * n};
  };
  // Its second derivative along the side at the side's particle (i, j), exact for a
  // profile quadratic along the side: central, or one-sided at the side's ends (so that
  // the traction is read on the side only; beyond a selection it is zero).
  const auto stress_ss = [&](int s, int i, int j) {
    const bool along_y = s < 2;
    const int k = along_y ? j : i, last = along_y ? jt : it;
    const Vec2 x = pos(i, j), e = along_y ? Vec2{0.0, l0} : Vec2{l0, 0.0};
    const double h2 = l0 * l0;
    if (k == 0) return (stress_of(s, x) - stress_of(s, x + e) * 2.0 + stress_of(s, x + e * 2.0)) / h2;
    if (k == last) return (stress_of(s, x) - stress_of(s, x - e) * 2.0 + stress_of(s, x - e * 2.0)) / h2;
    return (stress_of(s, x + e) - stress_of(s, x) * 2.0 + stress_of(s, x - e)) / h2;
  };
  std::unordered_map<std::int64_t, Ghost> memo;
  std::function<const Ghost&(int, int)> ghost;
  bool frozen = false;                      // the memo complete (see the rows below)
  std::atomic<bool> missing_ghost{false};   // a read of a ghost not in the memo once frozen
  const Ghost no_ghost{};
  const auto value = [&](int i, int j, int c) -> Affine {
    const int k = real(i, j);
    if (k >= 0) return Affine::unit(2 * k + c);
    return ghost(i, j).u[c];
  };
  // The first (order 1) or third (order 3) derivative of component c along axis (0: x,
  // 1: y) at the real site (i, j), from particles of that lattice line: central where it
  // has two on each side, else one-sided; each stencil is exact for cubic fields.
  const auto deriv = [&](int i, int j, int c, int axis, int order) {
    const int k = axis == 0 ? i : j, last = axis == 0 ? it : jt;
    const bool p2 = k + 2 <= last, p1 = k + 1 <= last, m1 = k >= 1, m2 = k >= 2;
    std::vector<std::pair<int, double>> w;
    if (order == 1) {
      if (p2 && m2) w = {{2, -1.0 / 12}, {1, 8.0 / 12}, {-1, -8.0 / 12}, {-2, 1.0 / 12}};
      else if (p1 && m2) w = {{-2, 1.0 / 6}, {-1, -1.0}, {0, 0.5}, {1, 1.0 / 3}};
      else if (p2 && m1) w = {{-1, -1.0 / 3}, {0, -0.5}, {1, 1.0}, {2, -1.0 / 6}};
      else if (!p1) w = {{0, 11.0 / 6}, {-1, -3.0}, {-2, 1.5}, {-3, -1.0 / 3}};
      else w = {{0, -11.0 / 6}, {1, 3.0}, {2, -1.5}, {3, 1.0 / 3}};
    } else {
      if (p2 && m2) w = {{2, 0.5}, {1, -1.0}, {-1, 1.0}, {-2, -0.5}};
      else if (p1 && m2) w = {{1, 1.0}, {0, -3.0}, {-1, 3.0}, {-2, -1.0}};
      else if (p2 && m1) w = {{2, 1.0}, {1, -3.0}, {0, 3.0}, {-1, -1.0}};
      else if (!p1) w = {{0, 1.0}, {-1, -3.0}, {-2, 3.0}, {-3, -1.0}};
      else w = {{3, 1.0}, {2, -3.0}, {1, 3.0}, {0, -1.0}};
    }
    const double scale = order == 1 ? 1.0 / l0 : 1.0 / (l0 * l0 * l0);
    Affine acc;
    for (const auto& [q, cf] : w) acc.add(value(axis == 0 ? i + q : i, axis == 0 ? j : j + q, c), cf * scale);
    return acc;
  };
  // At a point of a traction side: the third normal derivatives of the normal (a) and the
  // tangential (b) displacement component, from the tangential third derivatives a_sss,
  // b_sss and the traction's second derivatives (σ_nn)_ss, (τ)_ss, by differentiating the
  // Navier equations (Eq. 1 without body force; a uniform one drops out) and the traction
  // condition along the side:
  //   b_nnn = −[(λ+2μ)(τ_ss/μ − a_sss) + (λ+μ)(λ a_sss − (λ+μ) τ_ss/μ)/(λ+2μ)] / μ
  //   a_nnn = −[μ a_ssn + (λ+μ) b_snn] / (λ+2μ),  a_ssn = σ_ss/(λ+2μ) − r b_sss,
  //   b_snn = −[(λ+2μ) b_sss + (λ+μ) a_ssn] / μ.
  const double L2 = lam + 2.0 * mu;
  const auto normal_third = [&](const Affine& a_sss, const Affine& b_sss, const Vec2& stress2, Affine& a_nnn,
                                Affine& b_nnn) {
    const double sig2 = stress2.x, tau2 = stress2.y;
    b_nnn = Affine::constant(-(L2 * tau2 / mu - (lam + mu) * (lam + mu) * tau2 / (mu * L2)) / mu);
    b_nnn.add(a_sss, (L2 - lam * (lam + mu) / L2) / mu);
    Affine a_ssn = Affine::constant(sig2 / L2);
    a_ssn.add(b_sss, -ratio);
    Affine b_snn;
    b_snn.add(b_sss, -L2 / mu);
    b_snn.add(a_ssn, -(lam + mu) / mu);
    a_nnn = Affine();
    a_nnn.add(a_ssn, -mu / L2);
    a_nnn.add(b_snn, -(lam + mu) / L2);
  };
  // Lagrange weights at t = k of the points t = 0, −1, −2 (quadratic) or 0 .. −3 (cubic).
  const auto quad_w = [](int k) {
    return std::array<double, 3>{(k + 1.0) * (k + 2.0) / 2.0, -k * (k + 2.0), k * (k + 1.0) / 2.0};
  };
  const auto cubic_w = [](int k) {
    const double t = k;
    return std::array<double, 4>{(t + 1) * (t + 2) * (t + 3) / 6.0, -t * (t + 2) * (t + 3) / 2.0,
                                 t * (t + 1) * (t + 3) / 2.0, -t * (t + 1) * (t + 2) / 6.0};
  };
  ghost = [&](int i, int j) -> const Ghost& {
    const std::int64_t key = (static_cast<std::int64_t>(i) + 1000000) * 4000000 + (j + 1000000);
    if (auto f = memo.find(key); f != memo.end()) return f->second;
    if (frozen) {  // read-only once built (D, R and the rows run in parallel): report, do not insert
      missing_ghost = true;
      return no_ghost;
    }
    Ghost g;
    const bool ox = i < 0 || i > it, oy = j < 0 || j > jt;
    const int xs = i < 0 ? 0 : 1, ys = j < 0 ? 2 : 3;                              // the sides beyond which it lies
    const int si = ox ? (i < 0 ? 0 : it) : i, sj = oy ? (j < 0 ? 0 : jt) : j;  // surface (or corner) particle
    std::array<int, 2> step{}, base{si, sj};  // the D, R line: base + q·step, q = 0, 1, 2 inward
    int t_ghost = 1;
    const bool alongx = ox && dirichlet(xs), alongy = !alongx && oy && dirichlet(ys);
    if (alongx || alongy) {
      // Beyond a Dirichlet side: the cubic through the side particle and three inward
      // (beyond a corner, those may be ghosts of the other side).
      const int k = alongx ? std::abs(i - si) : std::abs(j - sj);
      const int dx = alongx ? (i < 0 ? 1 : -1) : 0, dy = alongx ? 0 : (j < 0 ? 1 : -1);  // inward
      const int bi = alongx ? si : i, bj = alongx ? j : sj;                               // on the side's line
      const auto w = cubic_w(k);
      for (int c = 0; c < 2; ++c)
        for (int q = 0; q < 4; ++q) g.u[c].add(value(bi + q * dx, bj + q * dy, c), w[static_cast<std::size_t>(q)]);
      base = {bi, bj};
      step = {dx, dy};
      t_ghost = k;
    } else if (ox != oy) {  // across one traction side: u_g = u_m + 2δ ∂u/∂n + δ³/3 ∂³u/∂n³
      const int side = ox ? xs : ys, axis_t = ox ? 1 : 0;  // tangential axis
      const int mi = 2 * si - i, mj = 2 * sj - j;
      const double delta = ox ? (i - si) * l0 : (j - sj) * l0;
      const Vec2 st = stress_of(side, pos(si, sj)), st2 = stress_ss(side, si, sj);
      const int ca = ox ? 0 : 1, cb = 1 - ca;  // normal and tangential displacement components
      // a_n = σ_nn/(λ+2μ) − r b_s,  b_n = τ/μ − a_s.
      Affine an = Affine::constant(st.x / L2), bn = Affine::constant(st.y / mu);
      an.add(deriv(si, sj, cb, axis_t, 1), -ratio);
      bn.add(deriv(si, sj, ca, axis_t, 1), -1.0);
      Affine annn, bnnn;
      normal_third(deriv(si, sj, ca, axis_t, 3), deriv(si, sj, cb, axis_t, 3), st2, annn, bnnn);
      g.u[ca] = value(mi, mj, ca);
      g.u[ca].add(an, 2.0 * delta);
      g.u[ca].add(annn, delta * delta * delta / 3.0);
      g.u[cb] = value(mi, mj, cb);
      g.u[cb].add(bn, 2.0 * delta);
      g.u[cb].add(bnnn, delta * delta * delta / 3.0);
      step = {ox ? (i < 0 ? 1 : -1) : 0, oy ? (j < 0 ? 1 : -1) : 0};
      t_ghost = ox ? std::abs(i - si) : std::abs(j - sj);
    } else {  // beyond a corner of two traction sides: point reflection through it
      const int mi = 2 * si - i, mj = 2 * sj - j;
      const double dx = (i - si) * l0, dy = (j - sj) * l0;
      const Vec2 sx = stress_of(xs, pos(si, sj)), sy = stress_of(ys, pos(si, sj));
      const Vec2 sx2 = stress_ss(xs, si, sj), sy2 = stress_ss(ys, si, sj);
      const double sxx = sx.x, syy = sy.x, tau = 0.5 * (sx.y + sy.y);
      const double det = 4.0 * mu * (lam + mu);
      const double exx = (L2 * sxx - lam * syy) / det, eyy = (L2 * syy - lam * sxx) / det, gam = tau / mu;
      // The rotation (v_x − u_y)/2 from the two sides' tangential derivatives.
      const Affine vxe = deriv(si, sj, 1, 0, 1), uye = deriv(si, sj, 0, 1, 1);
      Affine vx = Affine::constant(0.5 * gam), uy = Affine::constant(0.5 * gam);
      vx.add(vxe, 0.5);
      vx.add(uye, -0.5);
      uy.add(vxe, -0.5);
      uy.add(uye, 0.5);
      // Third derivatives: u_xxx, v_xxx from the x side, u_yyy, v_yyy from the y side, the
      // mixed ones from the traction conditions differentiated along each side.
      const Affine u_yyy_t = deriv(si, sj, 0, 1, 3), v_yyy_t = deriv(si, sj, 1, 1, 3);
      const Affine u_xxx_t = deriv(si, sj, 0, 0, 3), v_xxx_t = deriv(si, sj, 1, 0, 3);
      Affine uxxx, vxxx, vyyy, uyyy;
      normal_third(u_yyy_t, v_yyy_t, sx2, uxxx, vxxx);  // x side: a = u, b = v, along y
      normal_third(v_xxx_t, u_xxx_t, sy2, vyyy, uyyy);  // y side: a = v, b = u, along x
      Affine uxxy = Affine::constant(sy2.y / mu), vxxy = Affine::constant(sy2.x / L2);
      uxxy.add(v_xxx_t, -1.0);
      vxxy.add(u_xxx_t, -ratio);
      Affine uxyy = Affine::constant(sx2.x / L2), vxyy = Affine::constant(sx2.y / mu);
      uxyy.add(v_yyy_t, -ratio);
      vxyy.add(u_yyy_t, -1.0);
      for (int c = 0; c < 2; ++c) g.u[c] = value(mi, mj, c);
      g.u[0].c += 2.0 * dx * exx;
      g.u[0].add(uy, 2.0 * dy);
      g.u[1].add(vx, 2.0 * dx);
      g.u[1].c += 2.0 * dy * eyy;
      const double c3 = 1.0 / 3.0;
      g.u[0].add(uxxx, c3 * dx * dx * dx);
      g.u[0].add(uxxy, dx * dx * dy);
      g.u[0].add(uxyy, dx * dy * dy);
      g.u[0].add(uyyy, c3 * dy * dy * dy);
      g.u[1].add(vxxx, c3 * dx * dx * dx);
      g.u[1].add(vxxy, dx * dx * dy);
      g.u[1].add(vxyy, dx * dy * dy);
      g.u[1].add(vyyy, c3 * dy * dy * dy);
      // D, R along the diagonal line through the corner and the ghost.
      const int ddx = i - si, ddy = j - sj, kk = std::max(std::abs(ddx), std::abs(ddy));
      if (std::abs(ddx) == std::abs(ddy)) {
        step = {-ddx / kk, -ddy / kk};
        t_ghost = kk;
      } else {
        step = {-ddx, -ddy};
        t_ghost = 1;
      }
    }
    // D and R quadratic along the line base + q·step (q = 0, 1, 2 inward), at t_ghost
    // outward; a point of the line may be a ghost itself (beyond a corner).
    const auto w = quad_w(t_ghost);
    for (int q = 0; q < 3; ++q) {
      const int pi = base[0] + q * step[0], pj = base[1] + q * step[1];
      const int p = real(pi, pj);
      for (int r = 0; r < 2; ++r) {
        if (p >= 0) g.dr[r].terms.emplace_back(p, w[static_cast<std::size_t>(q)]);
        else g.dr[r].add(ghost(pi, pj).dr[r], w[static_cast<std::size_t>(q)]);
      }
    }
    for (auto& a : g.u) a.compact();
    for (auto& a : g.dr) a.compact();
    return memo.emplace(key, std::move(g)).first->second;
  };

  // D and R of the real particles (Eqs. 15-16 over the full neighbourhood, n_i = n0). A
  // particle whose bonds reach no ghost has the same stencil as every other such particle:
  // the first one is kept as lattice offsets and stamped on the others.
  int hop = 0;
  for (const Offset& o : offs) hop = std::max({hop, std::abs(o.a), std::abs(o.b)});
  const auto deep = [&](int i, int j, int reach) { return i >= reach && j >= reach && i + reach <= it && j + reach <= jt; };
  struct Tap {
    int di, dj, comp;
    double v;
  };
  const auto tap_of = [&](int col, int i, int j, double v) {
    const auto& q = ij_[static_cast<std::size_t>(col / 2)];
    return Tap{q[0] - i, q[1] - j, col % 2, v};
  };
  const auto col_of = [&](const Tap& t, int i, int j) { return 2 * real(i + t.di, j + t.dj) + t.comp; };
  std::vector<Affine> D(static_cast<std::size_t>(N)), R(static_cast<std::size_t>(N));
  // The generic D and R of particle k (its bonds may reach ghosts).
  const auto generic_dr = [&](int k) {
    const auto [i, j] = ij_[static_cast<std::size_t>(k)];
    Affine& Dk = D[static_cast<std::size_t>(k)];
    Affine& Rk = R[static_cast<std::size_t>(k)];
    for (const Offset& o : offs) {
      const double f = d * o.w / (n0_ * o.r);
      const Vec2 s{-o.t.y, o.t.x};
      for (int c = 0; c < 2; ++c) {
        const double tc = c == 0 ? o.t.x : o.t.y, sc = c == 0 ? s.x : s.y;
        if (const int q = real(i + o.a, j + o.b); q >= 0) {
          Dk.terms.emplace_back(2 * q + c, tc * f);
          Rk.terms.emplace_back(2 * q + c, sc * f);
        } else {
          const Affine& v = ghost(i + o.a, j + o.b).u[c];
          Dk.add(v, tc * f);
          Rk.add(v, sc * f);
        }
        Dk.terms.emplace_back(2 * k + c, -tc * f);
        Rk.terms.emplace_back(2 * k + c, -sc * f);
      }
    }
    Dk.compact();
    Rk.compact();
  };
  // First every ghost within a bond of a real particle, in one thread (the memo grows, and
  // a ghost may read others): the ghosts that D and R and the rows of Eq. (17) read. From
  // then on the memo is only read, and D and R are computed on parallel threads.
  for (int k = 0; k < N; ++k) {
    const auto [i, j] = ij_[static_cast<std::size_t>(k)];
    if (deep(i, j, hop)) continue;
    for (const Offset& o : offs)
      if (real(i + o.a, j + o.b) < 0) (void)ghost(i + o.a, j + o.b);
  }
  frozen = true;
  std::array<std::vector<Tap>, 2> dr_stencil;  // D, R
  int first_inner = -1;
  for (int k = 0; k < N && first_inner < 0; ++k)
    if (deep(ij_[static_cast<std::size_t>(k)][0], ij_[static_cast<std::size_t>(k)][1], hop)) first_inner = k;
  if (first_inner >= 0) {
    const auto [i, j] = ij_[static_cast<std::size_t>(first_inner)];
    generic_dr(first_inner);
    for (const auto& [col, v] : D[static_cast<std::size_t>(first_inner)].terms) dr_stencil[0].push_back(tap_of(col, i, j, v));
    for (const auto& [col, v] : R[static_cast<std::size_t>(first_inner)].terms) dr_stencil[1].push_back(tap_of(col, i, j, v));
  }
#pragma omp parallel for schedule(dynamic, 64)
  for (int k = 0; k < N; ++k) {
    if (k == first_inner) continue;
    const auto [i, j] = ij_[static_cast<std::size_t>(k)];
    if (!deep(i, j, hop)) {
      generic_dr(k);
      continue;
    }
    for (const Tap& t : dr_stencil[0]) D[static_cast<std::size_t>(k)].terms.emplace_back(col_of(t, i, j), t.v);
    for (const Tap& t : dr_stencil[1]) R[static_cast<std::size_t>(k)].terms.emplace_back(col_of(t, i, j), t.v);
  }
  // Eq. (17) row by row: K u + c, accumulated densely per row (per thread). The ghosts the
  // rows read are those built above (a row reads its particle's 1-hop sites), so the memo
  // is only read here too: the rows are computed in parallel.
  struct Scratch {
    std::vector<double> acc;
    std::vector<std::uint8_t> seen;
    std::vector<int> touched;
  };
  System sys;
  sys.load.assign(static_cast<std::size_t>(2 * N), 0.0);
  // The two rows of particle k (generic: any ghost within reach) into `out`, their
  // constants into sys.load; with `rec`, the rows as lattice taps as well.
  const auto generic_rows = [&](int k, Scratch& ws, CsrRows& out, std::array<std::vector<Tap>, 2>* rec) {
    const auto put = [&](const Affine& a, double f, double& cst) {
      cst += f * a.c;
      if (!with_matrices) return;
      for (const auto& [col, v] : a.terms) {
        if (!ws.seen[static_cast<std::size_t>(col)]) { ws.seen[static_cast<std::size_t>(col)] = 1; ws.touched.push_back(col); }
        ws.acc[static_cast<std::size_t>(col)] += f * v;
      }
    };
    const auto put_dof = [&](int col, double f) {
      if (!with_matrices) return;
      if (!ws.seen[static_cast<std::size_t>(col)]) { ws.seen[static_cast<std::size_t>(col)] = 1; ws.touched.push_back(col); }
      ws.acc[static_cast<std::size_t>(col)] += f;
    };
    // Component c of the displacement at a site (a real dof, or a ghost's affine function).
    const auto put_value = [&](int i, int j, int c, double f, double& cst) {
      const int q = real(i, j);
      if (q >= 0) put_dof(2 * q + c, f);
      else put(ghost(i, j).u[c], f, cst);
    };
    // X_q (D or R) of a neighbour site as an affine function of the dofs.
    const auto dr_of = [&](int i, int j, int q, double f, double& cst) {
      const std::vector<Affine>& X = q == 0 ? D : R;
      const int p = real(i, j);
      if (p >= 0) { put(X[static_cast<std::size_t>(p)], f, cst); return; }
      const Affine& a = ghost(i, j).dr[q];
      for (const auto& [pp, v] : a.terms) put(X[static_cast<std::size_t>(pp)], f * v, cst);
      cst += f * a.c;
    };
    const auto [i, j] = ij_[static_cast<std::size_t>(k)];
    for (int c = 0; c < 2; ++c) {
      double cst = 0.0, cd_self = 0.0, cr_self = 0.0, spring_self = 0.0;
      ws.touched.clear();
      for (const Offset& o : offs) {
        const double f2 = 2.0 * d / n0_ * o.w;
        const Vec2 s{-o.t.y, o.t.x};
        const double tc = c == 0 ? o.t.x : o.t.y, sc = c == 0 ? s.x : s.y;
        const double spring = 2.0 * mu / (o.r * o.r) * f2;  // Eq. (14) term
        put_value(i + o.a, j + o.b, c, spring, cst);
        spring_self -= spring;
        const double cd = lam * 0.5 / o.r * tc * f2, cr = -mu * 0.5 / o.r * sc * f2;  // D and R terms
        cd_self += cd;  // the particle's own D_i and R_i: once per row, below
        cr_self += cr;
        dr_of(i + o.a, j + o.b, 0, cd, cst);
        dr_of(i + o.a, j + o.b, 1, cr, cst);
      }
      put_dof(2 * k + c, spring_self);
      dr_of(i, j, 0, cd_self, cst);
      dr_of(i, j, 1, cr_self, cst);
      std::sort(ws.touched.begin(), ws.touched.end());
      for (int col : ws.touched) {
        const double v = ws.acc[static_cast<std::size_t>(col)];
        if (v != 0.0 && with_matrices) {
          out.put(col, -v);  // A = −K
          if (rec) (*rec)[static_cast<std::size_t>(c)].push_back(tap_of(col, i, j, -v));
        }
        ws.acc[static_cast<std::size_t>(col)] = 0.0;
        ws.seen[static_cast<std::size_t>(col)] = 0;
      }
      if (with_matrices) out.end_row();
      sys.load[static_cast<std::size_t>(2 * k + c)] = cst;  // −K u − c = f  =>  A u = f + c
    }
  };
  const auto scratch = [&] {
    return Scratch{std::vector<double>(static_cast<std::size_t>(2 * N), 0.0),
                   std::vector<std::uint8_t>(static_cast<std::size_t>(2 * N), 0), {}};
  };
  // Likewise a row whose stencil (two bond hops: D and R of the neighbours) holds no ghost
  // is the interior operator of Eq. (17), with no constant (at 4257 particles, 71 % of the
  // rows): the first such row is kept as lattice taps and stamped on the others. A is
  // written row by row (CSR; columns sorted in the generic rows, not needed in the stamped
  // ones: the conversion to CSC below sorts them), a block of particles per thread.
  std::array<std::vector<Tap>, 2> stencil;  // per row component
  if (with_matrices)
    for (int k = 0; k < N; ++k)
      if (deep(ij_[static_cast<std::size_t>(k)][0], ij_[static_cast<std::size_t>(k)][1], 2 * hop)) {
        Scratch ws = scratch();
        CsrRows first(2, 0);
        generic_rows(k, ws, first, &stencil);
        break;
      }
  const auto span2 = static_cast<std::size_t>(4 * hop + 1);  // a row's stencil fits a (4 hop + 1)^2 block
  const int nblocks = std::max(1, std::min(omp_get_max_threads(), N / 512));
  std::vector<CsrRows> blocks;
  for (int t = 0; t < nblocks; ++t) {
    const int k0 = static_cast<int>(static_cast<std::int64_t>(N) * t / nblocks);
    const int k1 = static_cast<int>(static_cast<std::int64_t>(N) * (t + 1) / nblocks);
    blocks.emplace_back(2 * (k1 - k0), with_matrices ? static_cast<std::size_t>(2 * (k1 - k0)) * 2 * span2 * span2 : 0);
  }
#pragma omp parallel for num_threads(nblocks) schedule(static, 1)
  for (int t = 0; t < nblocks; ++t) {
    Scratch ws = scratch();
    CsrRows& rows = blocks[static_cast<std::size_t>(t)];
    const int k0 = static_cast<int>(static_cast<std::int64_t>(N) * t / nblocks);
    const int k1 = static_cast<int>(static_cast<std::int64_t>(N) * (t + 1) / nblocks);
    for (int k = k0; k < k1; ++k) {
      const auto [i, j] = ij_[static_cast<std::size_t>(k)];
      if (!deep(i, j, 2 * hop)) {
        generic_rows(k, ws, rows, nullptr);
        continue;
      }
      for (int c = 0; c < 2 && with_matrices; ++c) {
        for (const Tap& tp : stencil[static_cast<std::size_t>(c)]) rows.put(col_of(tp, i, j), tp.v);
        rows.end_row();
      }
    }
  }
  if (missing_ghost) throw std::logic_error("GhostSurface: D, R or a row read a ghost that was not built before them");
  // D and R of the real particles with their ghosts (for the recovered stresses).
  sys.dr_offset.assign(static_cast<std::size_t>(2 * N), 0.0);
  for (int k = 0; k < N; ++k) {
    sys.dr_offset[static_cast<std::size_t>(k)] = D[static_cast<std::size_t>(k)].c;
    sys.dr_offset[static_cast<std::size_t>(N + k)] = R[static_cast<std::size_t>(k)].c;
  }
  if (!with_matrices) return sys;
  sys.A = CsrRows::to_csc(blocks, 2 * N);
  // The operators of D and R as matrices, one on each thread.
  const auto dr_matrix = [&](const std::vector<Affine>& X) {
    CsrRows rows(N, static_cast<std::size_t>(N) * (2 * offs.size() + 2));
    for (const Affine& a : X) {
      for (const auto& [col, v] : a.terms) rows.put(col, v);
      rows.end_row();
    }
    return rows.to_csc(2 * N);
  };
#pragma omp parallel sections
  {
#pragma omp section
    sys.D = dr_matrix(D);
#pragma omp section
    sys.R = dr_matrix(R);
  }
  return sys;
}

}  // namespace mpsfsi
