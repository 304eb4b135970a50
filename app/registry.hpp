// The physics modules this build knows, registered by name.
#pragma once

#include "common/physics.hpp"

namespace mpsfsi {

// A registry with every module compiled into this build ("fluid", "solid", ...).
PhysicsRegistry make_registry();

}  // namespace mpsfsi
