#include "solid/solid_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mpsfsi {

SolidModel::SolidModel(Bonds bonds, std::vector<Lame> lame, std::vector<double> density,
                       std::vector<ViscoPlastic> vp, Plane plane, std::vector<double> poisson)
    : bonds_(std::move(bonds)), lame_(std::move(lame)), rho_(std::move(density)), vp_(std::move(vp)),
      plane_(plane), poisson_(std::move(poisson)) {
  const std::size_t n = bonds_.size();
  if (lame_.size() != n || rho_.size() != n || vp_.size() != n || poisson_.size() != n)
    throw std::invalid_argument("SolidModel: one material entry per particle expected");
  fixed_.assign(2 * n, 0);
  u_fixed_.assign(2 * n, 0.0);
  f_.assign(2 * n, 0.0);
  u_.assign(n, Vec2{});
  v_.assign(n, Vec2{});
  a_.assign(n, Vec2{});
  D_.assign(n, 0.0);
  R_.assign(n, 0.0);
  vm_.assign(n, 0.0);
  stress_.assign(n, Sym2{});
  eig_.assign(n, Sym2{});
  plastic_.assign(n, 0);
}

void SolidModel::fix(std::size_t k, int c, double value) {
  fixed_[2 * k + c] = 1;
  u_fixed_[2 * k + c] = value;
}

void SolidModel::clear_force() {
  std::fill(f_.begin(), f_.end(), 0.0);
  std::fill(dr_offset_.begin(), dr_offset_.end(), 0.0);
}

