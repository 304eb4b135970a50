#include "fluid/mps_kernels.hpp"

#include "common/kernel.hpp"
#include "common/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace mpsfsi {

namespace {

constexpr double kD = static_cast<double>(kDim);

inline bool in_pressure_set(Role r) { return r != Role::dummy; }

}  // namespace

void roles_from_kinds(std::span<const Kind> kinds, std::span<Role> roles) {
  for_particles(kinds.size(), [&](std::size_t i) { roles[i] = role_of(kinds[i]); });
}

void explicit_velocity(const NeighbourList& lap, std::span<const Role> role, std::span<const Vec2> u,
                       double nu, Vec2 g, double n0, double lambda0, double dt, std::span<Vec2> out) {
  const double c = 2.0 * kD / (lambda0 * n0);
  for_particles(lap.particles(), [&](std::size_t i) {
    if (role[i] != Role::fluid) { out[i] = u[i]; return; }
    Vec2 s{};
    for (std::size_t k = lap.begin(i); k < lap.end(i); ++k) {
      const std::size_t j = lap.index[k];
      if (role[j] == Role::dummy) continue;
      s += (u[j] - u[i]) * lap.w(k);
    }
    out[i] = u[i] + dt * (nu * c * s + g);
  });
}

void hyperviscosity(const NeighbourList& lap, std::span<const Role> role, std::span<const Vec2> u, double nu4,
                    double n0, double lambda0, double dt, std::span<Vec2> lap_u, std::span<Vec2> ustar) {
  const double c = 2.0 * kD / (lambda0 * n0);
  auto fluid_laplacian = [&](std::span<const Vec2> f, std::size_t i) {
    Vec2 s{};
    for (std::size_t k = lap.begin(i); k < lap.end(i); ++k) {
      const std::size_t j = lap.index[k];
      if (role[j] == Role::fluid) s += (f[j] - f[i]) * lap.w(k);
    }
    return c * s;
  };
  for_particles(lap.particles(), [&](std::size_t i) {
    lap_u[i] = role[i] == Role::fluid ? fluid_laplacian(u, i) : Vec2{};
  });
  for_particles(lap.particles(), [&](std::size_t i) {
    if (role[i] == Role::fluid) ustar[i] -= dt * nu4 * fluid_laplacian(lap_u, i);
  });
}

void detect_free_surface(const NeighbourList& nd, std::span<const Role> role, std::span<const double> n,
                         double beta, double n0, double min_count, std::span<std::uint8_t> surface) {
  for_particles(nd.particles(), [&](std::size_t i) {
    if (role[i] == Role::dummy) { surface[i] = 0; return; }
    const bool low_density = n[i] < beta * n0;
    const bool few = static_cast<double>(nd.count(i)) < min_count;
    bool dry = false;  // a wall particle with no fluid neighbour stands in air
    if (role[i] == Role::wall) {
      dry = true;
      for (std::size_t k = nd.begin(i); k < nd.end(i) && dry; ++k) dry = role[nd.index[k]] != Role::fluid;
    }
    surface[i] = (low_density || few || dry) ? 1 : 0;
  });
}

void classic_source(std::span<const double> n, double n0, double rho, double dt, double relaxation,
                    std::span<double> source) {
  const double c = relaxation * rho / (dt * dt);
  for_particles(n.size(), [&](std::size_t i) { source[i] = c * (n[i] - n0) / n0; });
}

void mixed_source(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                  std::span<const Vec2> u, std::span<const double> n, double n0, double rho, double dt,
                  double gamma, std::span<double> source) {
  const double cd = rho / dt;
  const double cn = gamma * rho / (dt * dt);
  for_particles(nd.particles(), [&](std::size_t i) {
    double s = 0.0;
    for (std::size_t k = nd.begin(i); k < nd.end(i); ++k) {
      const std::size_t j = nd.index[k];
      if (!in_pressure_set(role[j])) continue;
      const double r = nd.distance[k];
      s += dot(u[j] - u[i], pos[j] - pos[i]) / (r * r) * nd.w(k);
    }
    const double div = kD * s / n0;  // Eq. (9), (f_j - f_i).t_ij / r_ij = (f_j - f_i).(x_j - x_i)/r^2
    source[i] = -cd * div + cn * (n[i] - n0) / n0;
  });
}

