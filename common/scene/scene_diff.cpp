#include "common/scene/scene_diff.hpp"

#include <algorithm>
#include <set>
#include <string>

#include "common/scene/yaml_util.hpp"

namespace mpsfsi {

namespace {

std::string shown(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "(none)";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::string diff(const YAML::Node& a, const YAML::Node& b, const std::string& path, const std::string& ignore) {
  if (!ignore.empty() && path == ignore) return "";
  const std::string here = path.empty() ? std::string("(the scene)") : path;
  const bool am = a.IsDefined() && a.IsMap(), bm = b.IsDefined() && b.IsMap();
  const bool as = a.IsDefined() && a.IsSequence(), bs = b.IsDefined() && b.IsSequence();
  if (am && bm) {
    std::set<std::string> keys;
    for (const auto& kv : a) keys.insert(kv.first.as<std::string>());
    for (const auto& kv : b) keys.insert(kv.first.as<std::string>());
    for (const std::string& k : keys) {
      const std::string d = diff(a[k], b[k], path.empty() ? k : path + "." + k, ignore);
      if (!d.empty()) return d;
    }
    return "";
  }
  if (as && bs) {
    const std::size_t n = std::max(a.size(), b.size());
    for (std::size_t k = 0; k < n; ++k) {
      const YAML::Node x = k < a.size() ? a[k] : YAML::Node(), y = k < b.size() ? b[k] : YAML::Node();
      const std::string d = diff(x, y, path + "." + std::to_string(k), ignore);
      if (!d.empty()) return d;
    }
    return "";
  }
  const std::string sa = shown(a), sb = shown(b);
  if (sa == sb) return "";
  // The same number written two ways (1.0e-6 and 1e-06) is the same value.
  double x = 0.0, y = 0.0;
  if (a.IsDefined() && b.IsDefined() && a.IsScalar() && b.IsScalar() && parse_number(sa, x) == NumberParse::ok &&
      parse_number(sb, y) == NumberParse::ok && x == y)
    return "";
  return here + ": " + sa + " -> " + sb;
}

}  // namespace

std::string first_scene_difference(const YAML::Node& a, const YAML::Node& b, const std::string& ignore) {
  return diff(a, b, "", ignore);
}

}  // namespace mpsfsi
