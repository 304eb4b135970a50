#include "common/io/used_scene.hpp"

#include "common/io/atomic_file.hpp"

namespace mpsfsi {

std::string used_scene_text(const SceneSpec& scene) {
  YAML::Emitter out;
  if (scene.used.IsDefined() && !scene.used.IsNull())
    out << scene.used;
  else
    out << YAML::BeginMap << YAML::EndMap;
  std::string text = "# The scene as this run used it, with defaults filled in and every --set\n";
  text += "# override applied. Source: " + (scene.file.empty() ? std::string("(none)") : scene.file) + "\n";
  text += "# Running this file again reproduces the run.\n";
  text += out.c_str();
  text += "\n";
  return text;
}

void write_used_scene(const std::filesystem::path& file, const SceneSpec& scene) {
  write_file_atomic(file, used_scene_text(scene));
}

}  // namespace mpsfsi