void hs_source(const NeighbourList& nd, std::span<const Vec2> pos, std::span<const Vec2> u,
               std::span<const double> n, double n0, double re, double rho, double dt, bool ecs, double gamma,
               std::span<double> source) {
  for_particles(nd.particles(), [&](std::size_t i) {
    double rate = 0.0;  // Dn/Dt
    for (std::size_t k = nd.begin(i); k < nd.end(i); ++k) {
      const std::size_t j = nd.index[k];
      const double r = nd.distance[k];
      if (r <= 0.0) continue;
      rate -= re / (r * r * r) * dot(pos[j] - pos[i], u[j] - u[i]);
    }
    const double err = (n[i] - n0) / n0;
    double s = rho / (n0 * dt) * rate;
    if (ecs) s += std::abs(err) * rho / (n0 * dt) * rate + std::abs(dt * rate / n0) * rho / (dt * dt) * err;
    s += gamma * rho / (dt * dt) * err;
    source[i] = s;
  });
}

namespace {

// Row r (particle i) as assemble_ppe forms it: the unknown neighbours' -w_ij
// in neighbour-list order, then the diagonal, written to col/val (room for
// the neighbours + 1 entries) and passed to emit(col, val, len). Returns the
// Dirichlet neighbours' part of b_r.
template <class Emit>
double ppe_row(const NeighbourList& lap, std::span<const Role> role, std::span<const std::int32_t> unknown,
               std::span<const double> surface_value, double diag_extra, std::size_t r, std::size_t i,
               std::int32_t* col, double* val, Emit&& emit) {
  std::size_t m = 0;
  double diag = 0.0, known = 0.0;
  for (std::size_t k = lap.begin(i); k < lap.end(i); ++k) {
    const std::size_t j = lap.index[k];
    if (!in_pressure_set(role[j])) continue;
    const double w = lap.w(k);
    diag += w;
    if (unknown[j] >= 0) {
      col[m] = unknown[j];
      val[m] = -w;
      ++m;
    } else if (!surface_value.empty()) {
      known += w * surface_value[j];  // Dirichlet neighbour moved to the right-hand side
    }
  }
  col[m] = static_cast<std::int32_t>(r);
  val[m] = diag + diag_extra;
  ++m;
  emit(col, val, m);
  return known;
}

// The matrix stored once (sys.upper_only): counts, then each row formed in a
// small buffer and copied into sys.upper. False (sys left for the row form)
// when the rows reach too far for it (SymmetricCsr::finish).
bool assemble_upper(const NeighbourList& lap, std::span<const Role> role, std::span<const std::int32_t> unknown,
                    std::span<const double> source, std::span<const double> surface_value, double scale,
                    double compress, PpeSystem& sys) {
  const std::size_t rows = sys.row_particle.size();
  sys.upper.reset(rows);
  for_particles(rows, [&](std::size_t r) {
    const auto i = static_cast<std::size_t>(sys.row_particle[r]);
    const auto ri = static_cast<std::int32_t>(r);
    const auto hi = static_cast<std::int32_t>(sys.upper.block_end(r));
    std::int64_t inside = 0, beyond = 0;
    for (std::size_t k = lap.begin(i); k < lap.end(i); ++k) {
      const std::int32_t u = unknown[lap.index[k]];
      inside += (u > ri) & (u < hi);
      beyond += u >= hi;
    }
    sys.upper.set_row_counts(r, inside, beyond);
  });
  sys.upper.allocate();
  sys.rhs.resize(rows);
  for_particles(rows, [&](std::size_t r) {
    const auto i = static_cast<std::size_t>(sys.row_particle[r]);
    constexpr std::size_t kRow = 256;
    std::int32_t col[kRow];
    double val[kRow];
    std::vector<std::int32_t> long_col;
    std::vector<double> long_val;
    std::int32_t* c = col;
    double* v = val;
    if (lap.end(i) - lap.begin(i) + 1 > kRow) {  // a very wide neighbourhood
      long_col.resize(lap.end(i) - lap.begin(i) + 1);
      long_val.resize(long_col.size());
      c = long_col.data();
      v = long_val.data();
    }
    const double known = ppe_row(lap, role, unknown, surface_value, scale * compress, r, i, c, v,
                                 [&](const std::int32_t* cc, const double* vv, std::size_t m) {
                                   sys.upper.fill_row(r, cc, vv, m);
                                 });
    sys.rhs[r] = scale * source[i] + known;
  });
  if (!sys.upper.finish()) return false;
  sys.upper_only = true;
  std::vector<std::int64_t>(1, 0).swap(sys.row_start);
  std::vector<std::int32_t>().swap(sys.column);
  std::vector<double>().swap(sys.value);
  sys.columns_sorted = false;
  return true;
}

}  // namespace

