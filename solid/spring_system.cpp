#include "solid/spring_system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <stdexcept>
#include <utility>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>

#include "solid/band_factor.hpp"
#include "solid/envelope_lu.hpp"
#include "solid/fill_ordering.hpp"

namespace mpsfsi {

SparseMatrixD assemble_spring_matrix(const Bonds& b, std::span<const Lame> lame,
                                     std::span<const std::uint8_t> dr_zero) {
  // Row-by-row (Gustavson) assembly of A = −L0 + Div0ᵀ Λλ Div0 − Curl0ᵀ Λμ Curl0 in 2x2
  // blocks. Particle k's Div0 stencil is c_kj = (d/n0) w_kj/r_kj t_kj for its partners and
  // c_kk = −Σ_j c_kj (Curl0: the same with s_kj). Row block i collects, for every k in
  // {i} ∪ N(i), λ'_k c_ki ⊗ c_kj − μ'_k e_ki ⊗ e_kj over j in {k} ∪ N(k), plus the springs.
  // A is symmetric, so the CSR arrays built here are also its CSC arrays.
  const std::size_t n = b.size();
  const double c0 = kDim / b.n0;
  std::vector<Vec2> cself(n), eself(n);
  std::vector<double> lam(n), mu(n);
  for (std::size_t k = 0; k < n; ++k) {
    Vec2 cs{}, es{};
    for (std::size_t e = b.offset[k]; e < b.offset[k + 1]; ++e) {
      if (!b.alive[e]) continue;
      const double c = c0 * b.w[e] / b.r[e];
      cs -= c * b.t[e];
      es -= c * perp(b.t[e]);
    }
    cself[k] = cs;
    eself[k] = es;
    const bool zero = (!dr_zero.empty() && dr_zero[k]) || !(b.n[k] > 0.0);
    const double sc = zero ? 0.0 : b.n0 / b.n[k];
    lam[k] = sc * lame[k].lambda;
    mu[k] = sc * lame[k].mu;
  }
  struct Block { double xx = 0, xy = 0, yx = 0, yy = 0; };
  const int nd = static_cast<int>(2 * n);
  SparseMatrixD A(nd, nd);
  // Pass 1: the pattern of row block i is {i} ∪ N(i) ∪ N(N(i)) (alive bonds); count it so
  // that pass 2 writes the values straight into A's arrays (no intermediate copies: on
  // this machine first-touch page faults cost more than the arithmetic).
  std::vector<int> count(n, 0);
#pragma omp parallel if (n > 20000)
  {
    std::vector<std::uint8_t> seen(n, 0);
    std::vector<std::uint32_t> touched;
    auto mark = [&](std::uint32_t j) { if (!seen[j]) { seen[j] = 1; touched.push_back(j); } };
#pragma omp for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      touched.clear();
      auto visit = [&](std::size_t k) {
        mark(static_cast<std::uint32_t>(k));
        if (lam[k] == 0.0 && mu[k] == 0.0) return;
        for (std::size_t e = b.offset[k]; e < b.offset[k + 1]; ++e)
          if (b.alive[e]) mark(b.j[e]);
      };
      visit(i);
      for (std::size_t e = b.offset[i]; e < b.offset[i + 1]; ++e)
        if (b.alive[e]) visit(b.j[e]);
      count[i] = static_cast<int>(touched.size());
      for (auto j : touched) seen[j] = 0;
    }
  }
  int* outer = A.outerIndexPtr();
  outer[0] = 0;
  for (std::size_t i = 0; i < n; ++i) {
    outer[2 * i + 1] = outer[2 * i] + 2 * count[i];
    outer[2 * i + 2] = outer[2 * i + 1] + 2 * count[i];
  }
  A.resizeNonZeros(outer[nd]);
  int* inner = A.innerIndexPtr();
  double* val = A.valuePtr();
  // Pass 2: values. Column 2i of A (= row 2i by symmetry) holds (2j: xx, 2j+1: xy) of
  // block (i, j), column 2i+1 holds (yx, yy).
#pragma omp parallel if (n > 20000)
  {
    std::vector<Block> acc(n);
    std::vector<std::uint8_t> seen(n, 0);
    std::vector<std::uint32_t> touched;
    auto touch = [&](std::uint32_t j) -> Block& {
      if (!seen[j]) { seen[j] = 1; touched.push_back(j); acc[j] = Block{}; }
      return acc[j];
    };
    auto add = [&](std::uint32_t j, const Vec2& a, const Vec2& c, double f) {
      Block& B = touch(j);
      B.xx += f * a.x * c.x; B.xy += f * a.x * c.y; B.yx += f * a.y * c.x; B.yy += f * a.y * c.y;
    };
#pragma omp for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      touched.clear();
      // k = i and k in N(i): coefficient of u_i in k's stencil, then all of k's stencil.
      auto visit_k = [&](std::size_t k, const Vec2& ci, const Vec2& ei) {
        touch(static_cast<std::uint32_t>(k));
        if (lam[k] == 0.0 && mu[k] == 0.0) return;
        add(static_cast<std::uint32_t>(k), ci, cself[k], lam[k]);
        add(static_cast<std::uint32_t>(k), ei, eself[k], -mu[k]);
        for (std::size_t e = b.offset[k]; e < b.offset[k + 1]; ++e) {
          if (!b.alive[e]) continue;
          const double c = c0 * b.w[e] / b.r[e];
          add(b.j[e], ci, c * b.t[e], lam[k]);
          add(b.j[e], ei, c * perp(b.t[e]), -mu[k]);
        }
      };
      visit_k(i, cself[i], eself[i]);
      double diag = 0.0;
      for (std::size_t e = b.offset[i]; e < b.offset[i + 1]; ++e) {
        if (!b.alive[e]) continue;
        const std::size_t k = b.j[e];
        const double c = c0 * b.w[e] / b.r[e];
        // Bond k -> i has t_ki = −t_ik.
        visit_k(k, -c * b.t[e], -c * perp(b.t[e]));
        // Eq. (14)/(18) springs: −L0 has −k_ij off the diagonal and Σ k_ij on it.
        const double kl = (lame[i].mu + lame[k].mu) * 2.0 * c0 * b.w[e] / (b.r[e] * b.r[e]);
        Block& B = touch(static_cast<std::uint32_t>(k));
        B.xx -= kl;
        B.yy -= kl;
        diag += kl;
      }
      Block& Bi = touch(static_cast<std::uint32_t>(i));
      Bi.xx += diag;
      Bi.yy += diag;
      std::sort(touched.begin(), touched.end());
      int p0 = outer[2 * i], p1 = outer[2 * i + 1];
      for (auto j : touched) {
        const Block& B = acc[j];
        inner[p0] = static_cast<int>(2 * j); val[p0++] = B.xx;
        inner[p0] = static_cast<int>(2 * j + 1); val[p0++] = B.xy;
        inner[p1] = static_cast<int>(2 * j); val[p1++] = B.yx;
        inner[p1] = static_cast<int>(2 * j + 1); val[p1++] = B.yy;
        seen[j] = 0;
      }
    }
  }
  return A;
}

