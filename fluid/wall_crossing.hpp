// Wall crossing (issue 5, item 2): a fluid particle that passes through a wall
// stops the run (BlowUp, exit 3) instead of flowing on outside the tank.
//
// Each side of a scene's `wall` region (RegionSpec: the fluid-side box, its
// sides, `layers` wall and `dummy_layers` dummy rows outside it; see
// common/scene/particle_builder.cpp) gets a band: the rectangle from half a
// spacing behind the centre line of its first layer to half a spacing behind
// its last one, across the side's whole length (corners included). A fluid
// particle can come close to the first layer, never half a spacing past it: a
// particle whose motion over the step meets the band (ends in it, or jumps
// across it) has crossed the wall. The motion is the segment from r - dt u to
// r: the step's position updates (prediction, collision, correction) add up
// to dt times the final velocity, so r - dt u is where the step started.
// (A position-only correction, such as the fluid's optional shift, moves r
// without u, and the two-stage integrators (rk2) average positions and
// velocities differently: the start is then off by a small fraction of a
// spacing; the end r, which decides most crossings, is exact.)
//
// Moving walls (fluid/moving_wall.hpp) move rigidly: their band is shifted by
// the region's current displacement (position minus "fluid_wall_origin").
// A `rectangle` region of kind wall or dummy (a solid block: an obstacle, a
// breakwater) gets one band: the block's particle box shrunk by half a spacing on
// every side (its centre line when it is one row thick), so a fluid particle
// that gets more than half a spacing past the block's outer row, or jumps over
// it, has crossed it. Disks and polygons of kind wall are not checked yet.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "common/particle_store.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"
#include "common/vec.hpp"

namespace mpsfsi {

struct WallBand {
  int region = -1;                // index into SceneSpec::regions
  WallSide side = WallSide::left;
  bool block = false;             // a rectangle of kind wall/dummy (side unused)
  Vec2 lo{}, hi{};                // the band, m, at the wall's rest position
};

// Depth (m, along the outward normal, > 0) of the first lattice row beyond a
// wall edge: edge coordinate `edge`, lattice origin coordinate `origin`,
// spacing h, outward direction `outward` (+1: right/top, -1: left/bottom).
// In (0, h]; h when the edge lies on the lattice.
double first_layer_depth(double edge, double origin, double h, int outward);

// The bands of every side of every `wall` region of the scene and of every
// rectangle of kind wall or dummy, in region order and, per wall region, in the
// order of RegionSpec::sides.
std::vector<WallBand> wall_bands(const SceneSpec& scene);

// Whether the segment from a to b meets the closed box [lo, hi] (Liang-Barsky
// clipping; a box of zero width is a segment and still met).
bool segment_meets_box(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi);

struct WallCrossing {
  std::size_t index = 0;  // particle index
  std::size_t band = 0;   // index into the bands
  Vec2 from{}, to{};      // the particle's motion over the step, m
};

// The lowest-index fluid particle (kind[i] == Kind::fluid, finite position and
// velocity) whose segment pos - dt vel -> pos meets a band shifted by
// shift[band.region] (shift empty: no shift); nullopt if none. Deterministic
// whatever the thread count.
std::optional<WallCrossing> find_wall_crossing(std::span<const WallBand> bands, std::span<const Vec2> shift,
                                               std::span<const Kind> kind, std::span<const Vec2> pos,
                                               std::span<const Vec2> vel, double dt);

// The fluid step's check, after the position correction: throws BlowUp naming
// the step, the time, the particle (id, position, speed), the wall region and
// side, and the likely cause (time step too large, wall too thin) with the fix.
// Uses ctx.scene's wall regions, the particles' "position", "velocity",
// "region" and, when present, "fluid_wall_origin".
void check_wall_crossing(const RunContext& ctx, double dt);

}  // namespace mpsfsi