void SolidModel::assemble() {
  const auto t0 = std::chrono::steady_clock::now();
  if (!matrix_overridden_) {
    std::vector<std::uint8_t> drz;
    if (zero_dr_at_fixed_) {
      drz.assign(size(), 0);
      for (std::size_t k = 0; k < size(); ++k) drz[k] = fixed_[2 * k] && fixed_[2 * k + 1];
    }
    A_ = assemble_spring_matrix(bonds_, lame_, drz);
  }
  assembled_ = true;
  assembly_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<double> SolidModel::flat_u() const {
  std::vector<double> x(2 * size());
  for (std::size_t k = 0; k < size(); ++k) { x[2 * k] = u_[k].x; x[2 * k + 1] = u_[k].y; }
  return x;
}

void SolidModel::set_u(const std::vector<double>& x) {
  for (std::size_t k = 0; k < size(); ++k) u_[k] = {x[2 * k], x[2 * k + 1]};
}

void SolidModel::apply_prescribed() {
  for (std::size_t k = 0; k < size(); ++k) {
    if (fixed_[2 * k]) { u_[k].x = u_fixed_[2 * k]; v_[k].x = 0.0; a_[k].x = 0.0; }
    if (fixed_[2 * k + 1]) { u_[k].y = u_fixed_[2 * k + 1]; v_[k].y = 0.0; a_[k].y = 0.0; }
  }
}

void SolidModel::eigen_load(std::vector<double>& b) const {
  bool any = false;
  for (const auto& e : eig_) any = any || e.xx != 0.0 || e.yy != 0.0 || e.xy != 0.0;
  if (!any) return;
  // The ε_vp part of Eq. (17) is linear in ε_vp: evaluate it with u = D = R = 0.
  const std::size_t n = size();
  std::vector<Vec2> zero(n), F(n);
  std::vector<double> z(n, 0.0);
  internal_force(bonds_, lame_, zero, z, z, eig_, F);
  for (std::size_t k = 0; k < n; ++k) { b[2 * k] += F[k].x; b[2 * k + 1] += F[k].y; }
}

void SolidModel::prepare_static(LinearSolver solver) {
  assemble();
  factor_ = Factor::none;  // stays so if the factorisation throws (a failed solid)
  solver_.factorize(A_, fixed_, {}, solver, bonds().x0);
  factor_ = Factor::static_;
  factor_solver_ = solver;
}

void SolidModel::solve_static() {
  std::vector<double> b = f_;
  eigen_load(b);
  std::vector<double> x(2 * size());
  solver_.solve(b, u_fixed_, x);
  set_u(x);
}

double SolidModel::critical_dt() const {
  // Gershgorin: every eigenvalue ω² of M⁻¹A is at most max_k Σ_j |A_kj| / ρ_k.
  // explicit_step with the damping c v at the half-step velocity is, per mode,
  //   v+ = (1 − c dt) v − dt ω² u,  u+ = u + dt v+,
  // whose amplification matrix has trace 2 − ω²dt² − c dt and determinant 1 − c dt:
  // stable (Jury) for ω²dt² + 2 c dt <= 4, i.e. dt <= (√(c² + 4ω²) − c)/ω²
  // = (2/ω)(√(1 + ζ²) − ζ), ζ = c/(2ω); 2/ω without damping. Decreasing in ω, so
  // the Gershgorin bound of ω gives a safe step for every mode.
  const int nd = static_cast<int>(A_.rows());
  std::vector<double> rowsum(nd, 0.0);
  for (int c = 0; c < nd; ++c)
    for (SparseMatrixD::InnerIterator it(A_, c); it; ++it) rowsum[it.row()] += std::abs(it.value());
  double w2 = 0.0;
  for (int d = 0; d < nd; ++d)
    if (!fixed_[d]) w2 = std::max(w2, rowsum[d] / rho_[d / 2]);
  const double c = damping_;
  if (!(w2 > 0.0)) return c > 0.0 ? 2.0 / c : std::numeric_limits<double>::infinity();
  return 4.0 / (std::sqrt(c * c + 4.0 * w2) + c);  // = (√(c² + 4ω²) − c)/ω², without cancellation
}

void SolidModel::prepare_explicit() {
  assemble();
  fvp_valid_ = false;
  const std::vector<double> x = flat_u();
  Eigen::Map<const Eigen::VectorXd> xu(x.data(), static_cast<int>(x.size()));
  const Eigen::VectorXd Au = A_ * xu;
  for (std::size_t k = 0; k < size(); ++k)
    a_[k] = Vec2{f_[2 * k] - Au[2 * k], f_[2 * k + 1] - Au[2 * k + 1]} / rho_[k] - damping_ * v_[k];
  apply_prescribed();
}

void SolidModel::explicit_step(double dt) {
  const std::size_t n = size();
  const int nd = static_cast<int>(2 * n);
  if (xbuf_.size() != nd) { xbuf_.resize(nd); abuf_.resize(nd); }
  // The visco-plastic load does not change within the sub-steps of one call sequence.
  if (!fvp_valid_) {
    std::vector<double> z(2 * n, 0.0);
    eigen_load(z);
    fvp_ = Eigen::Map<Eigen::VectorXd>(z.data(), nd);
    fvp_valid_ = true;
  }
  for (std::size_t k = 0; k < n; ++k) {
    v_[k] += 0.5 * dt * a_[k];
    u_[k] += dt * v_[k];
  }
  apply_prescribed();
  for (std::size_t k = 0; k < n; ++k) { xbuf_[2 * k] = u_[k].x; xbuf_[2 * k + 1] = u_[k].y; }
  abuf_.noalias() = A_ * xbuf_;
  for (std::size_t k = 0; k < n; ++k) {
    a_[k] = Vec2{f_[2 * k] + fvp_[2 * k] - abuf_[2 * k], f_[2 * k + 1] + fvp_[2 * k + 1] - abuf_[2 * k + 1]} / rho_[k] -
            damping_ * v_[k];
    v_[k] += 0.5 * dt * a_[k];
  }
  apply_prescribed();
}

void SolidModel::prepare_newmark(double dt, double beta, double gamma, LinearSolver solver) {
  assemble();
  nm_dt_ = dt;
  nm_beta_ = beta;
  nm_gamma_ = gamma;
  factorize_newmark(solver);
  // Initial acceleration from the equation of motion.
  const std::vector<double> x = flat_u();
  Eigen::Map<const Eigen::VectorXd> xu(x.data(), static_cast<int>(x.size()));
  const Eigen::VectorXd Au = A_ * xu;
  for (std::size_t k = 0; k < size(); ++k)
    a_[k] = Vec2{f_[2 * k] - Au[2 * k], f_[2 * k + 1] - Au[2 * k + 1]} / rho_[k] - damping_ * v_[k];
  apply_prescribed();
}

void SolidModel::factorize_newmark(LinearSolver solver) {
  const double dt = nm_dt_, beta = nm_beta_, gamma = nm_gamma_;
  std::vector<double> shift(2 * size());
  for (std::size_t d = 0; d < shift.size(); ++d)
    shift[d] = rho_[d / 2] * (1.0 / (beta * dt * dt) + damping_ * gamma / (beta * dt));
  factor_ = Factor::none;
  solver_.factorize(A_, fixed_, shift, solver, bonds().x0);
  factor_ = Factor::newmark;
  factor_solver_ = solver;
}

void SolidModel::newmark_step() {
  const double dt = nm_dt_, be = nm_beta_, ga = nm_gamma_, c = damping_;
  const std::size_t n = size();
  std::vector<double> b = f_;
  eigen_load(b);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = rho_[k];
    const Vec2 m = r * (u_[k] / (be * dt * dt) + v_[k] / (be * dt) + (0.5 / be - 1.0) * a_[k]) +
                   c * r * (ga / (be * dt) * u_[k] + (ga / be - 1.0) * v_[k] +
                            dt * (0.5 * ga / be - 1.0) * a_[k]);
    b[2 * k] += m.x;
    b[2 * k + 1] += m.y;
  }
  std::vector<double> x(2 * n);
  solver_.solve(b, u_fixed_, x);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 un{x[2 * k], x[2 * k + 1]};
    const Vec2 an = (un - u_[k] - dt * v_[k]) / (be * dt * dt) - (0.5 / be - 1.0) * a_[k];
    v_[k] += dt * ((1.0 - ga) * a_[k] + ga * an);
    a_[k] = an;
    u_[k] = un;
  }
  apply_prescribed();
}

