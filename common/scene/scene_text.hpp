// The steps of reading a scene before validation: text checks, YAML parsing,
// --set overrides. Internal to common/scene (tests use them directly).
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "common/scene/scene_spec.hpp"

namespace mpsfsi {

// Rejects text that is not a YAML scene: NUL bytes or invalid UTF-8 (with the
// line of the first bad byte). Throws SceneError.
void check_scene_text(const std::string& text, const std::string& file);

// Parses YAML (syntax errors become SceneError with file:line), rejects an
// empty document, a top level that is not a map and keys repeated in a map.
YAML::Node parse_scene_yaml(const std::string& text, const std::string& file);

// Applies one --set override "key.path=value" to `root` (a map). List items
// are addressed by index ("regions.0.max") or by their `name` key
// ("regions.column.max"); physics items by module name ("physics.fluid.x").
// Missing map keys are created, so a misspelt key is caught by validation.
void apply_override(YAML::Node root, const std::string& override_text, const std::string& file);

// Validates a parsed (and overridden) tree into a SceneSpec; fills defaults
// into `root`, which becomes SceneSpec::used.
SceneSpec validate_scene(YAML::Node root, const std::string& file);

}  // namespace mpsfsi