namespace {
// Gives access to CHOLMOD's factor for the reciprocal condition estimate, and an analysis
// with a given ordering (Eigen's analyzePattern lets CHOLMOD choose).
struct CholmodLLT : Eigen::CholmodSupernodalLLT<SparseMatrixD> {
  double rcond() { return m_cholmodFactor ? cholmod_rcond(m_cholmodFactor, &cholmod()) : 0.0; }
  void analyze_given(const SparseMatrixD& lower, std::vector<int>& perm) {
    cholmod_common& c = cholmod();
    if (m_cholmodFactor) cholmod_free_factor(&m_cholmodFactor, &c);
    cholmod_sparse A = Eigen::viewAsCholmod(lower.selfadjointView<Eigen::Lower>());
    const int nmethods = c.nmethods, ordering = c.method[0].ordering;
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_GIVEN;
    m_cholmodFactor = cholmod_analyze_p(&A, perm.data(), nullptr, 0, &c);
    c.nmethods = nmethods;
    c.method[0].ordering = ordering;
    m_isInitialized = true;
    m_info = m_cholmodFactor ? Eigen::Success : Eigen::NumericalIssue;
    m_analysisIsOk = m_cholmodFactor != nullptr;
    m_factorizationIsOk = false;
  }
  void compute_own_ordering(const SparseMatrixD& lower) { compute(lower); }
};
// The same for UMFPACK: its symbolic analysis with a given column ordering, the
// symmetric strategy (pivots preferred on the diagonal, as for the sweep's band).
struct UmfpackLU : Eigen::UmfPackLU<SparseMatrixD> {
  void analyze_given(const SparseMatrixD& A, std::vector<int>& perm) {
    if (m_symbolic) umfpack_di_free_symbolic(&m_symbolic);
    if (m_numeric) umfpack_di_free_numeric(&m_numeric);
    grab(A);
    m_control(UMFPACK_STRATEGY) = UMFPACK_STRATEGY_SYMMETRIC;
    m_fact_errorCode = umfpack_di_qsymbolic(static_cast<int>(A.rows()), static_cast<int>(A.cols()), A.outerIndexPtr(),
                                            A.innerIndexPtr(), A.valuePtr(), perm.data(), &m_symbolic,
                                            m_control.data(), m_umfpackInfo.data());
    m_isInitialized = true;
    m_info = m_fact_errorCode ? Eigen::InvalidInput : Eigen::Success;
    m_analysisIsOk = true;
    m_factorizationIsOk = false;
    m_extractedDataAreDirty = true;
  }
  // UMFPACK's own ordering and strategy choice (analyze_given leaves the symmetric one set).
  void compute_own_ordering(const SparseMatrixD& A) {
    m_control(UMFPACK_STRATEGY) = UMFPACK_STRATEGY_AUTO;
    compute(A);
  }
};

// The sweep through a sparse solver (a wrapper above), or the solver's own ordering if
// there is no sweep or its analysis fails. Returns whether the factorisation succeeded.
template <class Sparse>
bool factorize_sparse(Sparse& s, const SparseMatrixD& Aff, FillOrdering& order, const char*& ordering) {
  if (order.sweep) s.analyze_given(Aff, order.perm);
  if (order.sweep && s.info() == Eigen::Success) {
    s.factorize(Aff);
    ordering = "sweep";
  } else {
    s.compute_own_ordering(Aff);
  }
  return s.info() == Eigen::Success;
}

// Runs a band factorisation (solid/band_factor.hpp) into `ok`; false if the band could not
// get its memory, and the caller takes the sparse solver instead.
template <class Factor>
bool try_band(Factor&& factor, bool& ok) {
  try {
    ok = factor();
    return true;
  } catch (const std::bad_alloc&) {
    return false;
  }
}
}  // namespace

