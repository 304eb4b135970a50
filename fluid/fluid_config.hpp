// FluidConfig: the typed content of a scene's `physics: - fluid: {...}` section
// (every key, unit and default is documented in docs/fluid.md).
#pragma once

#include <string>
#include <vector>

#include "common/scene/scene_error.hpp"
#include "common/vec.hpp"
#include "fluid/amg_cycle.hpp"

namespace mpsfsi {

// Source term of the pressure Poisson equation (fluid/ppe_assembly.hpp).
enum class PpeSource {
  classic,  // Koshizuka & Oka (1996): (rho/dt^2) (n* - n0)/n0
  mixed,    // Tanaka & Masunaga (2010): -(rho/dt) div u* + gamma (rho/dt^2) (n* - n0)/n0
  hs,       // Khayyer & Gotoh (2009): rho/(n0 dt) Dn/Dt [+ ECS, Khayyer & Gotoh 2011] + gamma term
};

// Pressure gradient of the correction step.
enum class PressureGradient {
  minimum,  // Eq. (11) with the neighbourhood minimum p^_i (Koshizuka & Oka 1996)
  gc,       // Khayyer & Gotoh (2011) corrective matrix, p_j - p_i (exact for linear fields)
  gc_minimum,  // the corrective matrix with Eq. (11)'s p_j - p^_i
};

enum class DtMode { fixed, adaptive };

// Time integration of the whole MPS step (fluid/mps_fluid_rk2.cpp, docs/fluid.md
// "Runge-Kutta option"): euler = one semi-implicit step per dt; rk2 = Heun
// (two stages, velocities averaged, positions by the trapezoid of the stage
// velocities: exact for constant acceleration); rk2_ssp = Shu & Osher's SSP-RK2
// (the average of the start state and the twice-stepped state).
enum class FluidIntegrator { euler, rk2, rk2_ssp };

// Eq. (36): the paper prints sin(t/T); linear wave theory uses sin(2 pi t/T).
enum class PistonPhase { two_pi, paper };

struct MovingWallConfig {
  std::string region;     // name of a region in the scene (its wall and dummy particles move)
  int region_index = -1;  // index into SceneSpec::regions
  Vec2 direction{1.0, 0.0};  // unit direction of the stroke
  double amplitude = 0.0;    // A0, m
  double period = 1.0;       // T, s
  PistonPhase phase = PistonPhase::two_pi;
  double ramp = 0.0;         // s: amplitude ramped linearly from 0 over this time (0 = none)
};

struct HydrostaticCheckConfig {
  bool enabled = false;
  std::string wall_region;  // region whose wall particles give the profile
  int wall_region_index = -1;
  double x_min = -1e300, x_max = 1e300;  // m: wall particles with x in [x_min, x_max] form the profile
  double y_min = -1e300;  // m: profile particles with y >= y_min (leave out the corner)
  double bottom_y_min = 0.0, bottom_y_max = 0.0;  // m: band of the bottom wall layer (required)
  double bottom_x_min = -1e300, bottom_x_max = 1e300;   // m: x range of the bottom pressure
  double average_from = 0.0;  // s: pressure is averaged over [average_from, end]
  double tolerance = 0.02;    // on RMS(p - rho g (y_s - y)) / (rho g H)
  ScenePlace profile_place, bottom_place;  // x_min, bottom_y_min: setup checks that the boxes hold wall particles
  // kinetic_energy: {peak_until, late_from, max_ratio}: the fluid's kinetic
  // energy must decay after settling: its mean over [late_from, end] below
  // max_ratio times its peak over [0, peak_until].
  bool energy_enabled = false;
  double energy_peak_until = 0.0, energy_late_from = 0.0;  // s
  double energy_max_ratio = 0.1;                           // 1
};

// A further curve the front is compared with (its own check,
// fluid.dam_break.front_rms_<name>), beside the check's reference.
struct DamBreakExtraReference {
  std::string name;       // [a-z0-9_]+
  std::string file;       // CSV "T,Z", absolute (resolved from the scene's folder)
  double tolerance = 0.05;
};

struct DamBreakCheckConfig {
  bool enabled = false;
  std::string reference_file;  // CSV "T,Z" (refdata); relative paths from the scene's folder
  std::vector<DamBreakExtraReference> also_against;
  double column_width = 0.0;   // L, m
  ScenePlace width_place;      // of `column_width`: setup checks it against the water column
  double wall_x = 0.0;         // m: x of the wall the front is measured from
  double floor_y = 0.0;        // m: the front is sought within 2 l0 above it (the bottom fluid row)
  ScenePlace floor_place;      // of `floor_y`: setup checks it against the water's floor
  double t_max = 3.0;          // largest T = t sqrt(2 g / L) compared
  double tolerance = 0.05;     // on RMS(Z - Z_ref) / RMS(Z_ref)
};

struct WaveCheckConfig {
  bool enabled = false;
  double gauge_x = 0.0;     // m
  double depth = 0.0;       // h, still-water depth, m
  double floor_y = 0.0;     // m: y of the bed surface
  ScenePlace depth_place, gauge_place;  // of `depth` and `gauge_x`: setup checks them against the still water
  double window_from = 0.0; // s: wave height measured in [window_from, window_to]
  double window_to = 0.0;
  double tolerance = 0.10;  // relative, on H
};

struct FluidConfig {
  double re_n = 2.1;    // radius of number density and gradient, in spacings
  double re_lap = 4.0;  // radius of the Laplacian (viscosity, PPE), in spacings
  double beta = 0.97;   // free surface: n* < beta n0
  double surface_count_ratio = 0.5;   // ... or fewer than this fraction of the lattice's neighbours
  PpeSource source = PpeSource::classic;
  std::vector<std::string> warnings;  // keys given for a mode the section does not run (SceneReader::applies)
  double relaxation = 0.2;    // classic: factor on the source (0.2 as in the public MPS code of Koshizuka's group)
  double mixed_gamma = 0.01;  // mixed: gamma of the number-density term
  bool ecs = false;           // hs: add the error-compensating source (Khayyer & Gotoh 2011)
  double hs_gamma = 0.0;      // hs: gamma of a fixed number-density term
  PressureGradient gradient = PressureGradient::minimum;
  // Density shift: a second PPE with the classic source (shift_relaxation)
  // whose gradient corrects positions only (not velocities), see docs/fluid.md.
  bool shift = false;
  double shift_relaxation = 0.2;
  double hyperviscosity = 0.0;  // nu4 (m^4/s) of the fourth-order artificial dissipation (0 = off)
  // Dirichlet value of the surface particles: p = 0 (the paper) or p = 0 extrapolated
  // from the surface surface_depth spacings beyond the centre (fluid/surface_pressure.hpp).
  bool surface_extrapolated = false;
  double surface_depth = 0.5;  // spacings
  // Artificial compressibility of the PPE (1/Pa): adds rho*compressibility/dt^2 to
  // -(lap p) of every unknown, as in the public MPS code of Koshizuka's group
  // (0.45e-9). Keeps the matrix positive definite for clusters that touch no
  // free surface. 0 = off.
  double compressibility = 0.45e-9;
  std::string solver = "cg_ic";  // cg_ic | cg_diag | cholmod
  double tolerance = 1e-8;       // relative residual |b - A p| / |b|
  int max_iterations = 2000;
  // amg_hypre: build the BoomerAMG hierarchy at most every that many steps
  // and keep it in between (the rebuild rule of fluid/amg_rebuild_policy.hpp
  // decides before; 1 = a fresh hierarchy every step). The kept hierarchy is
  // in the checkpoint, so restarts stay bitwise (session 9).
  int amg_setup_every = 1000;
  // amg_hypre: the preconditioner's cycle (fluid/amg_cycle.hpp): the finest
  // level additive (default, session 18) or the V-cycle on every level.
  AmgCycle amg_cycle = AmgCycle::additive_fine;
  bool warm_start = true;
  bool clip_negative = true;
  // Pairs nearer than weight_cap spacings count as at that distance in the
  // number density (Eq. 7) and the pressure gradient (Eq. 11); 0 = Eq. (6)
  // exactly (docs/fluid.md, "Robustness through impacts", session 10).
  double weight_cap = 0.5;
  bool collision = true;
  double collision_distance = 0.5;   // in spacings
  double collision_coefficient = 0.2;  // restitution e
  FluidIntegrator integrator = FluidIntegrator::euler;
  DtMode dt_mode = DtMode::fixed;
  double courant = 0.2;         // C of dt <= C l0 / |u|max
  double viscous_factor = 0.125;  // dt <= factor l0^2 / nu
  std::vector<MovingWallConfig> moving_walls;
  HydrostaticCheckConfig hydrostatic;
  DamBreakCheckConfig dam_break;
  WaveCheckConfig wave;
};

}  // namespace mpsfsi
