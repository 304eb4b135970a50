#include "common/scene/scene_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "common/scene/suggest.hpp"
#include "common/scene/yaml_util.hpp"

namespace mpsfsi {

namespace {

std::string bound_text(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_number(v);
}

std::string with_unit(const std::string& unit) {
  return unit.empty() || unit == "1" ? std::string() : " " + unit;
}

}  // namespace

bool Bounds::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Bounds::describe() const {
  if (std::isinf(lo) && std::isinf(hi)) return "a finite number";
  return std::string("a number in ") + (lo_open || std::isinf(lo) ? "(" : "[") + bound_text(lo) +
         ", " + bound_text(hi) + (hi_open || std::isinf(hi) ? ")" : "]");
}

SceneReader::SceneReader(YAML::Node node, std::string file, std::string path, SourceLoc fallback)
    : node_(node.IsDefined() ? node : YAML::Node(YAML::NodeType::Map)),
      file_(std::move(file)),
      path_(std::move(path)),
      fallback_(std::move(fallback)) {
  fallback_.file = file_;
  if (node_.IsNull()) {
    fallback_ = loc_of(node_, file_, fallback_);
    // In place: the tree now holds an empty map here (the scene "as used").
    node_ = YAML::Node(YAML::NodeType::Map);
    node_.SetStyle(YAML::EmitterStyle::Flow);  // written as {} or {key: value}
    return;
  }
  if (!node_.IsMap()) {
    throw SceneError(loc_of(node_, file_, fallback_), path_,
                     "expected a map of 'key: value' lines, got " + node_kind(node_));
  }
}

bool SceneReader::has(const std::string& key) const {
  const YAML::Node& c = node_;
  return c[key].IsDefined();
}

YAML::Node SceneReader::value(const std::string& key) const {
  const YAML::Node& c = node_;
  return c[key];
}

void SceneReader::mark(const std::string& key) {
  if (std::find(read_.begin(), read_.end(), key) == read_.end()) read_.push_back(key);
}

SourceLoc SceneReader::loc() const { return loc_of(node_, file_, fallback_); }

SourceLoc SceneReader::loc(const std::string& key) const {
  // The key's own line ("spacing:" even when its value is empty or a block on
  // the next lines); the value's if the key has no position; else the map's.
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar() || it->first.Scalar() != key) continue;
    const YAML::Mark m = it->first.Mark();
    if (!m.is_null() && m.line >= 0) return {file_, m.line + 1, m.column + 1};
    return loc_of(it->second, file_, loc());
  }
  return loc();
}

std::string SceneReader::key_path(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

void SceneReader::fail(const std::string& key, const std::string& what) const {
  throw SceneError(loc(key), key_path(key), what);
}

void SceneReader::missing(const std::string& key, const std::string& expected) const {
  throw SceneError(loc(), key_path(key), "required key '" + key + "' is missing; expected " +
                                             expected);
}

double SceneReader::to_double(const YAML::Node& v, const std::string& key,
                              const std::string& elem_path, const Bounds& b,
                              const std::string& unit) const {
  const std::string expected = b.describe() + with_unit(unit);
  const SourceLoc l = elem_path == key_path(key) ? loc(key) : loc_of(v, file_, loc(key));
  if (!v.IsScalar())
    throw SceneError(l, elem_path, "expected " + expected + ", got " + node_kind(v));
  double x = 0.0;
  switch (parse_number(v.Scalar(), x)) {
    case NumberParse::ok: break;
    case NumberParse::not_a_number:
      throw SceneError(l, elem_path, "'" + v.Scalar() + "' is not a number; expected " + expected);
    case NumberParse::not_finite:
      throw SceneError(l, elem_path, "'" + v.Scalar() + "' is not a finite number; expected " +
                                         expected);
    case NumberParse::overflow:
      throw SceneError(l, elem_path, "'" + v.Scalar() +
                                         "' is too large for a double (overflow); expected " +
                                         expected);
  }
  if (!b.contains(x))
    throw SceneError(l, elem_path, format_number(x) + with_unit(unit) + " is out of range; expected " +
                                       expected);
  return x;
}

double SceneReader::get_double(const std::string& key, std::optional<double> def, Bounds b,
                               const std::string& unit) {
  mark(key);
  const YAML::Node v = value(key);
  if (!v.IsDefined()) {
    if (!def) missing(key, b.describe() + with_unit(unit));
    node_[key] = number_node(*def);
    return *def;
  }
  return to_double(v, key, key_path(key), b, unit);
}

int SceneReader::get_int(const std::string& key, std::optional<int> def, int lo, int hi) {
  mark(key);
  const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const YAML::Node v = value(key);
  if (!v.IsDefined()) {
    if (!def) missing(key, expected);
    node_[key] = std::to_string(*def);
    return *def;
  }
  if (!v.IsScalar()) fail(key, "expected " + expected + ", got " + node_kind(v));
  const std::string& s = v.Scalar();
  errno = 0;
  char* end = nullptr;
  const long long x = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end == s.c_str() || *end != '\0')
    fail(key, "'" + s + "' is not an integer; expected " + expected);
  if (errno == ERANGE || x < lo || x > hi) fail(key, s + " is out of range; expected " + expected);
  return static_cast<int>(x);
}