struct SpringSolver::Impl {
  SparseMatrixD Aff, Afc;
  CholmodLLT llt;
  UmfpackLU lu;
  BandLU band;
  EnvelopeLU envelope;
  BandCholesky band_llt;
  bool banded = false;    // the factor is `band` or `envelope` (LU), or `band_llt` (Cholesky)
  bool enveloped = false; // the LU is `envelope`
  double pivot_ratio() const { return enveloped ? envelope.pivot_ratio() : band.pivot_ratio(); }
  void band_solve(std::span<double> b) const {
    if (enveloped) envelope.solve(b);
    else band.solve(b);
  }
  // x := A_ff^-1 x with the factor made (Cholesky or LU).
  void solve_free(Eigen::VectorXd& x, bool cholesky) const {
    if (banded) {
      const std::span<double> r(x.data(), static_cast<std::size_t>(x.size()));
      if (cholesky) band_llt.solve(r);
      else band_solve(r);
    } else {
      x = cholesky ? Eigen::VectorXd(llt.solve(x)) : Eigen::VectorXd(lu.solve(x));
    }
  }
  // Condition estimate: kappa >= |x| |A| / |b| for A x = b with b = 1; a rigid-body mode
  // makes it huge (1e13 and beyond), a well-posed solid keeps it many decades below.
  bool singular_by_condition(bool cholesky) const {
    const int nf = static_cast<int>(Aff.rows());
    if (nf == 0) return false;
    Eigen::VectorXd x = Eigen::VectorXd::Ones(nf);
    solve_free(x, cholesky);
    double anorm = 0.0;
    for (int c = 0; c < nf; ++c)
      for (SparseMatrixD::InnerIterator it(Aff, c); it; ++it) anorm = std::max(anorm, std::abs(it.value()));
    const double kappa = x.lpNorm<Eigen::Infinity>() * anorm * 30.0;
    return !std::isfinite(kappa) || kappa > 1e13;
  }
};