double SolidModel::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t k = 0; k < size(); ++k) e += 0.5 * rho_[k] * volume() * norm2(v_[k]);
  return e;
}

double SolidModel::elastic_energy() const {
  const std::vector<double> x = flat_u();
  Eigen::Map<const Eigen::VectorXd> xu(x.data(), static_cast<int>(x.size()));
  return 0.5 * volume() * xu.dot(A_ * xu);
}

void SolidModel::update_stress() {
  if (d_op_.rows() > 0) {
    const std::vector<double> x = flat_u();
    const Eigen::Map<const Eigen::VectorXd> xu(x.data(), static_cast<Eigen::Index>(x.size()));
    const Eigen::VectorXd d = d_op_ * xu, r = r_op_ * xu;
    for (std::size_t k = 0; k < size(); ++k) {
      D_[k] = d[static_cast<Eigen::Index>(k)] + dr_offset_[k];
      R_[k] = r[static_cast<Eigen::Index>(k)] + dr_offset_[size() + k];
    }
  } else {
    divergence_rotation(bonds_, u_, D_, R_);
  }
  if (zero_dr_at_fixed_)
    for (std::size_t k = 0; k < size(); ++k)
      if (fixed_[2 * k] && fixed_[2 * k + 1]) D_[k] = R_[k] = 0.0;
  particle_stress(bonds_, lame_, u_, D_, R_, eig_, stress_);
  for (std::size_t k = 0; k < size(); ++k) vm_[k] = von_mises(stress_[k], plane_, poisson_[k]);
}

double equivalent_strain(const Sym2& e) {
  const double ezz = -(e.xx + e.yy);
  return std::sqrt(2.0 / 3.0 * (e.xx * e.xx + e.yy * e.yy + ezz * ezz + 2.0 * e.xy * e.xy));
}

Sym2 viscoplastic_increment(const Sym2& s, double eq_old, const ViscoPlastic& m, double dt, Plane plane,
                            double poisson, bool* yielded) {
  if (yielded) *yielded = false;
  const double seq = von_mises(s, plane, poisson);
  const double over = seq - m.yield_stress - m.hardening * eq_old;
  if (!m.active() || !(over > 0.0) || !(seq > 0.0)) return {};  // von Mises yield not met
  if (yielded) *yielded = true;
  const double d_eq = dt * m.fluidity * over / (1.0 + 0.5 * dt * m.fluidity * m.hardening);
  const double sz = plane == Plane::strain ? poisson * (s.xx + s.yy) : 0.0;
  const double p = (s.xx + s.yy + sz) / 3.0;
  const double f = 1.5 * d_eq / seq;
  return {f * (s.xx - p), f * (s.yy - p), f * s.xy};
}

void SolidModel::viscoplastic_step(double dt) {
  // Elastic calculation first (§3): equilibrium under the current load with the
  // visco-plastic strain so far, and its stress.
  solve_static();
  update_stress();
  for (std::size_t k = 0; k < size(); ++k) {
    plastic_[k] = 0;
    if (!vp_[k].active()) continue;
    bool y = false;
    const Sym2 d = viscoplastic_increment(stress_[k], equivalent_strain(eig_[k]), vp_[k], dt, plane_,
                                          poisson_[k], &y);
    plastic_[k] = y ? 1 : 0;
    eig_[k].xx += d.xx;
    eig_[k].yy += d.yy;
    eig_[k].xy += d.xy;
  }
  // Plastic calculation: the displacement with the new visco-plastic strain (Eq. 29).
  solve_static();
}

