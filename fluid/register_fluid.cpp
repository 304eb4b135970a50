#include "fluid/register_fluid.hpp"

#include "common/reference_curve.hpp"
#include "common/scene/scene_reader.hpp"
#include "fluid/mps_fluid.hpp"
#include "fluid/ppe_solver.hpp"

namespace mpsfsi {

namespace {

int region_or_fail(SceneReader& r, const std::string& key, const SceneSpec& scene, std::string& name) {
  name = r.get_string(key, std::nullopt);
  const int k = scene.region_index(name);
  if (k < 0) {
    std::string known;
    for (const auto& g : scene.regions) known += (known.empty() ? "" : ", ") + g.name;
    r.fail(key, "no region named '" + name + "'; expected one of: " + known);
  }
  return k;
}

// A region that must hold wall particles (kind wall, or a `wall` shape, or dummy).
// what: what needs it, e.g. "a moving wall moves the particles of".
// dummy_ok: a dummy region may be meant (it moves as walls do); not where the pressure is
// read, since dummy particles are not in the PPE and hold none.
int wall_region_or_fail(SceneReader& r, const std::string& key, const SceneSpec& scene, std::string& name,
                        const std::string& what, bool dummy_ok = true) {
  const int k = region_or_fail(r, key, scene, name);
  const Kind kind = scene.regions[static_cast<std::size_t>(k)].kind;
  if (kind != Kind::wall && (kind != Kind::dummy || !dummy_ok))
    r.fail(key, "region '" + name + "' is of kind " + std::string(kind_name(kind)) + "; " + what +
                    (dummy_ok ? " a wall region (shape: wall, or kind wall or dummy)"
                              : " a wall region (shape: wall, or kind wall: dummy particles hold no pressure)"));
  return k;
}

// fluid_force is the water's force on wall (and solid) particles, zero on the fluid, and
// dummy particles are not in the PPE: a body probe of fluid_force over a fluid region, or
// of fluid_force or pressure over a dummy region, read zeros at every sample.
void refuse_fluid_force_off_walls(const SceneSpec& scene) {
  for (std::size_t i = 0; i < scene.probes.size(); ++i) {
    const ProbeSpec& p = scene.probes[i];
    if (p.type != ProbeType::body || (p.field != "fluid_force" && p.field != "pressure")) continue;
    const int k = scene.region_index(p.region);
    if (k < 0) continue;
    const Kind kind = scene.regions[static_cast<std::size_t>(k)].kind;
    const bool zero = kind == Kind::dummy || (kind == Kind::fluid && p.field == "fluid_force");
    if (!zero) continue;
    std::string others;
    for (const RegionSpec& g : scene.regions)
      if (g.kind == Kind::wall || g.kind == Kind::solid || (g.kind == Kind::fluid && p.field == "pressure"))
        others += (others.empty() ? "" : ", ") + g.name;
    const std::string why = kind == Kind::dummy
                                ? "dummy particles only count in the number density: they are not in the PPE, and "
                                  "their " + p.field + " is zero"
                                : "fluid_force is the force of the water on wall and solid particles (zero on the fluid)";
    throw SceneError(p.loc, "probes[" + std::to_string(i) + "].region",
                     "region '" + p.region + "' is of kind " + std::string(kind_name(kind)) + ", and " + why +
                         "; probe one of the other regions (" +
                         (others.empty() ? std::string("the scene has none") : others) + ")");
  }
}

// The `reference` key of a check: a CSV file (relative to the scene's folder), read once
// here so that a malformed file is the scene's error before anything runs.
std::string resolve_reference(SceneReader& r) {
  const std::string ref = r.get_file("reference", "a CSV 'T,Z'");
  try {
    (void)read_curve_csv(ref);
  } catch (const std::exception& e) {
    r.fail("reference", std::string(e.what()) + "; give a CSV with a header line and rows 'T,Z'");
  }
  return ref;
}

// The hydrostatic, dam-break and wave checks measure against formulas in g
// (rho g h, T = t sqrt(2g/L), the dispersion relation): without gravity they
// are NaN or meaningless, so such a scene is refused.
void require_gravity(SceneReader& c, const SceneSpec& scene, const char* check) {
  if (norm(scene.body_force) == 0.0)
    c.fail(check, std::string("the ") + check +
                      " check compares with a formula in the gravity g, and the scene's body_force is [0, 0]; "
                      "give body_force (e.g. [0, -9.81]) or remove the check");
}

void read_checks(SceneReader& c, const SceneSpec& scene, FluidConfig& cfg) {
  const double big = 1e300;
  for (const char* check : {"hydrostatic", "dam_break", "wave"})
    if (c.has(check)) require_gravity(c, scene, check);
  if (c.has("hydrostatic")) {
    SceneReader h = c.child("hydrostatic");
    auto& hc = cfg.hydrostatic;
    hc.enabled = true;
    hc.wall_region_index = wall_region_or_fail(h, "wall_region", scene, hc.wall_region,
                                               "the hydrostatic check reads the pressure profile of", false);
    hc.x_min = h.get_double("x_min", -big, {}, "m");
    hc.x_max = h.get_double("x_max", big, {}, "m");
    hc.y_min = h.get_double("y_min", -big, {}, "m");
    // The bottom band has no default: one of -1e300 .. -1e300 held no particle.
    hc.bottom_y_min = h.get_double("bottom_y_min", std::nullopt, {}, "m");
    hc.bottom_y_max = h.get_double("bottom_y_max", std::nullopt, {}, "m");
    if (hc.bottom_y_max < hc.bottom_y_min) h.fail("bottom_y_max", "must not be below bottom_y_min");
    hc.bottom_x_min = h.get_double("bottom_x_min", -big, {}, "m");
    hc.bottom_x_max = h.get_double("bottom_x_max", big, {}, "m");
    hc.average_from = h.get_double("average_from", 0.0, Bounds::non_negative(), "s");
    hc.tolerance = h.get_double("tolerance", 0.02, Bounds::positive(), "1");
    hc.profile_place = h.place("x_min");
    hc.bottom_place = h.place("bottom_y_min");
    if (h.has("kinetic_energy")) {
      SceneReader k = h.child("kinetic_energy");
      hc.energy_enabled = true;
      hc.energy_peak_until = k.get_double("peak_until", std::nullopt, Bounds::positive(), "s");
      hc.energy_late_from = k.get_double("late_from", std::nullopt, Bounds::positive(), "s");
      hc.energy_max_ratio = k.get_double("max_ratio", 0.1, Bounds::positive(), "1");
      if (hc.energy_late_from <= hc.energy_peak_until)
        k.fail("late_from", "must be later than peak_until: the late mean is compared with the settling peak before it");
      k.finish();
    }
    h.finish();
  }
  if (c.has("dam_break")) {
    SceneReader d = c.child("dam_break");
    auto& dc = cfg.dam_break;
    dc.enabled = true;
    dc.reference_file = resolve_reference(d);
    for (std::size_t k = 0, n = d.sequence_size("also_against"); k < n; ++k) {
      SceneReader a = d.item("also_against", k);
      DamBreakExtraReference e;
      e.name = a.get_string("name", std::nullopt);
      if (e.name.empty() || e.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
        a.fail("name", "'" + e.name + "' is not a check name: use lower-case letters, digits and '_' only");
      for (const auto& other : dc.also_against)
        if (other.name == e.name) a.fail("name", "'" + e.name + "' is given twice in also_against; name each curve once");
      e.file = resolve_reference(a);
      e.tolerance = a.get_double("tolerance", 0.05, Bounds::positive(), "1");
      a.finish();
      dc.also_against.push_back(std::move(e));
    }
    dc.column_width = d.get_double("column_width", std::nullopt, Bounds::positive(), "m");
    dc.width_place = d.place("column_width");
    dc.wall_x = d.get_double("wall_x", 0.0, {}, "m");
    dc.floor_y = d.get_double("floor_y", 0.0, {}, "m");
    dc.floor_place = d.place("floor_y");
    dc.t_max = d.get_double("t_max", 3.0, Bounds::positive(), "1");
    dc.tolerance = d.get_double("tolerance", 0.05, Bounds::positive(), "1");
    d.finish();
  }
  if (c.has("wave")) {
    SceneReader w = c.child("wave");
    auto& wc = cfg.wave;
    wc.enabled = true;
    wc.gauge_x = w.get_double("gauge_x", std::nullopt, {}, "m");
    if (wc.gauge_x < scene.domain_min.x || wc.gauge_x > scene.domain_max.x)
      w.fail("gauge_x", "is outside the domain's x range: no fluid can be there; put the gauge over the water");
    wc.depth = w.get_double("depth", std::nullopt, Bounds::positive(), "m");
    wc.floor_y = w.get_double("floor_y", 0.0, {}, "m");
    wc.depth_place = w.place("depth");
    wc.gauge_place = w.place("gauge_x");
    wc.window_from = w.get_double("window_from", std::nullopt, Bounds::non_negative(), "s");
    wc.window_to = w.get_double("window_to", std::nullopt, Bounds::positive(), "s");
    if (wc.window_to <= wc.window_from) w.fail("window_to", "must be larger than window_from");
    wc.tolerance = w.get_double("tolerance", 0.10, Bounds::positive(), "1");
    w.finish();
    if (cfg.moving_walls.empty())
      c.fail("wave", "the wave check needs a moving wall (moving_walls: [{region: ..., motion: piston, ...}])");
    // Its theory's height is 0 for a piston at rest, and a relative error against 0 passed anything.
    if (cfg.moving_walls.front().amplitude == 0.0)
      c.fail("wave", "the wave check compares with the wave of the first moving wall, and its amplitude is 0 (no "
                     "wave): give the piston an amplitude, or remove the check");
  }
  c.finish();
}

}  // namespace

FluidConfig read_fluid_config(const PhysicsSection& section, const SceneSpec& scene) {
  SceneReader r(section.config, scene.file, section.key_path, section.loc);
  FluidConfig cfg;
  cfg.re_n = r.get_double("re_n", 2.1, Bounds{1.0, 10.0, true, false}, "spacings");
  cfg.re_lap = r.get_double("re_lap", 4.0, Bounds{1.0, 10.0, true, false}, "spacings");
  cfg.beta = r.get_double("beta", 0.97, Bounds{0.0, 1.0, true, true}, "1");
  cfg.surface_count_ratio = r.get_double("surface_count_ratio", 0.5, Bounds::closed(0.0, 1.0), "1");
  // Keys of one mode (a source, the shift, the extrapolated surface, hypre): given with
  // another, they were ignored without a word; now warned about (SceneReader::applies).
  const auto applies = [&](const char* key, bool used, const std::string& mode) {
    return r.applies(key, used, mode, cfg.warnings);
  };
  const std::string src = r.get_string("source", std::string("classic"), {"classic", "mixed", "hs"});
  cfg.source = src == "mixed" ? PpeSource::mixed : src == "hs" ? PpeSource::hs : PpeSource::classic;
  if (applies("relaxation", cfg.source == PpeSource::classic, "source: classic"))
    cfg.relaxation = r.get_double("relaxation", 0.2, Bounds{0.0, 2.0, true, false}, "1");
  if (applies("mixed_gamma", cfg.source == PpeSource::mixed, "source: mixed"))
    cfg.mixed_gamma = r.get_double("mixed_gamma", 0.01, Bounds::closed(0.0, 1.0), "1");
  if (applies("ecs", cfg.source == PpeSource::hs, "source: hs")) cfg.ecs = r.get_bool("ecs", false);
  if (applies("hs_gamma", cfg.source == PpeSource::hs, "source: hs"))
    cfg.hs_gamma = r.get_double("hs_gamma", 0.0, Bounds::closed(0.0, 1.0), "1");
  {
    const std::string g = r.get_string("gradient", std::string("minimum"), {"minimum", "gc", "gc_minimum"});
    cfg.gradient = g == "gc" ? PressureGradient::gc
                   : g == "gc_minimum" ? PressureGradient::gc_minimum
                                       : PressureGradient::minimum;
  }
  cfg.shift = r.get_bool("shift", false);
  if (applies("shift_relaxation", cfg.shift, "shift: true"))
    cfg.shift_relaxation = r.get_double("shift_relaxation", 0.2, Bounds{0.0, 2.0, true, false}, "1");
  cfg.hyperviscosity = r.get_double("hyperviscosity", 0.0, Bounds::closed(0.0, 1.0), "m^4/s");
  cfg.surface_extrapolated =
      r.get_string("surface_pressure", std::string("zero"), {"zero", "extrapolated"}) == "extrapolated";
  if (applies("surface_depth", cfg.surface_extrapolated, "surface_pressure: extrapolated"))
    cfg.surface_depth = r.get_double("surface_depth", 0.5, Bounds::closed(0.0, 2.0), "spacings");
  cfg.compressibility = r.get_double("compressibility", 0.45e-9, Bounds::closed(0.0, 1e-3), "1/Pa");
  cfg.solver = r.get_string("solver", std::string("cg_ic"), ppe_solver_names());
  cfg.tolerance = r.get_double("tolerance", 1e-8, Bounds{0.0, 1.0, true, true}, "1");
  cfg.max_iterations = r.get_int("max_iterations", 2000, 1, 1000000);
  const bool amg = cfg.solver == "amg_hypre";
  if (applies("amg_setup_every", amg, "solver: amg_hypre"))
    cfg.amg_setup_every = r.get_int("amg_setup_every", 1000, 1, 1000);
  if (applies("amg_cycle", amg, "solver: amg_hypre"))
    cfg.amg_cycle = amg_cycle_from_name(r.get_string("amg_cycle", std::string("additive_fine"), amg_cycle_names()));
  cfg.warm_start = r.get_bool("warm_start", true);
  cfg.clip_negative = r.get_bool("clip_negative", true);
  cfg.weight_cap = r.get_double("weight_cap", 0.5, Bounds::closed(0.0, 1.0), "spacings");
  {
    SceneReader c = r.child("collision");
    cfg.collision = c.get_bool("enabled", true);
    cfg.collision_distance = c.get_double("distance", 0.5, Bounds{0.0, 2.1, true, false}, "spacings");
    cfg.collision_coefficient = c.get_double("coefficient", 0.2, Bounds::closed(0.0, 1.0), "1");
    c.finish();
  }
  {
    const std::string it = r.get_string("integrator", std::string("euler"), {"euler", "rk2", "rk2_ssp"});
    cfg.integrator = it == "rk2" ? FluidIntegrator::rk2 : it == "rk2_ssp" ? FluidIntegrator::rk2_ssp
                                                                          : FluidIntegrator::euler;
  }
  {
    SceneReader d = r.child("dt");
    cfg.dt_mode = d.get_string("mode", std::string("fixed"), {"fixed", "adaptive"}) == "adaptive" ? DtMode::adaptive
                                                                                               : DtMode::fixed;
    cfg.courant = d.get_double("courant", 0.2, Bounds{0.0, 1.0, true, false}, "1");
    cfg.viscous_factor = d.get_double("viscous", 0.125, Bounds{0.0, 1.0, true, false}, "1");
    d.finish();
  }
  const std::size_t nw = r.sequence_size("moving_walls");
  for (std::size_t k = 0; k < nw; ++k) {
    SceneReader w = r.item("moving_walls", k);
    MovingWallConfig m;
    m.region_index = wall_region_or_fail(w, "region", scene, m.region, "a moving wall moves the particles of");
    for (const auto& other : cfg.moving_walls)
      if (other.region_index == m.region_index)
        w.fail("region", "region '" + m.region + "' is given two motions; give each wall region one");
    w.get_string("motion", std::string("piston"), {"piston"});
    m.amplitude = w.get_double("amplitude", std::nullopt, Bounds::any(), "m");
    m.period = w.get_double("period", std::nullopt, Bounds::positive(), "s");
    m.phase = w.get_string("phase", std::string("two_pi"), {"two_pi", "paper"}) == "paper" ? PistonPhase::paper
                                                                                          : PistonPhase::two_pi;
    m.direction = w.get_vec2("direction", Vec2{1.0, 0.0}, {}, "1");
    if (norm(m.direction) == 0.0) w.fail("direction", "must not be the zero vector; e.g. [1, 0]");
    m.direction /= std::max(std::abs(m.direction.x), std::abs(m.direction.y));  // |x|^2 overflowed above 1e154
    m.direction /= norm(m.direction);
    m.ramp = w.get_double("ramp", 0.0, Bounds::non_negative(), "s");
    w.finish();
    cfg.moving_walls.push_back(m);
  }
  SceneReader c = r.child("checks");
  read_checks(c, scene, cfg);
  r.finish();
  refuse_fluid_force_off_walls(scene);
  return cfg;
}

void register_fluid(PhysicsRegistry& r) {
  r.add("fluid", [](const PhysicsSection& section, const SceneSpec& scene) -> std::unique_ptr<Physics> {
    return std::make_unique<MpsFluid>(read_fluid_config(section, scene), scene);
  });
}

}  // namespace mpsfsi