namespace {
// When a factorisation takes the sweep as a dense band (solid/band_factor.hpp): the band's
// flops at most kBandFlopRatio times those of the sparse factorisation of the same
// ordering, and the band at most kBandBytes. Per flop the dense band kernels ran 1.3-3x
// faster than CHOLMOD's supernodes and UMFPACK's fronts: cantilever 4257, ghost LU 2.8e9
// band flops against UMFPACK's 1.4e9, 1.25-1.45x faster in all; literal Cholesky 6.3e8
// against CHOLMOD's 6.1e8, 1.1-1.4x faster; 1e5 beam, 8.95e10 band flops, 5.1 s against
// 9.4 s through CHOLMOD (same sweep, same run). The sparse flops are estimated from the particle graph's Cholesky
// (FillOrdering::sweep_flops): 2x2 blocks (x 8), and for an LU x 2.
constexpr double kBandFlopRatio = 2.5;
constexpr std::size_t kBandBytes = std::size_t{2} << 30;
bool lu_band_pays(int n, Bandwidth bw, double graph_cholesky_flops) {
  return band_entries(n, bw) * sizeof(double) <= kBandBytes &&
         band_flops(n, bw) <= kBandFlopRatio * 16.0 * graph_cholesky_flops;
}
// The same for the LU without row interchanges on the envelope (solid/envelope_lu.hpp),
// its flops counted within the envelope, its band kPanel diagonals wider each way.
bool envelope_lu_pays(int n, const Envelope& env, double graph_cholesky_flops) {
  const Bandwidth padded{env.bw.lower + EnvelopeLU::kPanel, env.bw.upper + EnvelopeLU::kPanel};
  return band_entries(n, padded) * sizeof(double) <= kBandBytes &&
         env.flops <= kBandFlopRatio * 16.0 * graph_cholesky_flops;
}
bool cholesky_band_pays(int n, int kd, double graph_cholesky_flops) {
  return band_cholesky_entries(n, kd) * sizeof(double) <= kBandBytes &&
         band_cholesky_flops(n, kd) <= kBandFlopRatio * 8.0 * graph_cholesky_flops;
}
}  // namespace

SpringSolver::SpringSolver() : impl_(std::make_unique<Impl>()) {
  cholmod_common& c = impl_->llt.cholmod();
  c.print = 0;  // failures are reported as exceptions, not on stdout
  // Larger relaxed supernodes than CHOLMOD's defaults (nrelax 4/16/48, zrelax 0.8/0.1/0.05):
  // the D and R terms give A a 2-ring stencil whose fundamental supernodes are small, and
  // merging them trades a few explicit zeros for dense BLAS work. Cantilever at 4257
  // particles: 211 -> 69 supernodes, repeated factorisation 0.11 -> 0.06 s (same fill).
  c.nrelax[0] = 32; c.nrelax[1] = 128; c.nrelax[2] = 384;
  c.zrelax[0] = 0.8; c.zrelax[1] = 0.3; c.zrelax[2] = 0.2;
}
SpringSolver::~SpringSolver() = default;
SpringSolver::SpringSolver(SpringSolver&&) noexcept = default;
SpringSolver& SpringSolver::operator=(SpringSolver&&) noexcept = default;