std::size_t SolidModel::break_bonds(double max_strain) {
  std::vector<std::size_t> to_break;
  for (std::size_t i = 0; i < size(); ++i)
    for (std::size_t e = bonds_.offset[i]; e < bonds_.offset[i + 1]; ++e) {
      if (!bonds_.alive[e] || bonds_.j[e] < i) continue;
      const std::size_t j = bonds_.j[e];
      // Total normal bond strain (elastic + visco-plastic), Eq. (26) form: a creep
      // rupture strain criterion.
      const double strain = dot(u_[j] - u_[i], bonds_.t[e]) / bonds_.r[e];
      if (strain > max_strain) to_break.push_back(e);
    }
  for (auto e : to_break) bonds_.break_bond(e);
  if (!to_break.empty()) bonds_.update_number_density();
  return to_break.size();
}

namespace {

template <class T>
void get_same_size(StateReader& r, std::vector<T>& v, const char* what) {
  const std::size_t n = v.size();
  r.get_vector(v);
  if (v.size() != n)
    r.fail(std::string("solid ") + what + " has " + std::to_string(v.size()) + " entries, the scene " +
           std::to_string(n));
}

}  // namespace

void SolidModel::save_state(StateWriter& w) const {
  w.put<std::uint64_t>(size());
  w.put<std::uint64_t>(bonds_.bond_count());
  w.put_vector(bonds_.particle);
  w.put_vector(bonds_.alive);
  w.put_vector(bonds_.n);
  w.put_vector(fixed_);
  w.put_vector(u_fixed_);
  w.put_vector(f_);
  w.put_vector(u_);
  w.put_vector(v_);
  w.put_vector(a_);
  w.put_vector(D_);
  w.put_vector(R_);
  w.put_vector(vm_);
  w.put_vector(stress_);
  w.put_vector(eig_);
  w.put_vector(plastic_);
  w.put(damping_);
  w.put(nm_dt_);
  w.put(nm_beta_);
  w.put(nm_gamma_);
  w.put<std::uint8_t>(assembled_ ? 1 : 0);
  w.put(factor_);
  w.put(factor_solver_);
  w.put<std::uint8_t>(fvp_valid_ ? 1 : 0);
  w.put_vector(std::vector<double>(fvp_.data(), fvp_.data() + fvp_.size()));
}

void SolidModel::load_state(StateReader& r) {
  const auto n = r.get<std::uint64_t>(), nb = r.get<std::uint64_t>();
  if (n != size() || nb != bonds_.bond_count())
    r.fail("the solid has " + std::to_string(n) + " particles and " + std::to_string(nb) +
           " bonds in the checkpoint, " + std::to_string(size()) + " and " + std::to_string(bonds_.bond_count()) +
           " in the scene");
  get_same_size(r, bonds_.particle, "particle map");
  get_same_size(r, bonds_.alive, "bond flags");
  get_same_size(r, bonds_.n, "number densities");
  get_same_size(r, fixed_, "constraints");
  get_same_size(r, u_fixed_, "prescribed values");
  get_same_size(r, f_, "forces");
  get_same_size(r, u_, "displacements");
  get_same_size(r, v_, "velocities");
  get_same_size(r, a_, "accelerations");
  get_same_size(r, D_, "divergences");
  get_same_size(r, R_, "rotations");
  get_same_size(r, vm_, "von Mises stresses");
  get_same_size(r, stress_, "stresses");
  get_same_size(r, eig_, "visco-plastic strains");
  get_same_size(r, plastic_, "plastic flags");
  r.get(damping_);
  r.get(nm_dt_);
  r.get(nm_beta_);
  r.get(nm_gamma_);
  const bool assembled = r.get<std::uint8_t>() != 0;
  const auto factor = r.get<Factor>();
  const auto solver = r.get<LinearSolver>();
  if (factor != Factor::none && factor != Factor::static_ && factor != Factor::newmark)
    r.fail("unknown solid factorisation kind");
  if (solver != LinearSolver::cholmod && solver != LinearSolver::umfpack) r.fail("unknown solid linear solver");
  fvp_valid_ = r.get<std::uint8_t>() != 0;
  std::vector<double> fvp;
  r.get_vector(fvp);
  if (fvp_valid_ && fvp.size() != 2 * size()) r.fail("the solid visco-plastic load has the wrong size");
  fvp_ = Eigen::Map<const Eigen::VectorXd>(fvp.data(), static_cast<Eigen::Index>(fvp.size()));
  // Rebuild the matrix and the factorisation the saved run held, from the restored bonds
  // (bonds may have broken since setup), without touching the restored u, v, a.
  assembled_ = false;
  factor_ = Factor::none;
  if (assembled || factor != Factor::none) assemble();
  if (factor == Factor::static_) {
    solver_.factorize(A_, fixed_, {}, solver, bonds().x0);
    factor_ = Factor::static_;
    factor_solver_ = solver;
  } else if (factor == Factor::newmark) {
    factorize_newmark(solver);
  }
}

}  // namespace mpsfsi
