// The fluid section of a scene: defaults, validation and SceneError messages.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/scene/scene_error.hpp"
#include "common/scene/scene_spec.hpp"
#include "fluid/register_fluid.hpp"

namespace mpsfsi {
namespace {

const char* kBase = R"(name: t
spacing: 0.01
domain: {min: [-0.1, -0.1], max: [0.5, 0.5]}
body_force: [0, -9.81]
time: {end: 0.01, dt: 0.001}
materials: {water: {type: fluid, density: 1000, viscosity: 1.0e-6}}
regions:
  - {name: water, kind: fluid, material: water, shape: rectangle, min: [0, 0], max: [0.1, 0.1]}
  - {name: tank, kind: wall, shape: wall, min: [0, 0], max: [0.2, 0.2], sides: [left, right, bottom],
     layers: 2, dummy_layers: 2}
physics:
  - fluid: )";

FluidConfig read(const std::string& section) {
  const SceneSpec s = parse_scene(std::string(kBase) + section + "\n", "test.yaml");
  return read_fluid_config(s.physics.at(0), s);
}

// with_pad: the scene has a dummy region 'pad' as well.
std::string error_of(const std::string& section, bool with_pad = false) {
  try {
    std::string scene = kBase;
    if (with_pad)
      scene.replace(scene.find("physics:"), 8,
                    "  - {name: pad, kind: dummy, shape: rectangle, min: [0.3, 0], max: [0.35, 0.05]}\nphysics:");
    const SceneSpec s = parse_scene(scene + section + "\n", "test.yaml");
    read_fluid_config(s.physics.at(0), s);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(FluidConfig, Defaults) {
  const FluidConfig c = read("{}");
  EXPECT_EQ(c.re_n, 2.1);  // documented defaults, exact
  EXPECT_EQ(c.re_lap, 4.0);
  EXPECT_EQ(c.beta, 0.97);
  EXPECT_EQ(c.solver, "cg_ic");
  EXPECT_EQ(c.tolerance, 1e-8);
  EXPECT_EQ(c.compressibility, 0.45e-9);  // 1/Pa, the public MPS code's value
  EXPECT_TRUE(c.source == PpeSource::classic);
  EXPECT_TRUE(c.dt_mode == DtMode::fixed);
  EXPECT_TRUE(c.moving_walls.empty());
}

TEST(FluidConfig, PistonAndChecks) {
  const FluidConfig c = read(
      "{source: mixed, solver: cholmod, dt: {mode: adaptive, courant: 0.1}, "
      "moving_walls: [{region: tank, motion: piston, amplitude: 0.01, period: 1.0, phase: paper}]}");
  EXPECT_TRUE(c.source == PpeSource::mixed);
  EXPECT_EQ(c.solver, "cholmod");
  EXPECT_EQ(c.courant, 0.1);
  ASSERT_EQ(c.moving_walls.size(), 1u);
  EXPECT_EQ(c.moving_walls[0].region_index, 1);
  EXPECT_TRUE(c.moving_walls[0].phase == PistonPhase::paper);
}

TEST(FluidConfig, StabilityOptions) {
  const FluidConfig d = read("{}");
  EXPECT_TRUE(d.gradient == PressureGradient::minimum);  // Eq. (11) stays the default
  EXPECT_EQ(d.hyperviscosity, 0.0);                      // off by default, exact
  EXPECT_FALSE(d.shift);
  const FluidConfig c = read(
      "{source: hs, ecs: true, hs_gamma: 0.01, gradient: gc_minimum, hyperviscosity: 2.0e-7, shift: true, "
      "shift_relaxation: 0.1}");
  EXPECT_TRUE(c.source == PpeSource::hs);
  EXPECT_TRUE(c.ecs);
  EXPECT_EQ(c.hs_gamma, 0.01);
  EXPECT_TRUE(c.gradient == PressureGradient::gc_minimum);
  EXPECT_EQ(c.hyperviscosity, 2.0e-7);
  EXPECT_TRUE(c.shift);
  EXPECT_EQ(c.shift_relaxation, 0.1);
  EXPECT_NE(error_of("{gradient: sph}").find("gradient"), std::string::npos);       // unknown name
  EXPECT_NE(error_of("{hyperviscosity: -1}").find("hyperviscosity"), std::string::npos);  // < 0
}

TEST(FluidConfig, ErrorsNameTheKeyAndTheFix) {
  EXPECT_NE(error_of("{solvr: cg_ic}").find("solvr"), std::string::npos);           // unknown key rejected
  EXPECT_NE(error_of("{solver: amg}").find("physics[0].fluid.solver"), std::string::npos);
  EXPECT_NE(error_of("{beta: 1.5}").find("beta"), std::string::npos);               // out of (0, 1)
  EXPECT_NE(error_of("{compressibility: -1e-9}").find("compressibility"), std::string::npos);  // < 0
  const std::string e = error_of("{moving_walls: [{region: paddle, amplitude: 0.01, period: 1}]}");
  EXPECT_NE(e.find("paddle"), std::string::npos);
  EXPECT_NE(e.find("tank"), std::string::npos);  // lists the regions that exist
  // A moving wall must move a wall region, once (a fluid region ran, with its particles
  // never moved by the piston, and the wave check read -inf).
  EXPECT_NE(error_of("{moving_walls: [{region: water, amplitude: 0.01, period: 1}]}")
                .find("moving_walls[0].region: region 'water' is of kind fluid; a moving wall moves the particles "
                      "of a wall region (shape: wall, or kind wall or dummy)"),
            std::string::npos);
  EXPECT_NE(error_of("{checks: {hydrostatic: {wall_region: pad, bottom_y_min: 0, bottom_y_max: 1}}}", true)
                .find("hydrostatic.wall_region: region 'pad' is of kind dummy; the hydrostatic check reads the "
                      "pressure profile of a wall region (shape: wall, or kind wall: dummy particles hold no pressure)"),
            std::string::npos);
  EXPECT_NE(error_of("{checks: {hydrostatic: {wall_region: water}}}")
                .find("hydrostatic.wall_region: region 'water' is of kind fluid; the hydrostatic check reads the "
                      "pressure profile of a wall region"),
            std::string::npos);
  // The bottom band is required (its old default, -1e300 .. -1e300, held no particle), and
  // its y range must not be reversed.
  EXPECT_NE(error_of("{checks: {hydrostatic: {wall_region: tank}}}")
                .find("hydrostatic.bottom_y_min: required key 'bottom_y_min' is missing"),
            std::string::npos);
  EXPECT_NE(error_of("{checks: {hydrostatic: {wall_region: tank, bottom_y_min: -0.005, bottom_y_max: -0.015}}}")
                .find("hydrostatic.bottom_y_max: must not be below bottom_y_min"),
            std::string::npos);
  EXPECT_NE(error_of("{moving_walls: [{region: tank, amplitude: 0.01, period: 1}, "
                     "{region: tank, amplitude: 0.02, period: 2}]}")
                .find("moving_walls[1].region: region 'tank' is given two motions"),
            std::string::npos);
  EXPECT_NE(error_of("{checks: {dam_break: {reference: nope.csv, column_width: 0.1}}}").find("nope.csv"),
            std::string::npos);
  EXPECT_NE(error_of("{moving_walls: [{region: tank, amplitude: 0.01, period: 1}], "
                     "checks: {wave: {gauge_x: 1, depth: 0.3, window_from: 1, window_to: 2}}}")
                .find("wave.gauge_x: is outside the domain's x range"),
            std::string::npos);
  EXPECT_NE(error_of("{checks: {wave: {gauge_x: 0.3, depth: 0.3, window_from: 1, window_to: 2}}}").find("moving wall"),
            std::string::npos);
}

// The checks measured against formulas in g refuse a scene without gravity
// (the dam break's T = t sqrt(2g/L) was 0 at every step, and the check read
// "0 reference points").
TEST(FluidConfig, GravityChecksNeedGravity) {
  std::string base = kBase;
  base.replace(base.find("body_force: [0, -9.81]"), 22, "body_force: [0, 0]");
  for (const std::string check : {"hydrostatic: {wall_region: tank}", "dam_break: {reference: x.csv, column_width: 0.1}",
                                  "wave: {gauge_x: 1, depth: 0.3, window_from: 1, window_to: 2}"}) {
    std::string e;
    try {
      const SceneSpec s = parse_scene(base + "{checks: {" + check + "}}\n", "test.yaml");
      read_fluid_config(s.physics.at(0), s);
    } catch (const SceneError& err) {
      e = err.what();
    }
    EXPECT_NE(e.find("check compares with a formula in the gravity g, and the scene's body_force is [0, 0]"),
              std::string::npos)
        << check << ": " << e;
  }
}

// A body probe of fluid_force over a fluid region read zeros at every sample.
TEST(FluidConfig, FluidForceProbeOfAFluidRegion) {
  std::string scene = kBase;
  scene.replace(scene.find("physics:"), 8,
                "probes: [{name: f, type: body, field: fluid_force, region: water}]\nphysics:");
  try {
    const SceneSpec s = parse_scene(scene + "{}\n", "test.yaml");
    read_fluid_config(s.physics.at(0), s);
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("probes[0].region: region 'water' is of kind fluid, and fluid_force is the "
                                         "force of the water on wall and solid particles"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("probe one of the other regions (tank)"), std::string::npos) << e.what();
  }
}

// Dummy particles are not in the PPE: a body probe of pressure or fluid_force over a
// dummy region read zeros at every sample.
TEST(FluidConfig, PressureProbeOfADummyRegion) {
  for (const char* field : {"pressure", "fluid_force"}) {
    std::string scene = kBase;
    scene.replace(scene.find("physics:"), 8,
                  "  - {name: pad, kind: dummy, shape: rectangle, min: [0.3, 0], max: [0.35, 0.05]}\n"
                  "probes: [{name: f, type: body, field: " + std::string(field) + ", region: pad}]\nphysics:");
    std::string e;
    try {
      const SceneSpec s = parse_scene(scene + "{}\n", "test.yaml");
      read_fluid_config(s.physics.at(0), s);
    } catch (const SceneError& err) {
      e = err.what();
    }
    EXPECT_NE(e.find("probes[0].region: region 'pad' is of kind dummy, and dummy particles only count in the number "
                     "density: they are not in the PPE, and their " + std::string(field) + " is zero"),
              std::string::npos)
        << e;
    // the regions that do hold it: the water only for the pressure
    EXPECT_NE(e.find(std::string(field) == "pressure" ? "(water, tank)" : "(tank)"), std::string::npos) << e;
  }
}

// A wave check against a piston at rest compared the run with a height of 0 (and passed);
// a negative amplitude is the same stroke, and a huge direction is normalised.
TEST(FluidConfig, WaveCheckNeedsAMovingPiston) {
  const std::string wave = "checks: {wave: {gauge_x: 0.05, depth: 0.1, window_from: 0, window_to: 0.01}}}";
  EXPECT_NE(error_of("{moving_walls: [{region: tank, amplitude: 0, period: 1}], " + wave)
                .find("checks.wave: the wave check compares with the wave of the first moving wall, and its "
                      "amplitude is 0 (no wave)"),
            std::string::npos);
  EXPECT_EQ(error_of("{moving_walls: [{region: tank, amplitude: -0.01, period: 1}], " + wave), "");
  const FluidConfig c = read("{moving_walls: [{region: tank, amplitude: 0.01, period: 1, direction: [1e308, 1e308]}]}");
  EXPECT_NEAR(c.moving_walls.at(0).direction.x, std::sqrt(0.5), 1e-15);  // it was [0, 0]: |d|^2 overflowed
  EXPECT_NEAR(c.moving_walls.at(0).direction.y, std::sqrt(0.5), 1e-15);
}

// The hydrostatic check's kinetic_energy criterion.
TEST(FluidConfig, HydrostaticKineticEnergy) {
  const std::string h =
      "{checks: {hydrostatic: {wall_region: tank, bottom_y_min: -0.015, bottom_y_max: -0.005, kinetic_energy: ";
  const FluidConfig c = read(h + "{peak_until: 0.002, late_from: 0.008}}}}");
  EXPECT_TRUE(c.hydrostatic.energy_enabled);
  EXPECT_EQ(c.hydrostatic.energy_peak_until, 0.002);
  EXPECT_EQ(c.hydrostatic.energy_late_from, 0.008);
  EXPECT_EQ(c.hydrostatic.energy_max_ratio, 0.1);  // documented default
  EXPECT_FALSE(read("{checks: {hydrostatic: {wall_region: tank, bottom_y_min: -0.015, bottom_y_max: -0.005}}}")
                   .hydrostatic.energy_enabled);
  EXPECT_NE(error_of(h + "{peak_until: 0.005, late_from: 0.004}}}}")
                .find("kinetic_energy.late_from: must be later than peak_until"),
            std::string::npos);
  // late_from at or past time.end is not an error (a shortened run, --set
  // time.end=...): the check then fails and says why (KineticEnergyCheck...).
  EXPECT_TRUE(read(h + "{peak_until: 0.002, late_from: 0.01}}}}").hydrostatic.energy_enabled);
  EXPECT_NE(error_of(h + "{late_from: 0.008}}}}").find("peak_until"), std::string::npos);  // required
  EXPECT_NE(error_of(h + "{peak_until: 0.002, late_from: 0.008, max_ratio: 0}}}}").find("max_ratio"),
            std::string::npos);
}

// The dam-break check's further curves (also_against): each has its own name,
// its file resolved to an absolute path, and a tolerance; mistakes name the key.
TEST(FluidConfig, DamBreakAlsoAgainst) {
  const std::string csv = std::string(MPSFSI_SOURCE_DIR) + "/cases/dam_break/koshizuka_oka_1996_mps.csv";
  const std::string head = "{checks: {dam_break: {reference: " + csv + ", column_width: 0.1, also_against: [";
  const FluidConfig c = read(head + "{name: ko_mps, reference: " + csv + ", tolerance: 0.03}]}}}");
  ASSERT_EQ(c.dam_break.also_against.size(), 1u);
  EXPECT_EQ(c.dam_break.also_against[0].name, "ko_mps");
  EXPECT_EQ(c.dam_break.also_against[0].file, csv);
  EXPECT_EQ(c.dam_break.also_against[0].tolerance, 0.03);
  EXPECT_TRUE(read("{checks: {dam_break: {reference: " + csv + ", column_width: 0.1}}}").dam_break.also_against.empty());
  const std::string bad_name = error_of(head + "{name: K&O, reference: " + csv + "}]}}}");
  EXPECT_NE(bad_name.find("also_against[0].name"), std::string::npos) << bad_name;
  EXPECT_NE(bad_name.find("lower-case"), std::string::npos);
  const std::string twice =
      error_of(head + "{name: a, reference: " + csv + "}, {name: a, reference: " + csv + "}]}}}");
  EXPECT_NE(twice.find("also_against[1].name"), std::string::npos) << twice;
  const std::string missing = error_of(head + "{name: a, reference: nope.csv}]}}}");
  EXPECT_NE(missing.find("nope.csv"), std::string::npos) << missing;
  EXPECT_NE(error_of(head + "{name: a, reference: " + csv + ", tolerance: 0}]}}}").find("tolerance"),
            std::string::npos);
  EXPECT_NE(error_of(head + "{name: a, reference: " + csv + ", tolrance: 0.1}]}}}").find("tolrance"),
            std::string::npos);
}

TEST(FluidConfig, Integrator) {
  EXPECT_EQ(read("{}").integrator, FluidIntegrator::euler);  // default: the semi-implicit step once
  EXPECT_EQ(read("{integrator: rk2}").integrator, FluidIntegrator::rk2);
  EXPECT_EQ(read("{integrator: rk2_ssp}").integrator, FluidIntegrator::rk2_ssp);
  const std::string e = error_of("{integrator: rk4}");
  EXPECT_NE(e.find("physics[0].fluid.integrator"), std::string::npos) << e;  // names the key
  EXPECT_NE(e.find("rk2"), std::string::npos) << e;                         // and the allowed values
}

TEST(FluidConfig, AmgSetupEvery) {
  // Default: the hierarchy is kept until the rebuild rule or 1000 steps call
  // for a new one (the setting of issue 4's loss goal; restarts stay bitwise).
  EXPECT_EQ(read("{}").amg_setup_every, 1000);
  EXPECT_EQ(read("{amg_setup_every: 1}").amg_setup_every, 1);  // a fresh hierarchy every step
  EXPECT_EQ(read("{amg_setup_every: 8}").amg_setup_every, 8);  // read with any solver (used by amg_hypre only)
  const std::string e = error_of("{amg_setup_every: 0}");
  EXPECT_NE(e.find("physics[0].fluid.amg_setup_every"), std::string::npos) << e;
}

TEST(FluidConfig, AmgCycle) {
  // Default: the finest level additive (fluid/amg_cycle.hpp, session 18).
  EXPECT_EQ(read("{}").amg_cycle, AmgCycle::additive_fine);
  EXPECT_EQ(read("{amg_cycle: v}").amg_cycle, AmgCycle::v);
  EXPECT_EQ(read("{amg_cycle: additive_fine}").amg_cycle, AmgCycle::additive_fine);
  const std::string e = error_of("{amg_cycle: w}");
  EXPECT_NE(e.find("physics[0].fluid.amg_cycle"), std::string::npos) << e;  // names the key
  EXPECT_NE(e.find("additive_fine"), std::string::npos) << e;               // and the allowed values
}

// Keys of a mode the section does not run (another source, no shift, the paper's surface
// pressure, a solver other than hypre) were ignored without a word: validated, unused and
// warned about, naming the key, its line and the mode; no default is written for them.
TEST(FluidConfig, KeysOfAModeNotRunAreWarnedAbout) {
  EXPECT_TRUE(read("{}").warnings.empty());
  EXPECT_TRUE(read("{source: mixed, mixed_gamma: 0.05}").warnings.empty());
  for (const char* k : {"relaxation: 0.3", "mixed_gamma: 0.05", "ecs: true", "hs_gamma: 0.01",
                        "shift_relaxation: 0.1", "surface_depth: 0.4", "amg_setup_every: 8", "amg_cycle: v"}) {
    const std::string key = std::string(k).substr(0, std::string(k).find(':'));
    const FluidConfig c = read(std::string("{source: ") + (key == "relaxation" ? "hs" : "classic") + ", " + k + "}");
    ASSERT_EQ(c.warnings.size(), 1u) << k;
    EXPECT_NE(c.warnings[0].find("physics[0].fluid." + key + " (test.yaml:12) is not used: it applies only with "),
              std::string::npos)
        << c.warnings[0];
  }
  EXPECT_NE(read("{amg_cycle: v}").warnings.at(0).find("applies only with solver: amg_hypre; remove it, or set "
                                                          "solver: amg_hypre"),
            std::string::npos);
  EXPECT_NE(error_of("{amg_cycle: w}").find("additive_fine"), std::string::npos);  // still validated
  // Nothing written for keys that do not apply: scene.used.yaml of a classic scene has no mixed_gamma.
  const SceneSpec s = parse_scene(std::string(kBase) + "{}\n", "test.yaml");
  read_fluid_config(s.physics.at(0), s);
  EXPECT_FALSE(s.physics.at(0).config["mixed_gamma"].IsDefined());
  EXPECT_TRUE(s.physics.at(0).config["relaxation"].IsDefined());
}

TEST(FluidConfig, SurfacePressure) {
  EXPECT_FALSE(read("{}").surface_extrapolated);  // default: the paper's p = 0 at the surface particles
  EXPECT_DOUBLE_EQ(read("{}").surface_depth, 0.5);
  const FluidConfig c = read("{surface_pressure: extrapolated, surface_depth: 0.4}");
  EXPECT_TRUE(c.surface_extrapolated);
  EXPECT_DOUBLE_EQ(c.surface_depth, 0.4);
  const std::string e = error_of("{surface_pressure: ghost}");
  EXPECT_NE(e.find("physics[0].fluid.surface_pressure"), std::string::npos) << e;
  EXPECT_NE(e.find("extrapolated"), std::string::npos) << e;
  const std::string d = error_of("{surface_depth: -1}");
  EXPECT_NE(d.find("physics[0].fluid.surface_depth"), std::string::npos) << d;
}

}  // namespace
}  // namespace mpsfsi
