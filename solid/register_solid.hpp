// Registers the "solid" physics (the spring-model solid of §2-§5; docs/solid.md).
#pragma once

#include "common/physics.hpp"

namespace mpsfsi {

void register_solid(PhysicsRegistry& r);

}  // namespace mpsfsi
