#include "solid/solid_config.hpp"

#include <cmath>
#include <exception>

#include "common/io/csv_number.hpp"
#include "common/scene/scene_reader.hpp"

namespace mpsfsi {

namespace {

Selection read_selection(SceneReader& r, const SceneSpec& scene) {
  Selection s;
  s.key_path = r.path();
  s.loc = r.loc();
  int given = 0;
  if (r.has("region")) {
    ++given;
    const std::string name = r.get_string("region", std::nullopt);
    s.region = scene.region_index(name);
    if (s.region < 0) {
      std::string known;
      for (const auto& g : scene.regions) known += (known.empty() ? "" : ", ") + g.name;
      r.fail("region", "no region named '" + name + "'; expected one of: " + known);
    }
    s.describe = "region " + name;
  }
  if (r.has("box")) {
    ++given;
    SceneReader b = r.child("box");
    s.has_box = true;
    s.box_min = b.get_vec2("min", std::nullopt, {}, "m");
    s.box_max = b.get_vec2("max", std::nullopt, {}, "m");
    if (s.box_max.x < s.box_min.x || s.box_max.y < s.box_min.y)
      b.fail("max", "box max must be >= min in both components");
    b.finish();
    s.describe = "box";
  }
  if (r.has("at")) {
    ++given;
    s.has_at = true;
    s.at = r.get_vec2("at", std::nullopt, {}, "m");
    s.describe = "the particle nearest to 'at'";
  }
  if (given != 1)
    r.fail("", "give exactly one particle selection: region: NAME, box: {min: [x, y], max: [x, y]} or "
               "at: [x, y]");
  return s;
}

// A traction's `resultant` rescales the discrete sum of its forces, which is the value
// times a positive length: it must be a positive multiple of the value (a component given
// where the value's is 0 was ignored, one of 0 where the value's is not was ignored, and
// one of the other sign flipped the load).
void check_resultant(SceneReader& r, const Vec2& v, const Vec2& res) {
  const auto num = [](double x) { return csv_number(x); };
  const std::string both = "the value (" + num(v.x) + ", " + num(v.y) + ") and the resultant (" + num(res.x) +
                           ", " + num(res.y) + ")";
  const char* names[2] = {"x", "y"};
  const double vc[2] = {v.x, v.y}, rc[2] = {res.x, res.y};
  for (int c = 0; c < 2; ++c) {
    if ((vc[c] == 0.0) != (rc[c] == 0.0))
      r.fail("resultant", both + " differ in which components are 0 (" + names[c] +
                              "); the resultant rescales the value's forces, so give a resultant component exactly "
                              "where the value's is nonzero");
    if (vc[c] * rc[c] < 0.0)
      r.fail("resultant", both + " point opposite ways in " + names[c] +
                              "; the resultant rescales the value's forces: give them the same sign");
  }
  const double cross = v.x * res.y - v.y * res.x;
  if (std::abs(cross) > 1e-9 * norm(v) * norm(res))
    r.fail("resultant", both + " are not parallel; the resultant rescales the value's forces by one factor: give "
                            "a resultant in the value's direction");
}

void read_boundary(SceneReader& r, const SceneSpec& scene, SolidConfig& cfg) {
  BoundarySpec b;
  const std::string type = r.get_string(
      "type", std::nullopt, {"fixed", "prescribed", "traction", "point_load", "body_force"});
  if (type == "body_force" && !r.has("region") && !r.has("box") && !r.has("at")) {
    b.select.describe = "all solid particles";
  } else {
    b.select = read_selection(r, scene);
  }
  if (r.has("until")) {
    if (type == "fixed" || type == "prescribed")
      r.fail("until", "until releases a load (point_load, traction, body_force); a " + type +
                          " support holds for the whole run: remove until");
    b.until = r.get_double("until", std::nullopt, Bounds::non_negative(), "s");
    b.until_place = r.place("until");
  }
  if (type == "fixed") {
    b.type = BoundaryType::fixed;
    const std::string c = r.get_string("components", std::string("xy"), {"xy", "x", "y"});
    b.fix_x = c != "y";
    b.fix_y = c != "x";
    b.value = r.get_vec2("value", Vec2{}, {}, "m");
  } else if (type == "prescribed") {
    b.type = BoundaryType::prescribed;
    b.function = r.get_string("function", std::nullopt, {"timoshenko"});
    b.P = r.get_double("P", std::nullopt, {}, "N per unit thickness");
    b.L = r.get_double("L", std::nullopt, Bounds::positive(), "m");
    b.h = r.get_double("h", std::nullopt, Bounds::positive(), "m");
    b.origin = r.get_vec2("origin", Vec2{}, {}, "m");
  } else if (type == "traction") {
    b.type = BoundaryType::traction;
    b.value = r.get_vec2("value", std::nullopt, {}, "stress");
    b.parabolic = r.get_string("profile", std::string("uniform"), {"uniform", "parabolic"}) == "parabolic";
    if (r.has("resultant")) {
      b.resultant = r.get_vec2("resultant", std::nullopt, {}, "force");
      check_resultant(r, b.value, *b.resultant);
    }
    b.consistent = r.get_string("distribution", std::string("edge"), {"edge", "consistent"}) == "consistent";
  } else if (type == "point_load") {
    b.type = BoundaryType::point_load;
    b.value = r.get_vec2("force", std::nullopt, {}, "force per unit thickness");
  } else {
    b.type = BoundaryType::body_force;
    b.value = r.get_vec2("value", std::nullopt, {}, "m/s^2");
  }
  r.finish();
  cfg.boundaries.push_back(std::move(b));
}

// Records a point that must name a solid particle (ParticlePoint).
void must_be_on_solid(SceneReader& t, const std::string& key, Vec2 at, SolidConfig& cfg) {
  cfg.particle_points.push_back({at, t.place(key)});
}

void read_checks(SceneReader& c, SolidConfig& cfg) {
  if (c.has("timoshenko")) {
    SceneReader t = c.child("timoshenko");
    auto& k = cfg.timoshenko;
    k.enabled = true;
    k.P = t.get_double("P", std::nullopt, {}, "force");
    k.L = t.get_double("L", std::nullopt, Bounds::positive(), "m");
    k.h = t.get_double("h", std::nullopt, Bounds::positive(), "m");
    k.L_place = t.place("L");
    k.h_place = t.place("h");
    k.origin = t.get_vec2("origin", Vec2{}, {}, "m");
    k.tolerance = t.get_double("tolerance", 0.01, Bounds::positive(), "1");
    k.stress_tolerance = t.get_double("stress_tolerance", 0.05, Bounds::positive(), "1");
    k.stress_x = t.get_double("stress_x", 0.5 * k.L, {}, "m");
    k.stress_x_place = t.place("stress_x");
    k.edge_margin = t.get_double("edge_margin", 2.0, Bounds::non_negative(), "spacings");
    must_be_on_solid(t, "L", k.origin + Vec2{k.L, 0.0}, cfg);  // the tip, origin + (L, 0)
    // The reference is the beam that the scene supports and loads: the prescribed
    // support (Eq. 31) and the end load must be the check's P, L, h and origin (a
    // changed load with the check's P left as it was compared the run with another
    // beam, silently).
    auto num = [](double v) { return csv_number(v); };
    double resultant_y = 0.0;
    bool any_resultant = false;
    for (std::size_t q = 0; q < cfg.boundaries.size(); ++q) {
      const BoundarySpec& b = cfg.boundaries[q];
      if (b.type == BoundaryType::prescribed &&
          (b.P != k.P || b.L != k.L || b.h != k.h || b.origin.x != k.origin.x || b.origin.y != k.origin.y))
        t.fail("P", "the check's beam (P " + num(k.P) + ", L " + num(k.L) + ", h " + num(k.h) + ", origin (" +
                        num(k.origin.x) + ", " + num(k.origin.y) + ")) is not that of the prescribed support boundaries[" +
                        std::to_string(q) + "] (P " + num(b.P) + ", L " + num(b.L) + ", h " + num(b.h) + ", origin (" +
                        num(b.origin.x) + ", " + num(b.origin.y) + ")); give both the same beam");
      if (b.type == BoundaryType::traction && b.resultant) {
        resultant_y += b.resultant->y;
        any_resultant = true;
      }
    }
    if (any_resultant && std::abs(resultant_y - k.P) > 1e-9 * std::abs(k.P))
      t.fail("P", "the check's end load P " + num(k.P) + " is not the tractions' resultant (y: " + num(resultant_y) +
                      "); give the check the load the beam carries");
    t.finish();
  }
  if (c.has("fe_reference")) {
    SceneReader t = c.child("fe_reference");
    auto& k = cfg.fe_reference;
    k.enabled = true;
    k.file = t.get_file("file", "a CSV 'y,ux,uy'");
    try {
      for (const auto& row : read_numeric_csv(k.file, 3)) k.rows.push_back({row[0], row[1], row[2]});
    } catch (const std::exception& e) {
      t.fail("file", std::string(e.what()) + "; give a CSV with a header line and rows 'y,ux,uy'");
    }
    k.file_place = t.place("file");
    bool any_ux = false;
    for (const auto& row : k.rows) any_ux = any_ux || row[1] != 0.0;
    if (!any_ux)
      t.fail("file", "'" + k.file + "' has ux = 0 in every row; the check's error is relative to max |ux| of the "
                     "reference (the displacement of the loaded edge): give the reference's ux");
    k.x = t.get_double("x", std::nullopt, {}, "m");
    k.x_place = t.place("x");
    k.origin = t.get_vec2("origin", Vec2{}, {}, "m");
    must_be_on_solid(t, "origin", k.origin, cfg);
    k.tolerance = t.get_double("tolerance", 0.03, Bounds::positive(), "1");
    t.finish();
  }
  if (c.has("creep_bar")) {
    SceneReader t = c.child("creep_bar");
    auto& k = cfg.creep_bar;
    k.enabled = true;
    k.length = t.get_double("length", std::nullopt, Bounds::positive(), "m");
    k.stress = t.get_double("stress", std::nullopt, {}, "stress");
    k.length_place = t.place("length");
    k.place = c.place("creep_bar");
    if (!(k.stress > 0.0))
      t.fail("stress", "the reference u(t) = l[s/E + gamma (s - sY) t] is that of a bar in tension; give the bar's "
                       "tensile stress (> 0)");
    if (t.has("yield_stress")) {
      k.yield_stress = t.get_double("yield_stress", std::nullopt, Bounds::non_negative(), "stress");
      k.yield_place = t.place("yield_stress");
    }
    k.at = t.get_vec2("at", std::nullopt, {}, "m");
    must_be_on_solid(t, "at", k.at, cfg);
    k.component = t.get_string("component", std::string("y"), {"x", "y"}) == "x" ? 0 : 1;
    k.tolerance = t.get_double("tolerance", 0.01, Bounds::positive(), "1");
    // The reference's stress is the bar's load: a uniform traction along the bar.
    bool loaded = false, any = false;
    for (const BoundarySpec& b : cfg.boundaries)
      if (b.type == BoundaryType::traction && !b.parabolic) {
        any = true;
        loaded = loaded || std::abs(std::abs(k.component == 0 ? b.value.x : b.value.y) - std::abs(k.stress)) <=
                               1e-12 * std::abs(k.stress);
      }
    if (any && !loaded)
      t.fail("stress", "no uniform traction of the boundaries pulls the bar with " + csv_number(k.stress) +
                           " along " + (k.component == 0 ? "x" : "y") + "; give the check the bar's load");
    t.finish();
  }
  if (c.has("frequency")) {
    SceneReader t = c.child("frequency");
    auto& k = cfg.frequency;
    k.enabled = true;
    k.L = t.get_double("L", std::nullopt, Bounds::positive(), "m");
    k.h = t.get_double("h", std::nullopt, Bounds::positive(), "m");
    k.L_place = t.place("L");
    k.h_place = t.place("h");
    k.at = t.get_vec2("at", std::nullopt, {}, "m");
    must_be_on_solid(t, "at", k.at, cfg);
    k.tolerance = t.get_double("tolerance", 0.03, Bounds::positive(), "1");
    k.energy_tolerance = t.get_double("energy_tolerance", 0.01, Bounds::positive(), "1");
    k.energy_periods = t.get_double("energy_periods", 20.0, Bounds::positive(), "periods");
    t.finish();
    if (cfg.scheme == SolidScheme::static_)
      c.fail("frequency", "a static solve has no dynamics, so no frequency to measure: use scheme: explicit or "
                          "newmark (with initial: static and a load released by until: 0), or remove the check");
  }
  if (c.has("creep_crack")) {
    SceneReader t = c.child("creep_crack");
    auto& k = cfg.creep_crack;
    k.enabled = true;
    k.a = t.get_vec2("a", std::nullopt, {}, "m");
    k.b = t.get_vec2("b", std::nullopt, {}, "m");
    must_be_on_solid(t, "a", k.a, cfg);
    must_be_on_solid(t, "b", k.b, cfg);
    k.b_place = t.place("b");
    if (t.has("reference")) {
      const std::string what = "a CSV with a header line and rows 't_over_tf,Phi'";
      k.reference_file = t.get_file("reference", what);
      try {
        k.reference = read_curve_csv(k.reference_file);
      } catch (const std::exception& e) {
        t.fail("reference", std::string(e.what()) + "; give " + what);
      }
      if (k.reference.x.front() < 0.0 || k.reference.x.back() > 1.0)
        t.fail("reference", "'" + k.reference_file + "' has t/t_f from " + std::to_string(k.reference.x.front()) +
                                " to " + std::to_string(k.reference.x.back()) +
                                "; a master curve's first column is t/t_f, within [0, 1]");
      k.tolerance = t.get_double("tolerance", std::nullopt, Bounds::positive(), "1 (units of Phi)");
    } else if (t.has("tolerance")) {
      t.fail("tolerance", "a tolerance needs a reference curve to compare with: add 'reference: FILE.csv' "
                          "(t_over_tf,Phi) or remove 'tolerance'");
    }
    t.finish();
  }
  c.finish();
}

}  // namespace

SolidConfig read_solid_config(const PhysicsSection& section, const SceneSpec& scene) {
  SceneReader r(section.config, scene.file, section.key_path, section.loc);
  SolidConfig cfg;
  cfg.re_spacings = r.get_double("re", 3.0, {}, "spacings");
  if (!(cfg.re_spacings >= 1.0))
    r.fail("re", "re = " + std::to_string(cfg.re_spacings) +
                     " spacings leaves particles without bonds; use re >= 1 (the paper uses 3.0)");
  cfg.plane = r.get_string("plane", std::string("stress"), {"stress", "strain"}) == "strain" ? Plane::strain
                                                                                          : Plane::stress;
  const std::string scheme = r.get_string("scheme", std::string("static"), {"static", "explicit", "newmark"});
  cfg.scheme = scheme == "static" ? SolidScheme::static_
               : scheme == "explicit" ? SolidScheme::explicit_ : SolidScheme::newmark;
  cfg.solver = r.get_string("solver", std::string("cholmod"), {"cholmod", "umfpack"}) == "umfpack"
                   ? LinearSolver::umfpack : LinearSolver::cholmod;
  cfg.scheme_place = r.place("scheme");
  // Keys of the dynamic schemes: given to a scheme that does not use them, they were
  // ignored without a word; now validated and warned about (SceneReader::applies), and
  // their defaults are written to scene.used.yaml only for the schemes that use them.
  const bool dynamic = cfg.scheme != SolidScheme::static_, expl = cfg.scheme == SolidScheme::explicit_,
             newmark = cfg.scheme == SolidScheme::newmark;
  if (r.applies("damping", dynamic, "scheme: explicit or newmark", cfg.warnings)) {
    const double c = r.get_double("damping", 0.0, Bounds::non_negative(), "1/s");
    if (dynamic) cfg.damping = c;
  }
  if (r.applies("cfl", expl, "scheme: explicit", cfg.warnings)) {
    const double c = r.get_double("cfl", 0.9, {0.0, 1.0, true, false}, "1");
    if (expl) cfg.cfl = c;
  }
  if (r.applies("newmark", newmark && r.has("newmark"), "scheme: newmark", cfg.warnings)) {
    SceneReader n = r.child("newmark");
    cfg.gamma = n.get_double("gamma", 0.5, Bounds::closed(0.5, 1.0), "1");
    cfg.beta = n.get_double("beta", 0.25, {0.0, 0.5, true, false}, "1");
    if (cfg.beta < 0.25 * (0.5 + cfg.gamma) * (0.5 + cfg.gamma) - 1e-12)
      n.fail("beta", "beta < (gamma + 1/2)^2 / 4 is only conditionally stable; use beta = 0.25, gamma = 0.5");
    n.finish();
  }
  cfg.zero_dr_at_fixed = r.get_bool("zero_dr_at_fixed", false);
  const std::string surface = r.get_string("surface", std::string("literal"), {"literal", "trapezoid", "ghost"});
  cfg.surface = surface == "trapezoid" ? SurfaceModel::trapezoid
                : surface == "ghost"   ? SurfaceModel::ghost
                                       : SurfaceModel::literal;
  if (cfg.zero_dr_at_fixed && cfg.surface == SurfaceModel::ghost) {
    (void)r.applies("zero_dr_at_fixed", false, "surface: literal or trapezoid", cfg.warnings);  // ghosts give D, R
    cfg.zero_dr_at_fixed = false;
  }
  cfg.move_particles = r.get_bool("move_particles", false);
  if (r.applies("initial", dynamic, "scheme: explicit or newmark", cfg.warnings)) {
    const bool s = r.get_string("initial", std::string("rest"), {"rest", "static"}) == "static";
    if (dynamic) cfg.initial_static = s;
  }
  for (std::size_t k = 0, n = r.sequence_size("boundaries"); k < n; ++k) {
    SceneReader b = r.item("boundaries", k);
    read_boundary(b, scene, cfg);
  }
  for (std::size_t k = 0, n = r.sequence_size("cracks"); k < n; ++k) {
    SceneReader c = r.item("cracks", k);
    CrackSegment s;
    s.a = c.get_vec2("from", std::nullopt, {}, "m");
    s.b = c.get_vec2("to", std::nullopt, {}, "m");
    if (norm2(s.b - s.a) == 0.0) c.fail("to", "a crack needs two different end points");
    c.finish();
    cfg.cracks.push_back(s);
    cfg.crack_places.push_back(c.place("to"));
  }
  if (r.has("fracture")) {
    SceneReader f = r.child("fracture");
    cfg.fracture_strain = f.get_double("max_strain", std::nullopt, Bounds::positive(), "1");
    f.finish();
    if (cfg.scheme != SolidScheme::static_)
      r.fail("scheme", "fracture is evaluated only by scheme: static (after each equilibrium solve); with scheme: " +
                           scheme + " it would be ignored: use scheme: static or remove fracture");
  }
  // until: 0 releases a load at t = 0, so it acts only in the initial static state.
  for (const BoundarySpec& b : cfg.boundaries)
    if (b.until == 0.0 && !(cfg.scheme != SolidScheme::static_ && cfg.initial_static))
      b.until_place.fail("until: 0 releases the load at t = 0, before any step, so it would never act; it is for "
                         "a dynamic solid that starts from the static state under the load (initial: static): give "
                         "a later time or remove until");
  SceneReader c = r.child("checks");
  read_checks(c, cfg);
  r.finish();
  return cfg;
}

}  // namespace mpsfsi
