// GhostSurface's lattice (solid/ghost_surface.hpp): the rectangle of lattice nodes that
// the solid's particles must fill, and the sides of it that the scene's boundaries name.
// The ghost-extended Eq. (17) itself is assembled in solid/ghost_surface.cpp.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solid/ghost_surface.hpp"

namespace mpsfsi {

namespace {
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
  // The reach K of the bonds (largest offset component); the corner's D/R line runs 2K
  // inward, and the one-sided stencils need 4 particles.
  const auto reach = static_cast<std::size_t>(std::ceil(re_ / l0_ - 1e-9)) - 1;
  const std::size_t need = std::max<std::size_t>(2 * reach + 1, 5);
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

std::vector<std::size_t> GhostSurface::side_particles(GhostSide s) const {
  std::vector<std::size_t> out;
  const bool x_side = s == GhostSide::left || s == GhostSide::right;
  const std::size_t n = x_side ? ny_ : nx_;
  const std::size_t fixed_index = s == GhostSide::right ? nx_ - 1 : s == GhostSide::top ? ny_ - 1 : 0;
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t i = x_side ? fixed_index : q, j = x_side ? q : fixed_index;
    out.push_back(static_cast<std::size_t>(site_[i * ny_ + j]));
  }
  return out;
}

}  // namespace mpsfsi
