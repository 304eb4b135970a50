#include "common/scene/yaml_util.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace mpsfsi {

SourceLoc loc_of(const YAML::Node& node, const std::string& file, const SourceLoc& fallback) {
  if (node.IsDefined()) {
    const YAML::Mark m = node.Mark();
    if (!m.is_null() && m.line >= 0) return {file, m.line + 1, m.column + 1};
  }
  SourceLoc l = fallback;
  l.file = file;
  return l;
}

NumberParse parse_number(const std::string& text, double& out) {
  static const char* const kNan[] = {".nan", ".NaN", ".NAN"};
  static const char* const kInf[] = {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF",
                                     "-.inf", "-.Inf", "-.INF"};
  for (const char* s : kNan)
    if (text == s) return NumberParse::not_finite;
  for (const char* s : kInf)
    if (text == s) return NumberParse::not_finite;
  if (text.empty()) return NumberParse::not_a_number;
  // Only decimal notation: digits, sign, point, exponent (strtod would also
  // take "nan", "inf" and hexadecimal).
  for (char c : text) {
    const bool ok = (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' ||
                    c == 'E';
    if (!ok) return NumberParse::not_a_number;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') return NumberParse::not_a_number;
  if (errno == ERANGE && std::abs(v) > 1.0) return NumberParse::overflow;
  if (!std::isfinite(v)) return NumberParse::not_finite;
  out = v;
  return NumberParse::ok;
}

std::string format_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

YAML::Node number_node(double v) { return YAML::Node(format_number(v)); }

YAML::Node vec2_node(const Vec2& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.push_back(number_node(v.x));
  n.push_back(number_node(v.y));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

std::string node_kind(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";
  switch (n.Type()) {
    case YAML::NodeType::Null: return "no value";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "nothing";
  }
}

}  // namespace mpsfsi
