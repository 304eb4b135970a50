// validate_scene: the typed reading of a parsed scene tree (docs/scene-format.md).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "common/scene/scene_reader.hpp"
#include "common/scene/scene_spec.hpp"
#include "common/scene/scene_text.hpp"
#include "common/scene/suggest.hpp"
#include "common/scene/yaml_util.hpp"

namespace mpsfsi {

namespace {

using Strings = std::vector<std::string>;

bool contains(const Strings& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// Rejects keys of `all` that are present but do not apply here, with a reason
// better than "unknown key".
void reject_inapplicable(const SceneReader& r, const Strings& all, const Strings& applicable,
                         const std::string& what) {
  for (const auto& k : all)
    if (!contains(applicable, k) && r.has(k))
      r.fail(k, "'" + k + "' does not apply to " + what + "; remove it (keys here: " +
                    join_names(applicable) + ")");
}

// A name that becomes a file name (the scene's NAME.pvd and vtk/NAME_*.vtu, a
// probe's probes/NAME.csv): letters, digits, '_', '-', '.', and not '.' first.
// Mapping other characters to '_' wrote "a/b" and "a_b" to one file, and
// "../x" outside --out.
std::string file_name(const SceneReader& r, const std::string& key, const std::string& name,
                      const std::string& what, const std::string& files) {
  const auto plain = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; };
  // Not starting with '.': a hidden file, and ".tmp-" names are the atomic writes' temporaries.
  const bool ok = !name.empty() && name.front() != '.' &&
                  std::all_of(name.begin(), name.end(), [&](char c) { return plain(c) || c == '.'; });
  if (!ok) {
    std::string e;
    for (char c : name) e += plain(c) ? c : '_';
    r.fail(key, what + " name '" + name + "' names its files (" + files +
                    "): use only letters, digits, '_', '-' and '.', not first, e.g. '" +
                    (e.empty() ? what + "1" : e) + "'");
  }
  return name;
}

// Rejects a name used twice in one list (materials, regions, probes, checks).
void check_unique(const std::map<std::string, SourceLoc>& seen, const std::string& name,
                  const SourceLoc& loc, const std::string& path, const std::string& what) {
  const auto it = seen.find(name);
  if (it != seen.end())
    throw SceneError(loc, path, what + " name '" + name + "' is used twice (first at line " +
                                    std::to_string(it->second.line) + "); names must be unique");
}

MaterialSpec read_material(SceneReader& m, const std::string& name) {
  MaterialSpec s;
  s.name = name;
  s.loc = m.loc();
  const std::string type = m.get_string("type", std::nullopt, {"fluid", "elastic", "viscoplastic"});
  static const Strings all = {"type",    "density",      "viscosity", "young",
                              "poisson", "yield_stress", "fluidity",  "hardening"};
  Strings keys;
  if (type == "fluid") {
    s.type = MaterialType::fluid;
    keys = {"type", "density", "viscosity"};
  } else if (type == "elastic") {
    s.type = MaterialType::elastic;
    keys = {"type", "density", "young", "poisson"};
  } else {
    s.type = MaterialType::viscoplastic;
    keys = all;
    keys.erase(std::find(keys.begin(), keys.end(), "viscosity"));
  }
  reject_inapplicable(m, all, keys, "a material of type '" + type + "'");
  s.density = m.get_double("density", 1000.0, Bounds::positive(), "kg/m^3");
  if (s.type == MaterialType::fluid) {
    s.viscosity = m.get_double("viscosity", 1.0e-6, Bounds::non_negative(), "m^2/s");
  } else {
    s.young = m.get_double("young", std::nullopt, Bounds::positive(), "Pa");
    s.poisson = m.get_double("poisson", std::nullopt, Bounds::any(), "1");
    if (s.poisson >= 0.5)
      m.fail("poisson", "Poisson's ratio " + format_number(s.poisson) +
                            " is not allowed: nu = 0.5 is an incompressible solid (bulk modulus "
                            "E/(3(1-2 nu)) infinite) and nu > 0.5 is not physical; expected a "
                            "number in [0, 0.5), e.g. 0.49 for a nearly incompressible solid");
    if (s.poisson < 0.0)
      m.fail("poisson", "Poisson's ratio " + format_number(s.poisson) +
                            " is negative; expected a number in [0, 0.5)");
  }
  if (s.type == MaterialType::viscoplastic) {
    s.yield_stress = m.get_double("yield_stress", std::nullopt, Bounds::positive(), "Pa");
    s.fluidity = m.get_double("fluidity", std::nullopt, Bounds::non_negative(), "1/(Pa s)");
    s.hardening = m.get_double("hardening", 0.0, Bounds::non_negative(), "Pa");
  }
  m.finish();
  return s;
}

RegionSpec read_region(SceneReader& r, std::size_t k, const SceneSpec& scene) {
  RegionSpec g;
  g.loc = r.loc();
  g.key_path = r.path();
  g.name = r.get_string("name", "region" + std::to_string(k));
  const std::string shape =
      r.get_string("shape", std::nullopt, {"rectangle", "disk", "polygon", "wall"});
  static const Strings shape_keys_all = {"min",    "max",   "center",      "radius", "points",
                                         "sides",  "layers", "dummy_layers"};
  Strings shape_keys;
  if (shape == "rectangle") {
    g.shape = Shape::rectangle;
    shape_keys = {"min", "max"};
  } else if (shape == "disk") {
    g.shape = Shape::disk;
    shape_keys = {"center", "radius"};
  } else if (shape == "polygon") {
    g.shape = Shape::polygon;
    shape_keys = {"points"};
  } else {
    g.shape = Shape::wall;
    shape_keys = {"min", "max", "sides", "layers", "dummy_layers"};
  }
  reject_inapplicable(r, shape_keys_all, shape_keys, "a region of shape '" + shape + "'");

  const std::string kind =
      g.shape == Shape::wall
          ? r.get_string("kind", std::string("wall"), {"wall"})
          : r.get_string("kind", std::nullopt, {"fluid", "wall", "dummy", "solid"});
  parse_kind(kind, g.kind);
  if (g.kind == Kind::fluid || g.kind == Kind::solid) {
    g.material = r.get_string("material", std::nullopt);
    g.material_index = scene.material_index(g.material);
    if (g.material_index < 0) {
      Strings names;
      for (const auto& m : scene.materials) names.push_back(m.name);
      r.fail("material", "unknown material '" + g.material + "'" + did_you_mean(g.material, names) +
                             "; materials defined under 'materials:': " + join_names(names));
    }
    const MaterialSpec& m = scene.materials[static_cast<std::size_t>(g.material_index)];
    if (g.kind == Kind::fluid && m.type != MaterialType::fluid)
      r.fail("material", "material '" + g.material +
                             "' is a solid material but this region has kind 'fluid'; use a "
                             "material of type fluid (or kind: solid)");
    if (g.kind == Kind::solid && m.type == MaterialType::fluid)
      r.fail("material", "material '" + g.material +
                             "' is a fluid but this region has kind 'solid'; use a material of "
                             "type elastic or viscoplastic (or kind: fluid)");
  } else if (r.has("material")) {
    r.fail("material", "a region of kind '" + kind +
                           "' takes no material (walls and dummies are fixed); remove it");
  }

  switch (g.shape) {
    case Shape::rectangle:
    case Shape::wall:
      g.min = r.get_vec2("min", std::nullopt, Bounds::any(), "m");
      g.max = r.get_vec2("max", std::nullopt, Bounds::any(), "m");
      if (g.shape == Shape::rectangle ? (g.max.x < g.min.x || g.max.y < g.min.y)
                                      : (g.max.x <= g.min.x || g.max.y <= g.min.y))
        r.fail("max", "max (" + format_number(g.max.x) + ", " + format_number(g.max.y) +
                          ") must be " + (g.shape == Shape::rectangle ? "at least" : "greater than") +
                          " min (" + format_number(g.min.x) + ", " + format_number(g.min.y) +
                          ") in x and y; swap them or fix the numbers");
      break;
    case Shape::disk:
      g.center = r.get_vec2("center", std::nullopt, Bounds::any(), "m");
      g.radius = r.get_double("radius", std::nullopt, Bounds::positive(), "m");
      break;
    case Shape::polygon: {
      g.points = r.get_vec2_list("points", 3);
      double area2 = 0.0;
      for (std::size_t i = 0; i < g.points.size(); ++i)
        area2 += cross(g.points[i], g.points[(i + 1) % g.points.size()]);
      if (!(std::abs(area2) > 0.0))
        r.fail("points", "the polygon has zero area (its points lie on one line); give at "
                         "least 3 points that enclose an area");
      break;
    }
  }
  if (g.shape == Shape::wall) {
    const Strings sides =
        r.get_string_list("sides", Strings{"left", "right", "bottom"}, {"left", "right", "bottom", "top"});
    if (sides.empty())
      r.fail("sides", "no side given; expected a non-empty subset of [left, right, bottom, top]");
    for (std::size_t i = 0; i < sides.size(); ++i) {
      if (std::find(sides.begin(), sides.begin() + static_cast<std::ptrdiff_t>(i), sides[i]) !=
          sides.begin() + static_cast<std::ptrdiff_t>(i))
        r.fail("sides", "side '" + sides[i] + "' is listed twice; list each side once");
      g.sides.push_back(sides[i] == "left"    ? WallSide::left
                        : sides[i] == "right" ? WallSide::right
                        : sides[i] == "bottom" ? WallSide::bottom
                                               : WallSide::top);
    }
    g.layers = r.get_int("layers", 1, 1, 1000);
    g.dummy_layers = r.get_int("dummy_layers", 2, 0, 1000);
  }
  g.velocity = r.get_vec2("velocity", Vec2{0.0, 0.0}, Bounds::any(), "m/s");
  // Only the fluid reads it: a wall kept it as a sliding wall's velocity in the viscous
  // term without moving, and a solid ignored it.
  if (g.kind != Kind::fluid && (g.velocity.x != 0.0 || g.velocity.y != 0.0))
    r.fail("velocity", std::string("only a fluid region's particles start with a velocity, and this region is of "
                                   "kind ") + std::string(kind_name(g.kind)) +
                           ": walls move by physics.fluid.moving_walls, and a solid starts at rest (or from its "
                           "static deflection, physics.solid.initial); remove it");
  r.finish();
  return g;
}

ProbeSpec read_probe(SceneReader& r, std::size_t k, const SceneSpec& scene) {
  ProbeSpec p;
  p.loc = r.loc();
  p.name = file_name(r, "name", r.get_string("name", "probe" + std::to_string(k)), "probe",
                     "probes/NAME.csv");
  const std::string type = r.get_string("type", std::nullopt, {"point", "line", "particle", "body", "gauge"});
  static const Strings all = {"at", "radius", "from", "to", "samples", "particle", "region", "x", "field"};
  Strings keys;
  if (type == "point") { p.type = ProbeType::point; keys = {"at", "radius", "field"}; }
  else if (type == "line") { p.type = ProbeType::line; keys = {"from", "to", "samples", "radius", "field"}; }
  else if (type == "particle") { p.type = ProbeType::particle; keys = {"particle", "field"}; }
  else if (type == "body") { p.type = ProbeType::body; keys = {"region", "field"}; }
  else { p.type = ProbeType::gauge; keys = {"x"}; }
  reject_inapplicable(r, all, keys, "a probe of type '" + type + "'");
  // A gauge samples the fluid particles' positions (their highest y near x).
  p.field = p.type == ProbeType::gauge ? std::string("position") : r.get_string("field", std::nullopt);
  switch (p.type) {
    case ProbeType::point:
      p.at = r.get_vec2("at", std::nullopt, Bounds::any(), "m");
      p.radius = r.get_double("radius", 0.0, Bounds::non_negative(), "m");
      break;
    case ProbeType::line:
      p.from = r.get_vec2("from", std::nullopt, Bounds::any(), "m");
      p.to = r.get_vec2("to", std::nullopt, Bounds::any(), "m");
      if (p.to.x == p.from.x && p.to.y == p.from.y)
        r.fail("to", "is the same point as from; a line probe samples between two different points "
                     "(for one point use type: point)");
      p.samples = r.get_int("samples", 20, 2, 1000000);
      p.radius = r.get_double("radius", 0.0, Bounds::non_negative(), "m");
      break;
    case ProbeType::particle:
      p.particle = r.get_int("particle", std::nullopt, 0);
      break;
    case ProbeType::gauge:
      p.x = r.get_double("x", std::nullopt, Bounds::any(), "m");
      if (p.x < scene.domain_min.x || p.x > scene.domain_max.x)
        r.fail("x", format_number(p.x) + " is outside the domain's x range [" + format_number(scene.domain_min.x) +
                        ", " + format_number(scene.domain_max.x) + "]; move the gauge inside");
      break;
    case ProbeType::body: {
      p.region = r.get_string("region", std::nullopt);
      if (scene.region_index(p.region) < 0) {
        Strings names;
        for (const auto& g : scene.regions) names.push_back(g.name);
        r.fail("region", "unknown region '" + p.region + "'" + did_you_mean(p.region, names) +
                             "; regions: " + join_names(names));
      }
      break;
    }
  }
  p.every = r.get_double("every", 0.0, Bounds::non_negative(), "s");
  const auto inside = [&](const char* key, const Vec2& x) {
    if (x.x < scene.domain_min.x || x.x > scene.domain_max.x || x.y < scene.domain_min.y ||
        x.y > scene.domain_max.y)
      r.fail(key, "(" + format_number(x.x) + ", " + format_number(x.y) +
                      ") is outside the domain (" + format_number(scene.domain_min.x) + ", " +
                      format_number(scene.domain_min.y) + ") - (" +
                      format_number(scene.domain_max.x) + ", " + format_number(scene.domain_max.y) +
                      "): no particle can be there; move the probe inside");
  };
  if (p.type == ProbeType::point) inside("at", p.at);
  if (p.type == ProbeType::line) {
    inside("from", p.from);
    inside("to", p.to);
  }
  r.finish();
  return p;
}

CheckSpec read_check(SceneReader& r, std::size_t k, const SceneSpec& scene) {
  CheckSpec c;
  c.loc = r.loc();
  c.name = r.get_string("name", "check" + std::to_string(k));
  c.probe = r.get_string("probe", std::nullopt);
  const bool found = std::any_of(scene.probes.begin(), scene.probes.end(),
                                 [&](const ProbeSpec& p) { return p.name == c.probe; });
  if (!found) {
    Strings names;
    for (const auto& p : scene.probes) names.push_back(p.name);
    r.fail("probe", "unknown probe '" + c.probe + "'" + did_you_mean(c.probe, names) +
                        "; probes: " + join_names(names));
  }
  c.component = r.get_int("component", 0, 0, kDim - 1);
  c.reference = r.get_double("reference", std::nullopt, Bounds::any());
  c.tolerance = r.get_double("tolerance", std::nullopt, Bounds::positive());
  c.relative = r.get_bool("relative", true);
  if (c.relative && c.reference == 0.0)
    r.fail("relative", "a relative error against reference 0 is undefined; set relative: false "
                       "(absolute error) or give a non-zero reference");
  r.finish();
  return c;
}

void read_physics(SceneReader& top, SceneSpec& s) {
  const std::size_t n = top.sequence_size("physics");
  YAML::Node list = top.node()["physics"];
  for (std::size_t k = 0; k < n; ++k) {
    YAML::Node item = list[k];
    const std::string path = "physics[" + std::to_string(k) + "]";
    const SourceLoc loc = loc_of(item, s.file, top.loc("physics"));
    PhysicsSection p;
    if (item.IsScalar()) {
      p.name = item.Scalar();
      YAML::Node m(YAML::NodeType::Map);
      YAML::Node cfg(YAML::NodeType::Map);
      cfg.SetStyle(YAML::EmitterStyle::Flow);
      m[p.name] = cfg;
      list[k] = m;  // `- solid` is used as `- solid: {}`
      item.reset(list[k]);
    } else if (item.IsMap() && item.size() == 1 && item.begin()->first.IsScalar()) {
      p.name = item.begin()->first.Scalar();
      const YAML::Node cfg = item[p.name];
      if (cfg.IsNull()) {
        YAML::Node empty(YAML::NodeType::Map);
        empty.SetStyle(YAML::EmitterStyle::Flow);
        item[p.name] = empty;
      }
      else if (!cfg.IsMap())
        throw SceneError(loc, path + "." + p.name,
                         "expected the module's settings as a map of 'key: value' lines, got " +
                             node_kind(cfg));
    } else if (item.IsMap()) {
      Strings keys;
      for (auto it = item.begin(); it != item.end(); ++it)
        keys.push_back(it->first.IsScalar() ? it->first.Scalar() : "?");
      throw SceneError(loc, path, "an item of 'physics' is a module name ('- solid') or one "
                                  "'- name: {settings}' map, got a map with keys " +
                                      join_names(keys) + "; indent the settings under the name");
    } else {
      throw SceneError(loc, path, "expected a module name or '- name: {settings}', got " +
                                      node_kind(item));
    }
    for (const auto& q : s.physics)
      if (q.name == p.name)
        throw SceneError(loc, path, "physics module '" + p.name + "' is listed twice (first at "
                                    "line " + std::to_string(q.loc.line) + "); list it once");
    p.key_path = path + "." + p.name;
    p.loc = loc;
    p.config = item[p.name];
    s.physics.push_back(std::move(p));
  }
}

}  // namespace

int SceneSpec::material_index(const std::string& n) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == n) return static_cast<int>(i);
  return -1;
}

