// RunSummary and summary.json: what ran and how the scene's checks came out.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/check.hpp"

namespace mpsfsi {

struct RunSummary {
  std::string scene;     // scene name
  std::string version;   // mpsfsi version (MPSFSI_VERSION)
  std::string status;    // "finished", "failed", "interrupted", ...
  std::string message;   // why it failed, or empty
  std::vector<std::string> warnings;  // scene_warnings(): what runs, but maybe not as meant
  std::vector<std::string> events;    // Physics::events(): what happened that changes how the results read
  std::array<std::size_t, 4> counts{};  // particles by Kind: fluid, wall, dummy, solid
  std::int64_t steps = 0;
  double physical_time = 0.0;  // s reached
  double wall_time = 0.0;      // s
  int threads = 1;
  std::vector<std::pair<std::string, double>> phases;  // wall time per phase, s (PhaseTimers::entries())
  std::vector<Check> checks;
  // Free entries, key -> a JSON value written verbatim (e.g. "3", "\"cg\"",
  // "[1,2]"); an empty value is written as null.
  std::vector<std::pair<std::string, std::string>> extra;
};

// The summary as JSON text:
//   {"scene", "version", "status", "message", "warnings": [TEXT, ...], "events": [TEXT, ...],
//    "particles": {"fluid", "wall", "dummy", "solid", "total"},
//    "steps", "physical_time", "wall_time", "threads",
//    "phases": {NAME: seconds, ...},
//    "checks": [{"name", "measured", "reference", "error", "tolerance",
//                "relative", "pass", "note"}, ...],
//    "all_checks_pass": true iff every check passes (true when there are none),
//    EXTRA keys...}
// Strings are JSON-escaped; non-finite numbers are written as null.
std::string summary_json(const RunSummary& summary);

// Writes summary_json() to `file` atomically. Throws IoError.
void write_summary_json(const std::filesystem::path& file, const RunSummary& summary);

// JSON helpers (also for callers building `extra` values).
std::string json_string(const std::string& s);  // quoted and escaped
std::string json_number(double v);              // shortest round trip; null if not finite

}  // namespace mpsfsi
