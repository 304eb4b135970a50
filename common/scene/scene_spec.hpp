// SceneSpec: the typed, validated content of a scene file (docs/scene-format.md).
// Units are SI unless a scene states otherwise in its own documentation (the
// paper's solid cases use consistent non-SI units; the code never converts).
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/particle_store.hpp"
#include "common/scene/scene_error.hpp"
#include "common/vec.hpp"

namespace mpsfsi {

enum class MaterialType { fluid, elastic, viscoplastic };

struct MaterialSpec {
  std::string name;
  SourceLoc loc;
  MaterialType type = MaterialType::fluid;
  double density = 1000.0;    // rho, kg/m^3
  double viscosity = 1.0e-6;  // nu, kinematic viscosity, m^2/s (fluid)
  double young = 0.0;         // E, Pa (elastic, viscoplastic); > 0 for those
  double poisson = 0.0;       // nu, Poisson's ratio, in [0, 0.5) (Eq. 2-3)
  double yield_stress = std::numeric_limits<double>::infinity();  // sigma_Y, Pa
  double fluidity = 0.0;      // gamma of Eq. (25), 1/(Pa s)
  double hardening = 0.0;     // H of Eq. (25), Pa
};

enum class Shape { rectangle, disk, polygon, wall };
enum class WallSide { left, right, bottom, top };

// A region fills the lattice points (lattice.origin + (a, b) * spacing, a and b
// integers) that lie inside or on its shape.
struct RegionSpec {
  std::string name;
  SourceLoc loc;
  std::string key_path;     // "regions[2]", for messages
  Kind kind = Kind::fluid;  // for `wall` shapes: the wall layers; behind them are dummies
  std::string material;     // name in SceneSpec::materials; "" for wall/dummy
  int material_index = -1;  // index into SceneSpec::materials, -1 if none
  Shape shape = Shape::rectangle;
  Vec2 min{}, max{};              // rectangle; wall: the inner (fluid-side) box
  Vec2 center{};                  // disk
  double radius = 0.0;            // disk, m
  std::vector<Vec2> points;       // polygon vertices (counter-clockwise or not)
  std::vector<WallSide> sides;    // wall: sides of the box that get a wall
  int layers = 1;                 // wall: layers of kind `wall` (in the PPE)
  int dummy_layers = 2;           // wall: layers of kind `dummy` behind them
  Vec2 velocity{};                // initial velocity, m/s
};

enum class ProbeType { point, line, particle, body, gauge };

struct ProbeSpec {
  std::string name;
  SourceLoc loc;
  ProbeType type = ProbeType::point;
  std::string field;           // particle field to sample, e.g. "pressure", "velocity"
  Vec2 at{};                   // point
  double radius = 0.0;         // point, line: averaging radius, m (0 = 2.1 spacing)
  Vec2 from{}, to{};           // line
  int samples = 20;            // line: number of sample points
  std::int32_t particle = -1;  // particle: its id (creation index)
  std::string region;          // body: region name; sums (force) or averages the field
  double x = 0.0;              // gauge: m, where the free surface's height is measured
  double every = 0.0;          // s between samples; 0 = every step
};

// A check compares a measured value with a reference (written to summary.json).
struct CheckSpec {
  std::string name;
  SourceLoc loc;
  std::string probe;          // probe whose final value is measured
  int component = 0;          // for vector fields: 0 = x, 1 = y
  double reference = 0.0;
  double tolerance = 0.0;     // on the error
  bool relative = true;       // error = |m - r| / |r| if true, else |m - r|
};

struct OutputSpec {
  double every = 0.0;                // s of physical time between VTK frames; 0 = first and last only
  std::vector<std::string> fields;   // fields written to VTK; empty = all registered
};

struct TimeSpec {
  double end = 0.0;  // physical end time, s (> 0)
  double dt = 0.0;   // time step, s (> 0); physics may ask for smaller sub-steps
  ScenePlace dt_place;  // of `time.dt`, for a module's error about it (e.g. too many sub-steps)
};

// One entry of the `physics:` list: a module name and its own configuration,
// which the module reads with SceneReader (so its keys are validated too).
struct PhysicsSection {
  std::string name;       // "fluid", "solid", "coupling", ...
  std::string key_path;   // "physics[0].fluid"
  SourceLoc loc;
  YAML::Node config;      // the map under the name (reference semantics: defaults filled in)
};

struct SceneSpec {
  std::string file;         // path the scene was read from
  std::string name = "scene";
  std::string description;
  double spacing = 0.0;     // l0, m: initial particle distance (> 0)
  Vec2 lattice_origin{};    // m
  Vec2 domain_min{}, domain_max{};  // m; particles outside are an error
  Vec2 body_force{};        // m/s^2, e.g. gravity (0, -9.81)
  TimeSpec time;
  OutputSpec output;
  std::vector<MaterialSpec> materials;
  std::vector<RegionSpec> regions;
  std::vector<ProbeSpec> probes;
  std::vector<CheckSpec> checks;
  std::vector<PhysicsSection> physics;  // in the order the scene declares them
  YAML::Node used;  // the whole scene with every default filled in

  int material_index(const std::string& name) const;  // -1 if absent
  int region_index(const std::string& name) const;    // -1 if absent
};

// Reads, overrides and validates a scene. overrides are "key.path=value"
// strings (--set): list items by index or by name ("regions.column.max=[1,2]"),
// the value parsed as YAML. Throws SceneError.
SceneSpec load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from text (tests, fuzzing); `file` is used in messages.
SceneSpec parse_scene(const std::string& text, const std::string& file,
                      const std::vector<std::string>& overrides = {});

// Fills `store` with the scene's particles: registers and sets "position",
// "kind", "velocity" (Vec2), "region" (i32, index into scene.regions) and
// "material" (i32, index into scene.materials, -1 for none). Throws SceneError
// naming both regions if two regions put particles closer than spacing/2, and
// naming the region if a particle falls outside the domain.
void build_particles(const SceneSpec& scene, ParticleStore& store);

}  // namespace mpsfsi