void assemble_ppe(const NeighbourList& lap, std::span<const Role> role, std::span<const std::uint8_t> surface,
                  std::span<const double> source, double n0, double lambda0, PpeSystem& sys,
                  std::vector<std::int32_t>& unknown, double compress, std::span<const double> surface_value,
                  bool sort_columns, std::size_t upper_from_rows) {
  const std::size_t np = lap.particles();
  unknown.assign(np, -1);
  std::int32_t rows = 0;
  for (std::size_t i = 0; i < np; ++i)
    if (role[i] != Role::dummy && !surface[i]) unknown[i] = rows++;
  sys.row_particle.resize(static_cast<std::size_t>(rows));
  sys.particles = np;
  for (std::size_t i = 0; i < np; ++i)
    if (unknown[i] >= 0) sys.row_particle[static_cast<std::size_t>(unknown[i])] = static_cast<std::int32_t>(i);
  const double scale = lambda0 * n0 / (2.0 * kD);
  if (static_cast<std::size_t>(rows) >= upper_from_rows &&
      assemble_upper(lap, role, unknown, source, surface_value, scale, compress, sys))
    return;
  sys.upper_only = false;
  sys.upper.clear();

  // Counting pass: the diagonal plus every unknown neighbour.
  sys.row_start.assign(static_cast<std::size_t>(rows) + 1, 0);
  for_particles(static_cast<std::size_t>(rows), [&](std::size_t r) {
    const auto i = static_cast<std::size_t>(sys.row_particle[r]);
    std::int64_t c = 1;
    for (std::size_t k = lap.begin(i); k < lap.end(i); ++k)
      if (unknown[lap.index[k]] >= 0) ++c;
    sys.row_start[r + 1] = c;
  });
  for (std::size_t r = 0; r < static_cast<std::size_t>(rows); ++r) sys.row_start[r + 1] += sys.row_start[r];
  const auto nnz = static_cast<std::size_t>(sys.row_start.back());
  sys.column.resize(nnz);
  sys.value.resize(nnz);
  sys.rhs.resize(static_cast<std::size_t>(rows));
  sys.columns_sorted = sort_columns;

  for_particles(static_cast<std::size_t>(rows), [&](std::size_t r) {
    const auto i = static_cast<std::size_t>(sys.row_particle[r]);
    const auto base = static_cast<std::size_t>(sys.row_start[r]);
    const double known = ppe_row(
        lap, role, unknown, surface_value, scale * compress, r, i, sys.column.data() + base, sys.value.data() + base,
        [&](std::int32_t* col, double* val, std::size_t m) {
          // Sort the row by column (insertion sort: rows are short, ~45
          // entries, but in cell order, far from sorted: two thirds of the
          // assembly time).
          for (std::size_t a = 1; sort_columns && a < m; ++a) {
            const std::int32_t c = col[a];
            const double v = val[a];
            std::size_t b = a;
            while (b > 0 && col[b - 1] > c) {
              col[b] = col[b - 1];
              val[b] = val[b - 1];
              --b;
            }
            col[b] = c;
            val[b] = v;
          }
        });
    sys.rhs[r] = scale * source[i] + known;
  });
}

namespace {

// The factor f of pair k in the gradients of Eq. (11), whose term is
// (p_j - q_i) f (x_j - x_i): w(r)/r^2, or for a pair nearer than r_cap
// w(r_cap)/(r_cap r), which makes the term (p_j - q_i) w(r_cap)/r_cap t_ij, as
// if the pair were at r_cap. The corrective matrix of the gc gradient uses the
// same f, so that gradient stays exact for linear fields.
inline double gradient_factor(const NeighbourList& nd, std::size_t k, double r_cap) {
  const double r = nd.distance[k];
  if (r >= r_cap) return nd.w(k) / (r * r);
  return weight(r_cap, nd.re) / (r_cap * r);
}

// p^_i of Eq. (11): the smallest pressure of i and its fluid and wall neighbours.
inline double min_pressure(const NeighbourList& nd, std::span<const Role> role, std::span<const double> p,
                           std::size_t i) {
  double q = p[i];
  for (std::size_t k = nd.begin(i); k < nd.end(i); ++k) {
    const std::size_t j = nd.index[k];
    if (in_pressure_set(role[j])) q = std::min(q, p[j]);
  }
  return q;
}

}  // namespace

