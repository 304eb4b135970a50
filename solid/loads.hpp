// Loads on boundary particles: tractions on an edge, as forces per particle.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "common/vec.hpp"

namespace mpsfsi {

// Forces (per unit thickness) on the particles at positions x that form one straight
// edge: F_k = t(x_k) ℓ_k, with ℓ_k the trapezoid tributary length along the edge (half
// the distance to each neighbour on the edge). If `resultant` is given, the forces are
// scaled so that their sum has exactly that component along the dominant direction of
// the traction (the discrete resultant then equals the continuous one). The order of
// the result is the order of x. Fewer than two particles: ℓ = fallback_length.
std::vector<Vec2> edge_forces(std::span<const Vec2> x, const std::function<Vec2(const Vec2&)>& traction,
                              double fallback_length, std::optional<Vec2> resultant = std::nullopt);

// The traction of a `traction` boundary at a point, for the particles at x that it
// selects: `value` everywhere (uniform), or value · (1 − ((s − s_mid)/half)²) (parabolic)
// with s the coordinate along the longer extent of x (the edge) and s_mid, half the
// middle and half-length of that extent. With `clip`, points beyond the extent along
// the edge (by more than 1e-9 of it) get zero traction (the ghosts of surface: ghost).
std::function<Vec2(const Vec2&)> traction_profile(const Vec2& value, bool parabolic, std::span<const Vec2> x,
                                                  bool clip = false);

// Scales the forces F so that their sum has exactly the component of `resultant` along
// its larger component (x or y); a zero sum is left as it is.
void scale_to_resultant(std::span<Vec2> F, const Vec2& resultant);

}  // namespace mpsfsi