bool SceneReader::get_bool(const std::string& key, std::optional<bool> def) {
  mark(key);
  const YAML::Node v = value(key);
  if (!v.IsDefined()) {
    if (!def) missing(key, "true or false");
    node_[key] = *def ? "true" : "false";
    return *def;
  }
  if (v.IsScalar()) {
    // YAML 1.1's words, each as lower, Capitalised or UPPER case (yaml-cpp's own set;
    // "on" was taken and "On" refused).
    const std::string& s = v.Scalar();
    for (const char* w : {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"})
      if (s == w) return true;
    for (const char* w : {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"})
      if (s == w) return false;
  }
  fail(key, "expected true or false, got " + node_kind(v));
}

std::string SceneReader::get_string(const std::string& key, std::optional<std::string> def,
                                    const std::vector<std::string>& allowed) {
  mark(key);
  const std::string expected =
      allowed.empty() ? std::string("a text value") : "one of: " + join_names(allowed);
  const YAML::Node v = value(key);
  if (!v.IsDefined()) {
    if (!def) missing(key, expected);
    node_[key] = *def;
    return *def;
  }
  if (!v.IsScalar()) fail(key, "expected " + expected + ", got " + node_kind(v));
  const std::string& s = v.Scalar();  // v outlives s
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end())
    fail(key, "'" + s + "' is not allowed" + did_you_mean(s, allowed) + "; expected " + expected);
  return s;
}

std::string SceneReader::get_file(const std::string& key, const std::string& what) {
  std::filesystem::path f = get_string(key, std::nullopt);
  if (f.empty()) fail(key, "expected a file name: " + what);
  if (f.is_relative()) f = std::filesystem::path(file_).parent_path() / f;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(f, ec))
    fail(key, "file '" + f.string() + "' does not exist or is not a file; give " + what +
                  " (a path relative to the scene's folder, or an absolute one)");
  f = std::filesystem::absolute(f, ec).lexically_normal();
  node_[key] = f.string();
  return f.string();
}

Vec2 SceneReader::get_vec2(const std::string& key, std::optional<Vec2> def, Bounds b,
                           const std::string& unit) {
  mark(key);
  const YAML::Node v = value(key);
  if (!v.IsDefined()) {
    if (!def) missing(key, "[x, y]: two numbers" + with_unit(unit));
    node_[key] = vec2_node(*def);
    return *def;
  }
  if (!v.IsSequence() || v.size() != 2)
    fail(key, "expected [x, y]: two numbers" + with_unit(unit) + ", got " +
                  (v.IsSequence() ? "a list of " + std::to_string(v.size()) : node_kind(v)));
  const std::string p = key_path(key);
  return {to_double(v[0], key, p + "[0]", b, unit), to_double(v[1], key, p + "[1]", b, unit)};
}

std::vector<Vec2> SceneReader::get_vec2_list(const std::string& key, std::size_t min_count) {
  mark(key);
  const std::string expected =
      "a list of at least " + std::to_string(min_count) + " points [x, y]";
  const YAML::Node v = value(key);
  if (!v.IsDefined()) missing(key, expected);
  if (!v.IsSequence()) fail(key, "expected " + expected + ", got " + node_kind(v));
  if (v.size() < min_count)
    fail(key, "has " + std::to_string(v.size()) + " points; expected " + expected);
  std::vector<Vec2> out;
  const std::string p = key_path(key);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const YAML::Node e = v[i];
    const std::string ep = p + "[" + std::to_string(i) + "]";
    if (!e.IsSequence() || e.size() != 2)
      throw SceneError(loc_of(e, file_, loc(key)), ep, "expected a point [x, y], got " + node_kind(e));
    out.push_back({to_double(e[0], key, ep + "[0]", Bounds::any(), ""),
                   to_double(e[1], key, ep + "[1]", Bounds::any(), "")});
  }
  return out;
}

std::vector<double> SceneReader::get_double_list(const std::string& key,
                                                 std::optional<std::vector<double>> def,
                                                 Bounds b) {
  mark(key);
  const YAML::Node v = value(key);
  if (!v.IsDefined()) {
    if (!def) missing(key, "a list of numbers");
    YAML::Node n(YAML::NodeType::Sequence);
    for (double x : *def) n.push_back(number_node(x));
    n.SetStyle(YAML::EmitterStyle::Flow);
    node_[key] = n;
    return *def;
  }
  if (!v.IsSequence()) fail(key, "expected a list of numbers, got " + node_kind(v));
  std::vector<double> out;
  const std::string p = key_path(key);
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(to_double(v[i], key, p + "[" + std::to_string(i) + "]", b, ""));
  return out;
}

std::vector<std::string> SceneReader::get_string_list(const std::string& key,
                                                      std::optional<std::vector<std::string>> def,
                                                      const std::vector<std::string>& allowed) {
  mark(key);
  const YAML::Node v = value(key);
  const std::string expected =
      allowed.empty() ? std::string("a list of names") : "a list of: " + join_names(allowed);
  if (!v.IsDefined()) {
    if (!def) missing(key, expected);
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& s : *def) n.push_back(s);
    n.SetStyle(YAML::EmitterStyle::Flow);
    node_[key] = n;
    return *def;
  }
  if (!v.IsSequence()) fail(key, "expected " + expected + ", got " + node_kind(v));
  std::vector<std::string> out;
  const std::string p = key_path(key);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const YAML::Node e = v[i];
    const std::string ep = p + "[" + std::to_string(i) + "]";
    const SourceLoc l = loc_of(e, file_, loc(key));
    if (!e.IsScalar()) throw SceneError(l, ep, "expected a name, got " + node_kind(e));
    const std::string& s = e.Scalar();  // e outlives s
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end())
      throw SceneError(l, ep, "'" + s + "' is not allowed" + did_you_mean(s, allowed) +
                                  "; expected one of: " + join_names(allowed));
    out.push_back(s);
  }
  return out;
}

