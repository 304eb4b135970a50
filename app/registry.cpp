#include "app/registry.hpp"

#if defined(MPSFSI_HAVE_FLUID) && __has_include("fluid/register_fluid.hpp")
#include "fluid/register_fluid.hpp"
#define MPSFSI_REGISTER_FLUID 1
#endif
#if defined(MPSFSI_HAVE_SOLID) && __has_include("solid/register_solid.hpp")
#include "solid/register_solid.hpp"
#define MPSFSI_REGISTER_SOLID 1
#endif
#if defined(MPSFSI_HAVE_COUPLING) && __has_include("coupling/register_coupling.hpp")
#include "coupling/register_coupling.hpp"
#define MPSFSI_REGISTER_COUPLING 1
#endif

namespace mpsfsi {

PhysicsRegistry make_registry() {
  PhysicsRegistry r;
#ifdef MPSFSI_REGISTER_FLUID
  register_fluid(r);
#endif
#ifdef MPSFSI_REGISTER_SOLID
  register_solid(r);
#endif
#ifdef MPSFSI_REGISTER_COUPLING
  register_coupling(r);
#else
  r.add_not_built("coupling",
                  "the fluid-structure coupling is not built yet: leave it out, and 'fluid' and 'solid' run "
                  "uncoupled (docs/scene-format.md, \"Physics\")");
#endif
  return r;
}

}  // namespace mpsfsi