int SceneSpec::region_index(const std::string& n) const {
  for (std::size_t i = 0; i < regions.size(); ++i)
    if (regions[i].name == n) return static_cast<int>(i);
  return -1;
}

SceneSpec validate_scene(YAML::Node root, const std::string& file) {
  SceneSpec s;
  s.file = file;
  SceneReader top(root, file, "");
  s.name = file_name(top, "name", top.get_string("name", std::string("scene")), "scene",
                     "NAME.pvd, vtk/NAME_*.vtu");
  s.description = top.get_string("description", std::string());
  s.spacing = top.get_double("spacing", std::nullopt, Bounds::positive(), "m");
  s.lattice_origin = top.get_vec2("lattice_origin", Vec2{0.0, 0.0}, Bounds::any(), "m");
  {
    SceneReader d = top.child("domain", true);
    s.domain_min = d.get_vec2("min", std::nullopt, Bounds::any(), "m");
    s.domain_max = d.get_vec2("max", std::nullopt, Bounds::any(), "m");
    if (!(s.domain_max.x > s.domain_min.x && s.domain_max.y > s.domain_min.y))
      d.fail("max", "domain max must be greater than min in x and y; swap them or fix the numbers");
    d.finish();
  }
  s.body_force = top.get_vec2("body_force", Vec2{0.0, 0.0}, Bounds::any(), "m/s^2");
  {
    SceneReader t = top.child("time", true);
    s.time.end = t.get_double("end", std::nullopt, Bounds::positive(), "s");
    s.time.dt = t.get_double("dt", std::nullopt, Bounds::positive(), "s");
    s.time.dt_place = t.place("dt");
    if (s.time.dt > s.time.end)
      t.fail("dt", "the time step " + format_number(s.time.dt) + " s is longer than time.end " +
                       format_number(s.time.end) + " s; make dt smaller than end");
    t.finish();
  }
  {
    SceneReader o = top.child("output");
    s.output.every = o.get_double("every", 0.0, Bounds::non_negative(), "s");
    s.output.fields = o.get_string_list("fields", Strings{});
    o.finish();
  }
  {
    SceneReader mats = top.child("materials");
    Strings names;
    const YAML::Node mn = mats.node();
    for (auto it = mn.begin(); it != mn.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar().empty())
        throw SceneError(loc_of(it->first, file, mats.loc()), "materials",
                         "a material name must be a plain word, e.g. 'water:'");
      names.push_back(it->first.Scalar());
    }
    for (const auto& n : names) {
      SceneReader m = mats.child(n);
      s.materials.push_back(read_material(m, n));
    }
    mats.finish();
  }
  {
    const std::size_t n = top.sequence_size("regions");
    std::map<std::string, SourceLoc> seen;
    for (std::size_t k = 0; k < n; ++k) {
      SceneReader r = top.item("regions", k);
      RegionSpec g = read_region(r, k, s);
      check_unique(seen, g.name, r.loc("name"), r.key_path("name"), "region");
      seen[g.name] = g.loc;
      s.regions.push_back(std::move(g));
    }
  }
  {
    const std::size_t n = top.sequence_size("probes");
    std::map<std::string, SourceLoc> seen;
    for (std::size_t k = 0; k < n; ++k) {
      SceneReader r = top.item("probes", k);
      ProbeSpec p = read_probe(r, k, s);
      check_unique(seen, p.name, r.loc("name"), r.key_path("name"), "probe");
      seen[p.name] = p.loc;
      s.probes.push_back(std::move(p));
    }
  }
  {
    const std::size_t n = top.sequence_size("checks");
    std::map<std::string, SourceLoc> seen;
    for (std::size_t k = 0; k < n; ++k) {
      SceneReader r = top.item("checks", k);
      CheckSpec c = read_check(r, k, s);
      check_unique(seen, c.name, r.loc("name"), r.key_path("name"), "check");
      seen[c.name] = c.loc;
      s.checks.push_back(std::move(c));
    }
  }
  read_physics(top, s);
  top.finish();
  s.used = root;
  return s;
}

}  // namespace mpsfsi
