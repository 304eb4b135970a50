// validate_probe_fields (declared in probes.hpp): the probes' fields and the checks'
// components against the fields a run's physics registered.
#include <algorithm>
#include <string>

#include "common/io/probes.hpp"
#include "common/scene/scene_error.hpp"

namespace mpsfsi {

void validate_probe_fields(const SceneSpec& scene, const ParticleStore& store) {
  for (std::size_t i = 0; i < scene.probes.size(); ++i) {
    const ProbeSpec& s = scene.probes[i];
    if (s.type == ProbeType::gauge) continue;  // reads kinds and positions only
    for (const std::string& f : {s.field, std::string(s.type == ProbeType::body ? "region" : "")}) {
      if (f.empty() || store.has_field(f)) continue;
      std::string list;
      for (const FieldInfo& fi : store.fields()) list += (list.empty() ? "" : ", ") + fi.name;
      throw SceneError(s.loc, "probes[" + std::to_string(i) + "].field",
                        "no particle field '" + f + "' in this run (the physics that registers it is not in the "
                        "scene, or the name is misspelt); the fields are: " + list);
    }
  }
  // A check of component 1 (y) needs a probe of a vector field.
  for (std::size_t k = 0; k < scene.checks.size(); ++k) {
    const CheckSpec& c = scene.checks[k];
    if (c.component == 0) continue;
    for (const ProbeSpec& s : scene.probes) {
      if (s.name != c.probe) continue;
      int components = 1;  // a gauge: the elevation
      if (s.type != ProbeType::gauge)
        for (const FieldInfo& fi : store.fields())
          if (fi.name == s.field) components = std::min(field_components(fi.type), 2);
      if (c.component >= components)
        throw SceneError(c.loc, "checks[" + std::to_string(k) + "].component",
                          "component " + std::to_string(c.component) + " (y) does not exist: probe '" + s.name +
                              "' samples " + (s.type == ProbeType::gauge ? "an elevation" : "the field '" + s.field + "'") +
                              ", which has one component; use component: 0 or a probe of a vector field");
    }
  }
}

}  // namespace mpsfsi
