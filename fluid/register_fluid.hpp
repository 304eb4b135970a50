// The fluid module's entry point for the application: adds the factory
// "fluid" (reads the scene's fluid section, docs/fluid.md) to a registry.
#pragma once

#include "common/physics.hpp"
#include "fluid/fluid_config.hpp"

namespace mpsfsi {

void register_fluid(PhysicsRegistry& r);

// Reads and validates a fluid section (SceneReader; unknown keys rejected,
// defaults filled in). Throws SceneError with file:line: key.path.
FluidConfig read_fluid_config(const PhysicsSection& section, const SceneSpec& scene);

}  // namespace mpsfsi