void pressure_gradient(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                       std::span<const double> p, double n0, std::span<Vec2> out, double r_cap) {
  const double c = kD / n0;
  for_particles(nd.particles(), [&](std::size_t i) {
    if (role[i] != Role::fluid) { out[i] = Vec2{}; return; }
    const double pmin = min_pressure(nd, role, p, i);
    Vec2 s{};
    for (std::size_t k = nd.begin(i); k < nd.end(i); ++k) {
      const std::size_t j = nd.index[k];
      if (!in_pressure_set(role[j])) continue;
      const double r = nd.distance[k];
      // Uncapped pairs keep Eq. (11)'s own order of operations, so they give the
      // bits they gave before the cap (gradient_factor's w/r^2 rounds differently).
      if (r >= r_cap)
        s += (p[j] - pmin) / (r * r) * nd.w(k) * (pos[j] - pos[i]);
      else
        s += (p[j] - pmin) * gradient_factor(nd, k, r_cap) * (pos[j] - pos[i]);
    }
    out[i] = c * s;
  });
}

void pressure_gradient_corrected(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                                 std::span<const double> p, double n0, bool use_minimum, std::span<Vec2> out,
                                 double r_cap) {
  const double c = kD / n0;
  for_particles(nd.particles(), [&](std::size_t i) {
    if (role[i] != Role::fluid) { out[i] = Vec2{}; return; }
    const double q = use_minimum ? min_pressure(nd, role, p, i) : p[i];
    Vec2 s{};
    double axx = 0.0, axy = 0.0, ayy = 0.0;
    for (std::size_t k = nd.begin(i); k < nd.end(i); ++k) {
      const std::size_t j = nd.index[k];
      if (!in_pressure_set(role[j])) continue;
      const Vec2 x = pos[j] - pos[i];
      const double f = gradient_factor(nd, k, r_cap);
      s += (p[j] - q) * f * x;
      axx += f * x.x * x.x;
      axy += f * x.x * x.y;
      ayy += f * x.y * x.y;
    }
    s *= c;
    axx *= c; axy *= c; ayy *= c;  // the identity on a full lattice
    const double det = axx * ayy - axy * axy;
    if (det > 0.25) {
      out[i] = Vec2{(ayy * s.x - axy * s.y) / det, (axx * s.y - axy * s.x) / det};
    } else {
      out[i] = s;
    }
  });
}

void wall_pressure_force(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                         std::span<const double> p, double n0, double r_cap, double area, std::span<Vec2> out) {
  const double c = kD / n0;
  for_particles(nd.particles(), [&](std::size_t j) {
    Vec2 f{};
    if (role[j] == Role::wall)
      for (std::size_t k = nd.begin(j); k < nd.end(j); ++k) {
        const std::size_t i = nd.index[k];
        if (role[i] == Role::fluid) f += (p[i] + p[j]) * gradient_factor(nd, k, r_cap) * (pos[j] - pos[i]);
      }
    out[j] = c * area * f;
  });
}

std::size_t collide(const NeighbourList& nd, std::span<const Role> role, std::span<const Vec2> pos,
                    std::span<const Vec2> u, double distance, double restitution, std::span<Vec2> out) {
  std::size_t pairs = 0;
  const auto m = static_cast<std::ptrdiff_t>(nd.particles());
#pragma omp parallel for schedule(static) reduction(+ : pairs)
  for (std::ptrdiff_t ii = 0; ii < m; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    Vec2 v = u[i];
    if (role[i] == Role::fluid) {
      for (std::size_t k = nd.begin(i); k < nd.end(i); ++k) {
        const std::size_t j = nd.index[k];
        if (role[j] == Role::dummy) continue;
        const double r = nd.distance[k];
        if (r >= distance || r <= 0.0) continue;
        const Vec2 e = (pos[j] - pos[i]) / r;
        const double vn = dot(u[i] - u[j], e);
        if (vn <= 0.0) continue;  // separating
        v -= 0.5 * (1.0 + restitution) * vn * e;
        ++pairs;
      }
    }
    out[i] = v;
  }
  return pairs;
}

}  // namespace mpsfsi
