// What a valid scene asks for that runs, but not as its author may expect.
// `mpsfsi check` and `mpsfsi run` print these, and run_scene lists them in
// summary.json ("warnings"). They are not errors: the scene is run as it is.
#pragma once

#include <string>
#include <vector>

#include "common/scene/scene_spec.hpp"

namespace mpsfsi {

// One sentence per finding, each naming the scene keys involved and what to do:
//  - fluid and solid physics without a coupling module: they run uncoupled
//    (the fluid sees the solid's particles as walls where they are; the solid
//    gets no load from the fluid);
//  - solid regions with no solid physics: their particles never move (with a
//    fluid, they are fixed walls for it).
std::vector<std::string> scene_warnings(const SceneSpec& scene);

}  // namespace mpsfsi
