// SceneError: a mistake in a scene the user can fix. Its message is complete:
// "file:line: key.path: what is wrong; what is expected". The CLI prints it and
// exits with code 2.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace mpsfsi {

struct SourceLoc {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
};

class SceneError : public std::runtime_error {
 public:
  // key_path like "regions[1].material" (empty for the whole file).
  SceneError(const SourceLoc& loc, const std::string& key_path, const std::string& what)
      : std::runtime_error(format(loc, key_path, what)) {}

  static std::string format(const SourceLoc& loc, const std::string& key_path,
                            const std::string& what) {
    // Built with append() only: GCC 12 warns falsely (-Wrestrict) on
    // operator+ chains of temporaries here.
    std::string s;
    s.append(loc.file.empty() ? std::string_view("<scene>") : std::string_view(loc.file));
    if (loc.line > 0) s.append(":").append(std::to_string(loc.line));
    s.append(": ");
    if (!key_path.empty()) s.append(key_path).append(": ");
    s.append(what);
    return s;
  }
};

// Where a scene key was given, kept for a mistake found later (at setup, once the
// particles exist): SceneReader::place(key) records it, fail() reports at it.
struct ScenePlace {
  SourceLoc loc;
  std::string key;  // the key path, e.g. "physics[0].fluid.checks.wave.depth"
  [[noreturn]] void fail(const std::string& what) const { throw SceneError(loc, key, what); }
};

}  // namespace mpsfsi
