// scene.used.yaml: the scene as the run understood it.
#pragma once

#include <filesystem>
#include <string>

#include "common/scene/scene_spec.hpp"

namespace mpsfsi {

// The YAML text of scene.used (every default filled in) under a header
// comment that says so and names the source file.
std::string used_scene_text(const SceneSpec& scene);

// Writes used_scene_text() to `file` atomically. Throws IoError.
void write_used_scene(const std::filesystem::path& file, const SceneSpec& scene);

}  // namespace mpsfsi
