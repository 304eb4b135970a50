// SolidConfig: the validated `physics: - solid:` section of a scene (docs/solid.md).
#pragma once

#include <array>
#include <optional>
#include <limits>
#include <string>
#include <vector>

#include "common/reference_curve.hpp"
#include "common/scene/scene_spec.hpp"
#include "common/vec.hpp"
#include "solid/bonds.hpp"
#include "solid/lame.hpp"
#include "solid/spring_system.hpp"

namespace mpsfsi {

enum class SolidScheme { static_, explicit_, newmark };
// surface: literal (the paper), trapezoid (solid/surface_correction.hpp), ghost (solid/ghost_surface.hpp).
enum class SurfaceModel { literal, trapezoid, ghost };

// Which particles a boundary entry applies to (one of region / box / at).
struct Selection {
  int region = -1;                  // index into scene.regions
  bool has_box = false;
  Vec2 box_min{}, box_max{};        // inclusive, m
  bool has_at = false;
  Vec2 at{};                        // the solid particle nearest to this point
  std::string describe;             // for messages
  std::string key_path;
  SourceLoc loc;
};

enum class BoundaryType { fixed, prescribed, traction, point_load, body_force };

struct BoundarySpec {
  BoundaryType type = BoundaryType::fixed;
  Selection select;
  bool fix_x = true, fix_y = true;  // fixed: components
  Vec2 value{};                     // fixed: displacement; traction: stress (peak for parabolic);
                                    // point_load: total force; body_force: acceleration
  std::string function;             // prescribed: "timoshenko" (Eq. 31)
  double P = 0.0, L = 0.0, h = 0.0; // prescribed timoshenko: load, length, depth (x from the support)
  Vec2 origin{};                    // prescribed: support point (x = 0, y = 0 of the beam)
  bool parabolic = false;           // traction profile 1 − ((s − s_mid)/half)²
  std::optional<Vec2> resultant;    // traction: scale to this total force
  bool consistent = false;          // traction: distribution consistent (solid/consistent_traction.hpp)
  double until = -1.0;              // loads: removed from this time on (s, >= 0); < 0 = not given (always)
  ScenePlace until_place;           // of `until`
};

struct TimoshenkoCheck {
  bool enabled = false;
  double P = 0.0, L = 0.0, h = 0.0;
  ScenePlace L_place, h_place;  // setup checks L and h against the solid's extent
  Vec2 origin{};
  double tolerance = 0.01, stress_tolerance = 0.05, stress_x = 0.0, edge_margin = 0.0;
  ScenePlace stress_x_place;  // setup checks that stress_x lies inside the beam
};

struct FeReferenceCheck {
  bool enabled = false;
  std::string file;
  std::vector<std::array<double, 3>> rows;  // (y, ux, uy) of the file, read with the scene
  double x = 0.0;       // edge where the reference applies, m
  ScenePlace x_place;   // of `x`: setup checks that it is an edge of the solid
  ScenePlace file_place;  // of `file`: setup checks that its y values lie on the edge
  Vec2 origin{};        // reference point (centre), displacements relative to it
  double tolerance = 0.03;
};

struct CreepBarCheck {
  bool enabled = false;
  double length = 0.0, stress = 0.0;
  ScenePlace length_place;  // of `length`: setup checks it against the bar
  ScenePlace place;         // of the check: setup refuses a material the reference does not cover
  // The yield stress of the reference: the material's (NaN: not given). Given, it
  // must be the material's (it was read apart from it, and a typo there made the
  // reference another bar's); yield_place locates it for that error.
  double yield_stress = std::numeric_limits<double>::quiet_NaN();
  ScenePlace yield_place;
  Vec2 at{};
  int component = 1;
  double tolerance = 0.01;
};

struct FrequencyCheck {
  bool enabled = false;
  double expected = 0.0;  // Hz; 0 = Euler-Bernoulli clamped-free from L, h
  double L = 0.0, h = 0.0;
  ScenePlace L_place, h_place;  // setup checks L and h against the solid's extent
  Vec2 at{};
  double tolerance = 0.03;
  double energy_tolerance = 0.01;  // allowed relative growth of the total energy
  double energy_periods = 20.0;    // the energy check needs a run of at least this many periods
};

struct CreepCrackCheck {
  bool enabled = false;
  Vec2 a{}, b{};  // the two points whose distance is ζ (Fig. 14: opening across the crack)
  ScenePlace b_place;  // of `b`, for the error when a and b name the same particle
  // Optional: a master curve Φ(t/t_f) (e.g. Yokobori's, as digitised) drawn beside the
  // computed Φ in the SVG and compared with it: RMS of Φ - Φ_ref at its points <= tolerance.
  std::string reference_file;  // absolute; empty: none
  Curve reference;
  double tolerance = 0.0;      // required with a reference, in units of Φ
};

// A point of the scene that names a solid particle (a check's `at`, the beam's tip): the
// nearest solid particle must lie within one spacing of it, else SolidPhysics::setup
// refuses the scene at `loc` / `key` (a typo would otherwise pick a far particle).
struct ParticlePoint {
  Vec2 at{};
  ScenePlace place;
};

struct SolidConfig {
  double re_spacings = 3.0;
  Plane plane = Plane::stress;
  SolidScheme scheme = SolidScheme::static_;
  std::vector<std::string> warnings;  // keys given for a scheme or surface the solid does not run
  ScenePlace scheme_place;       // of `scheme`: setup refuses a visco-plastic material with a dynamic scheme
  LinearSolver solver = LinearSolver::cholmod;
  double damping = 0.0;
  double cfl = 0.9;
  double beta = 0.25, gamma = 0.5;
  bool zero_dr_at_fixed = false;
  SurfaceModel surface = SurfaceModel::literal;
  bool move_particles = false;
  bool initial_static = false;   // dynamic: start from the static solution under the loads
  std::vector<BoundarySpec> boundaries;
  std::vector<CrackSegment> cracks;
  std::vector<ScenePlace> crack_places;  // of each crack's `to`, for errors
  double fracture_strain = 0.0;  // 0 = no fracture
  TimoshenkoCheck timoshenko;
  FeReferenceCheck fe_reference;
  CreepBarCheck creep_bar;
  FrequencyCheck frequency;
  CreepCrackCheck creep_crack;
  std::vector<ParticlePoint> particle_points;  // the checks' points, validated at setup
};

// The most sub-steps one driver step may take (explicit scheme, visco-plastic
// sub-cycling); more is refused at setup, at time.dt (docs/solid.md).
inline constexpr double kMaxSolidSubsteps = 1e5;

// Reads and validates the section; throws SceneError.
SolidConfig read_solid_config(const PhysicsSection& section, const SceneSpec& scene);

}  // namespace mpsfsi