SceneReader SceneReader::child(const std::string& key, bool required) {
  mark(key);
  const YAML::Node v = value(key);
  if (!v.IsDefined()) {
    if (required) missing(key, "a map of keys");
    YAML::Node m(YAML::NodeType::Map);
    m.SetStyle(YAML::EmitterStyle::Flow);
    node_[key] = m;
    return SceneReader(node_[key], file_, key_path(key), loc());
  }
  if (v.IsNull()) return SceneReader(node_[key], file_, key_path(key), loc(key));
  if (!v.IsMap()) fail(key, "expected a map of 'key: value' lines, got " + node_kind(v));
  return SceneReader(node_[key], file_, key_path(key), loc(key));
}

std::size_t SceneReader::sequence_size(const std::string& key, bool required) {
  mark(key);
  const YAML::Node v = value(key);
  if (!v.IsDefined() || v.IsNull()) {
    if (required) missing(key, "a list ('- ...' lines)");
    YAML::Node l(YAML::NodeType::Sequence);
    l.SetStyle(YAML::EmitterStyle::Flow);
    node_[key] = l;
    return 0;
  }
  if (!v.IsSequence()) fail(key, "expected a list ('- ...' lines), got " + node_kind(v));
  return v.size();
}

SceneReader SceneReader::item(const std::string& key, std::size_t k) {
  mark(key);
  const YAML::Node v = value(key);
  if (!v.IsSequence() || k >= v.size())
    fail(key, "has no item " + std::to_string(k));
  const std::string p = key_path(key) + "[" + std::to_string(k) + "]";
  YAML::Node e = node_[key][k];
  return SceneReader(e, file_, p, loc(key));
}

void SceneReader::consume(const std::string& key) { mark(key); }

bool SceneReader::applies(const std::string& key, bool used, const std::string& mode,
                          std::vector<std::string>& warnings) const {
  if (used) return true;
  if (!has(key)) return false;
  const SourceLoc l = loc(key);
  warnings.push_back(key_path(key) + " (" + l.file + (l.line > 0 ? ":" + std::to_string(l.line) : std::string()) +
                     ") is not used: it applies only with " + mode + "; remove it, or set " + mode);
  return true;
}

void SceneReader::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    if (std::find(read_.begin(), read_.end(), k) != read_.end()) continue;
    const SourceLoc l = loc_of(it->first, file_, loc());
    throw SceneError(l, key_path(k),
                     "unknown key '" + k + "'" + did_you_mean(k, read_) +
                         "; known keys here: " + join_names(read_));
  }
}

}  // namespace mpsfsi