void SpringSolver::factorize(const SparseMatrixD& A, std::span<const std::uint8_t> fixed,
                             std::span<const double> shift, LinearSolver solver, std::span<const Vec2> x) {
  const auto t0 = std::chrono::steady_clock::now();
  const int nd = static_cast<int>(A.rows());
  free_.clear();
  fixed_.clear();
  std::vector<int> map(nd, -1), cmap(nd, -1);
  for (int d = 0; d < nd; ++d) {
    if (fixed[d]) { cmap[d] = static_cast<int>(fixed_.size()); fixed_.push_back(d); }
    else { map[d] = static_cast<int>(free_.size()); free_.push_back(d); }
  }
  // Split A into A_ff and A_fc column by column, straight into the CSC arrays (rows stay
  // sorted: the maps are monotone). CHOLMOD reads only the lower triangle, so for it A_ff
  // keeps only that: half the copy, and fresh memory is expensive (page faults cost about
  // 10 us each on the 2-core CI machine, about 0.1 s for the two full copies at 4257 particles).
  const int nf = static_cast<int>(free_.size()), nc = static_cast<int>(fixed_.size());
  const bool lower_only = solver == LinearSolver::cholmod;
  SparseMatrixD& Aff = impl_->Aff;
  SparseMatrixD& Afc = impl_->Afc;
  Aff.resize(nf, nf);
  Afc.resize(nf, nc);
  // Column c of A goes to column map[c] of A_ff or cmap[c] of A_fc; split_column counts
  // its entries there (write false) or writes them from places pf and pc on. Both passes
  // run over the columns on parallel threads, the second writing straight into the CSC
  // arrays at the places the counts give: the fresh memory's first touch is then shared
  // by the threads (0.007 s warm, up to 0.03 s cold for the ghost cantilever at 4257
  // particles when sequential).
  const auto split_column = [&](int c, bool write, int pf, int pc) {
    int* fi = Aff.innerIndexPtr();
    double* fv = Aff.valuePtr();
    const bool fcol = map[c] >= 0;
    bool diag_done = shift.empty() || !fcol;
    const auto put_f = [&](int r, double v) {
      if (write) { fi[pf] = r; fv[pf] = v; }
      ++pf;
    };
    for (SparseMatrixD::InnerIterator it(A, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (map[r] < 0) continue;
      if (fcol) {
        if (lower_only && r < c) continue;
        double v = it.value();
        if (r == c && !shift.empty()) { v += shift[c]; diag_done = true; }
        if (!diag_done && r > c) { put_f(map[c], shift[c]); diag_done = true; }  // structurally absent diagonal
        put_f(map[r], v);
      } else {
        if (write) { Afc.innerIndexPtr()[pc] = map[r]; Afc.valuePtr()[pc] = it.value(); }
        ++pc;
      }
    }
    if (!diag_done) put_f(map[c], shift[c]);
    return std::pair<int, int>{pf, pc};
  };
  std::vector<int> count(static_cast<std::size_t>(nd));
#pragma omp parallel for schedule(static)
  for (int c = 0; c < nd; ++c) {
    const auto [f, k] = split_column(c, false, 0, 0);
    count[static_cast<std::size_t>(c)] = map[c] >= 0 ? f : k;
  }
  int* fo = Aff.outerIndexPtr();
  int* co = Afc.outerIndexPtr();
  for (int c = 0; c < nd; ++c) {  // the maps are monotone: the columns in order
    if (map[c] >= 0) fo[map[c] + 1] = fo[map[c]] + count[static_cast<std::size_t>(c)];
    else co[cmap[c] + 1] = co[cmap[c]] + count[static_cast<std::size_t>(c)];
  }
  Aff.resizeNonZeros(fo[nf]);
  Afc.resizeNonZeros(co[nc]);
#pragma omp parallel for schedule(static)
  for (int c = 0; c < nd; ++c) split_column(c, true, map[c] >= 0 ? fo[map[c]] : 0, map[c] >= 0 ? 0 : co[cmap[c]]);
  used_ = solver;
  impl_->banded = false;
  impl_->enveloped = false;
  // The fill-reducing ordering: a sweep along a slender body, or the solver's own.
  FillOrdering order;
  if (!x.empty() && 2 * x.size() != static_cast<std::size_t>(nd))
    throw std::logic_error("SpringSolver::factorize: one position per particle (two dofs each) expected");
  if (!x.empty() && nf > 0) {
    std::vector<int> group(static_cast<std::size_t>(nf)), particle_group(x.size(), -1);
    std::vector<Vec2> gx;
    for (int k = 0; k < nf; ++k) {
      int& g = particle_group[static_cast<std::size_t>(free_[k] / 2)];
      if (g < 0) { g = static_cast<int>(gx.size()); gx.push_back(x[static_cast<std::size_t>(free_[k] / 2)]); }
      group[static_cast<std::size_t>(k)] = g;
    }
    order = choose_fill_ordering(Aff, group, gx);
  }
  ordering_ = "auto";
  bool ok = false;
  if (solver == LinearSolver::cholmod) {
    const Bandwidth bw = order.sweep && band_ ? band_of(Aff, order.perm) : Bandwidth{};
    const int kd = std::max(bw.lower, bw.upper);
    if (order.sweep && band_ && cholesky_band_pays(nf, kd, order.sweep_flops))
      impl_->banded = try_band([&] { return impl_->band_llt.factorize(Aff, order.perm, kd); }, ok);
    if (impl_->banded) ordering_ = "sweep, band Cholesky";
    else ok = factorize_sparse(impl_->llt, Aff, order, ordering_);
    if (ok) {
      // A singular positive semi-definite matrix (a free rigid-body mode) may factorise
      // with tiny pivots: CHOLMOD's estimate (min/max diagonal of L)² exposes it (the band
      // Cholesky's the same). A well posed 1e5-particle solid stays far above 1e-14.
      // Between 1e-14 and 1e-8 the condition estimate decides, as for the LU below: a
      // plate cut in two by a crack, one half held only against sliding, factorised with
      // 4.9e-14 and gave displacements of 5e12 (session 22); well-posed solids gave
      // 3.3e-5 (the 1e5-particle beam) to 0.12.
      const double rc = impl_->banded ? impl_->band_llt.rcond() : impl_->llt.rcond();
      if (!(rc > 1e-14) || (rc < 1e-8 && impl_->singular_by_condition(true))) {
        factor_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        throw std::runtime_error(
            "the solid's stiffness matrix is singular: some part of the solid can move as a rigid "
            "body (add a fixed boundary, or constrain the free rotation)");
      }
    }
    // A is symmetric positive semi-definite by construction (spring_system.hpp), so a
    // failed Cholesky means a singular matrix: ok stays false and the error below is thrown.
  }
  if (solver == LinearSolver::umfpack) {
    // No iterative refinement in the solves (UMFPACK's default is up to 2 steps, each a
    // product and another solve): the LU with partial pivoting of these well-conditioned
    // matrices gives the same digits without it (cantilever, 4257 particles, surface:
    // ghost, first-order ghosts of session 12: the tip error 0.164 % the same to all
    // printed digits with and without), and a back-substitution costs 0.0074 s, not 0.036 s.
    impl_->lu.umfpackControl()(UMFPACK_IRSTEP) = 0;
    // First the LU without row interchanges on the envelope; if its factors grow (or a
    // pivot vanishes), the band LU with partial pivoting; else UMFPACK.
    const Envelope env = order.sweep && band_ ? envelope_of(Aff, order.perm) : Envelope{};
    if (order.sweep && band_ && envelope_ && envelope_lu_pays(nf, env, order.sweep_flops)) {
      impl_->envelope.set_lookahead(lookahead_);
      impl_->banded = try_band([&] { return impl_->envelope.factorize(Aff, order.perm, env); }, ok);
      impl_->enveloped = impl_->banded && ok;
      if (impl_->enveloped) ordering_ = "sweep, envelope LU";
    }
    if (!impl_->enveloped) {
      impl_->envelope.release();
      impl_->banded = false;
      if (order.sweep && band_ && lu_band_pays(nf, env.bw, order.sweep_flops))
        impl_->banded = try_band([&] { return impl_->band.factorize(Aff, order.perm, env.bw); }, ok);
      if (impl_->banded) ordering_ = "sweep, band LU";
      else ok = factorize_sparse(impl_->lu, Aff, order, ordering_);
    }
    // The band's pivots clear a well-posed solid at once: min/max |u_jj| was 1e-4 to 0.15
    // in the tests and cases, against 4.8e-14 for a free rotation; below 1e-8 (too close
    // to that to tell by pivots) the condition estimate decides, as for UMFPACK.
    const bool clear = impl_->banded && ok && impl_->pivot_ratio() > 1e-8;
    if (ok && nf > 0 && !clear && impl_->singular_by_condition(false)) ok = false;
  }
  factor_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!ok)
    throw std::runtime_error(
        "the solid's stiffness matrix is singular: some part of the solid can move as a rigid body "
        "(add a fixed boundary, or constrain the free rotation)");
}

void SpringSolver::solve(std::span<const double> b, std::span<const double> u_fixed,
                         std::span<double> u) const {
  const int nf = static_cast<int>(free_.size());
  Eigen::VectorXd rhs(nf), uc(static_cast<int>(fixed_.size()));
  for (int k = 0; k < nf; ++k) rhs[k] = b[free_[k]];
  for (std::size_t k = 0; k < fixed_.size(); ++k) uc[static_cast<int>(k)] = u_fixed[fixed_[k]];
  if (uc.size() > 0) rhs -= impl_->Afc * uc;
  impl_->solve_free(rhs, used_ == LinearSolver::cholmod);
  for (int k = 0; k < nf; ++k) u[free_[k]] = rhs[k];
  for (std::size_t k = 0; k < fixed_.size(); ++k) u[fixed_[k]] = u_fixed[fixed_[k]];
}

}  // namespace mpsfsi
