// SceneReader: typed, validated reading of one YAML mapping of a scene.
//
// Every get_*() names its key, default and bounds; a missing key with a default
// is filled into the node, so the node afterwards is the scene "as used" (this
// is what scene.used.yaml writes). finish() rejects keys nobody read. Every
// failure is a SceneError "file:line: key.path: what is wrong; expected ...".
// Physics modules read their own scene sections with this class:
//
//   SceneReader r(section.config, scene.file, section.key_path, section.loc);
//   const double re = r.get_double("re", 3.0, Bounds{1.0, 10.0, true, false}, "spacings");
//   SceneReader sub = r.child("solver");   // a nested map; its own finish()
//   r.finish();                            // unknown keys -> SceneError with a suggestion
//
// Messages point at the key's line; for a value that came from a default or a
// --set override (no position in the file) at the enclosing map's line, and
// for a missing required key at the first line of the map that lacks it.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/scene/scene_error.hpp"
#include "common/vec.hpp"

namespace mpsfsi {

// Allowed interval of a number. Non-finite values are always rejected.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  static Bounds any() { return {}; }
  static Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bounds non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Bounds closed(double a, double b) { return {a, b, false, false}; }
  static Bounds half_open(double a, double b) { return {a, b, false, true}; }  // [a, b)
  bool contains(double v) const;
  std::string describe() const;  // e.g. "a number in (0, inf)"
};

class SceneReader {
 public:
  // node: a YAML map (or null, read as empty); file: for messages; path: the
  // key path of this map ("" at top level, "regions[2]", "physics[0].fluid").
  // fallback: where to point messages when the node has no position in the
  // file (a default or a --set value); optional.
  SceneReader(YAML::Node node, std::string file, std::string path, SourceLoc fallback = {});

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  YAML::Node node() const { return node_; }
  bool has(const std::string& key) const;

  // unit: documented unit for messages, e.g. "m", "Pa", "1" for none.
  double get_double(const std::string& key, std::optional<double> def, Bounds b = {},
                    const std::string& unit = "");
  int get_int(const std::string& key, std::optional<int> def, int lo = std::numeric_limits<int>::min(),
              int hi = std::numeric_limits<int>::max());
  bool get_bool(const std::string& key, std::optional<bool> def);
  // allowed: if not empty, the value must be one of these.
  std::string get_string(const std::string& key, std::optional<std::string> def,
                         const std::vector<std::string>& allowed = {});
  // A required file name, relative to the scene file's folder or absolute; it must name an
  // existing file. The node gets the absolute path, so that scene.used.yaml (and a restart,
  // which reads it from the output folder) finds the same file. what: the expected content
  // for the message, e.g. "a CSV 'T,Z'".
  std::string get_file(const std::string& key, const std::string& what);
  Vec2 get_vec2(const std::string& key, std::optional<Vec2> def, Bounds b = {},
                const std::string& unit = "");
  std::vector<Vec2> get_vec2_list(const std::string& key, std::size_t min_count);
  std::vector<double> get_double_list(const std::string& key, std::optional<std::vector<double>> def,
                                      Bounds b = {});
  // A list of strings; allowed as in get_string (extension, backward compatible).
  std::vector<std::string> get_string_list(const std::string& key,
                                           std::optional<std::vector<std::string>> def,
                                           const std::vector<std::string>& allowed = {});

  // A nested map (created empty if absent and optional).
  SceneReader child(const std::string& key, bool required = false);
  // A nested sequence: number of items (0 if absent and optional).
  std::size_t sequence_size(const std::string& key, bool required = false);
  // Item k of a sequence of maps.
  SceneReader item(const std::string& key, std::size_t k);

  // A key that applies only in one mode of its section (a source's gamma, a scheme's
  // damping): whether to read it. Used: true. Absent and unused: false (no default is
  // written to scene.used.yaml). Given and unused: true (it is still validated), and a
  // warning naming the key, its line and the mode it needs goes to `warnings`: it was
  // ignored without a word, and an error would stop a --set of the mode alone in a
  // scene that gives the key.
  bool applies(const std::string& key, bool used, const std::string& mode, std::vector<std::string>& warnings) const;

  // Marks a key as read without reading it (for keys handled elsewhere).
  void consume(const std::string& key);
  // Throws for the first key that was never read, listing the known keys.
  void finish() const;

  SourceLoc loc() const;                          // of this map
  SourceLoc loc(const std::string& key) const;    // of a key's value (or the map)
  std::string key_path(const std::string& key) const;
  ScenePlace place(const std::string& key) const { return {loc(key), key_path(key)}; }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  YAML::Node value(const std::string& key) const;
  void mark(const std::string& key);
  [[noreturn]] void missing(const std::string& key, const std::string& expected) const;
  double to_double(const YAML::Node& v, const std::string& key, const std::string& elem_path,
                   const Bounds& b, const std::string& unit) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::vector<std::string> read_;
  SourceLoc fallback_;
};

}  // namespace mpsfsi
