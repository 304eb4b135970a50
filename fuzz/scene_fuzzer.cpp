// libFuzzer target for the scene parser (issue 5, item 7).
//
// Every input is parsed as a scene file; the only acceptable failure is a
// SceneError (what the CLI turns into exit code 2). Any other exception, a
// crash, a sanitizer report, a leak or a hang is a bug. When the scene parses
// and is small enough (at most kMaxParticles lattice points in the domain), its
// particles are built too, so the build-time checks (overlaps, particles
// outside the domain) are fuzzed as well.
//
// Build and run: scripts/fuzz.sh [seconds] (clang, preset "fuzz"). With g++ the
// same file is linked with fuzz/replay_main.cpp into scene_fuzz_replay, which
// runs the committed corpus once (CTest fuzz_corpus_replay).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/particle_store.hpp"
#include "common/scene/scene_error.hpp"
#include "common/scene/scene_spec.hpp"

namespace {
constexpr double kMaxParticles = 2.0e4;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mpsfsi::SceneSpec scene = mpsfsi::parse_scene(text, "fuzz.yaml");
    const double w = scene.domain_max.x - scene.domain_min.x, h = scene.domain_max.y - scene.domain_min.y;
    const double points = (w / scene.spacing + 1.0) * (h / scene.spacing + 1.0);
    if (std::isfinite(points) && points >= 0.0 && points <= kMaxParticles) {
      mpsfsi::ParticleStore store;
      mpsfsi::build_particles(scene, store);
    }
  } catch (const mpsfsi::SceneError&) {
    // The expected outcome for a bad scene.
  }
  return 0;
}
