// The first place where two scenes (their `used` YAML trees) differ: for a restart,
// which must continue the run it was started as.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace mpsfsi {

// "" when `a` and `b` are the same tree (maps compared key by key, in any order;
// sequences item by item; scalars as text). Otherwise the dotted key path of the
// first difference and both values, e.g. "materials.water.viscosity: 1e-06 -> 0.001"
// (a missing side reads "(none)"). The key `ignore` (a dotted path, e.g. "time.end")
// is left out of the comparison.
std::string first_scene_difference(const YAML::Node& a, const YAML::Node& b, const std::string& ignore);

}  // namespace mpsfsi
