// load_scene / parse_scene: file checks, YAML syntax, --set overrides, then
// validation (scene_validate.cpp).
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/scene/scene_spec.hpp"
#include "common/scene/scene_text.hpp"
#include "common/scene/suggest.hpp"
#include "common/scene/yaml_util.hpp"

namespace mpsfsi {

namespace {

int line_at(const std::string& text, std::size_t pos) {
  int line = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i)
    if (text[i] == '\n') ++line;
  return line;
}

// Index of the first byte that is not part of valid UTF-8, or npos.
std::size_t first_invalid_utf8(const std::string& s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = 0;
    unsigned min_cp = 0;
    unsigned cp = 0;
    if (c < 0x80) { ++i; continue; }
    if ((c & 0xE0) == 0xC0) { len = 2; cp = c & 0x1F; min_cp = 0x80; }
    else if ((c & 0xF0) == 0xE0) { len = 3; cp = c & 0x0F; min_cp = 0x800; }
    else if ((c & 0xF8) == 0xF0) { len = 4; cp = c & 0x07; min_cp = 0x10000; }
    else return i;
    if (i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (d & 0x3F);
    }
    if (cp < min_cp || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += len;
  }
  return std::string::npos;
}

// Rejects keys repeated in one map and aliases that make the tree cyclic
// (`a: &x [*x]`: yaml-cpp builds a node that contains itself).
void check_tree(const YAML::Node& n, const std::string& file, const std::string& path,
                std::vector<YAML::Node>& parents) {
  if (!n.IsMap() && !n.IsSequence()) return;
  for (const YAML::Node& p : parents)
    if (p.is(n))
      throw SceneError(loc_of(n, file, {}), path,
                       "a YAML alias (*name) refers to a node that contains it, so the scene "
                       "would be infinitely deep; replace the alias by a copy of the values");
  parents.push_back(n);
  if (n.IsMap()) {
    std::vector<std::pair<std::string, int>> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string();
      const SourceLoc l = loc_of(it->first, file, {});
      for (const auto& [name, line] : seen)
        if (name == k && !k.empty())
          throw SceneError(l, path.empty() ? k : path + "." + k,
                           "key '" + k + "' appears twice in this map (first at line " +
                               std::to_string(line) + "); keep only one");
      seen.emplace_back(k, l.line);
      check_tree(it->second, file, path.empty() ? k : path + "." + k, parents);
    }
  } else {
    for (std::size_t i = 0; i < n.size(); ++i)
      check_tree(n[i], file, path + "[" + std::to_string(i) + "]", parents);
  }
  parents.pop_back();
}

// A copy of a node without positions (so messages about a --set value point
// at the enclosing map of the file, not at "line 1" of the override text).
// depth: nesting so far; a value that refers to itself through an alias is
// cut off (returns false) instead of recursing forever.
bool without_marks(const YAML::Node& n, YAML::Node& out, int depth = 0);

YAML::Node without_marks_or_throw(const YAML::Node& n, const SourceLoc& loc, const std::string& who) {
  YAML::Node out;
  if (!without_marks(n, out))
    throw SceneError(loc, who, "the value is nested more than 64 levels deep or refers to itself "
                               "through an alias; give plain values");
  return out;
}

bool without_marks(const YAML::Node& n, YAML::Node& out, int depth) {
  if (depth > 64) return false;
  switch (n.Type()) {
    case YAML::NodeType::Scalar: out = YAML::Node(n.Scalar()); return true;
    case YAML::NodeType::Sequence: {
      YAML::Node s(YAML::NodeType::Sequence);
      for (std::size_t i = 0; i < n.size(); ++i) {
        YAML::Node e;
        if (!without_marks(n[i], e, depth + 1)) return false;
        s.push_back(e);
      }
      s.SetStyle(YAML::EmitterStyle::Flow);
      out = s;
      return true;
    }
    case YAML::NodeType::Map: {
      YAML::Node m(YAML::NodeType::Map);
      for (auto it = n.begin(); it != n.end(); ++it) {
        YAML::Node v;
        if (!without_marks(it->second, v, depth + 1)) return false;
        m[it->first.Scalar()] = v;
      }
      out = m;
      return true;
    }
    default: out = YAML::Node(); return true;
  }
}

bool all_digits(const std::string& s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

void check_scene_text(const std::string& text, const std::string& file) {
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos)
    throw SceneError({file, line_at(text, nul), 0}, "",
                     "the file contains a NUL byte (at byte " + std::to_string(nul) +
                         "): it is a binary file, not a YAML scene; pass a .yaml text file");
  const std::size_t bad = first_invalid_utf8(text);
  if (bad != std::string::npos)
    throw SceneError({file, line_at(text, bad), 0}, "",
                     "invalid UTF-8 at byte " + std::to_string(bad) +
                         ": the file is not a text file in UTF-8; save the scene as UTF-8 YAML");
}

YAML::Node parse_scene_yaml(const std::string& text, const std::string& file) {
  check_scene_text(text, file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.is_null() ? 0 : e.mark.line + 1;
    const int col = e.mark.is_null() ? 0 : e.mark.column + 1;
    throw SceneError({file, line, col}, "",
                     "YAML syntax error: " + e.msg + "; check indentation, ':' after keys and "
                     "matching brackets/quotes near this line");
  }
  if (!root.IsDefined() || root.IsNull())
    throw SceneError({file, 1, 0}, "",
                     "the scene is empty; expected a YAML map with at least 'spacing', 'domain' "
                     "and 'time' (see docs/scene-format.md)");
  if (!root.IsMap())
    throw SceneError(loc_of(root, file, {file, 1, 0}), "",
                     "the top level of a scene must be a map of 'key: value' lines, got " +
                         node_kind(root));
  std::vector<YAML::Node> parents;
  check_tree(root, file, "", parents);
  return root;
}

void apply_override(YAML::Node root, const std::string& text, const std::string& file) {
  const SourceLoc none{file, 0, 0};
  const std::string who = "--set '" + text + "'";
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(none, who, "expected key.path=value, e.g. --set time.end=0.5 or "
                                "--set regions.column.max=[0.2,0.4]");
  const std::string path = text.substr(0, eq);
  const std::string value_text = text.substr(eq + 1);
  std::vector<std::string> parts;
  {
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = path.find('.', start);
      parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
  }
  for (const auto& p : parts)
    if (p.empty())
      throw SceneError(none, who, "the key path '" + path + "' has an empty part; expected "
                                  "names separated by single dots, e.g. time.end");
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw SceneError(none, who, "the value '" + value_text + "' is not valid YAML (" + e.msg +
                                    "); quote it or fix the brackets");
  }
  const YAML::Node value = without_marks_or_throw(parsed, none, who);

  YAML::Node cur = root;
  std::string where;  // the path walked so far
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map);  // in place: `a:` becomes a map
    if (cur.IsScalar())
      throw SceneError(none, who, "'" + where + "' is a value, not a map; it has no key '" + part + "'");
    if (cur.IsMap()) {
      if (last) {
        cur[part] = value;
        return;
      }
      const YAML::Node& ccur = cur;
      if (!ccur[part].IsDefined()) cur[part] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[part];
      cur.reset(next);
    } else {  // a sequence
      std::size_t idx = cur.size();
      bool inner = false;  // physics style: the item is {part: config} or a bare `part`
      if (all_digits(part)) {
        idx = std::stoul(part);
        if (idx >= cur.size())
          throw SceneError(none, who, "'" + where + "' has " + std::to_string(cur.size()) +
                                          " items, so there is no item " + part +
                                          " (items count from 0)");
      } else {
        std::vector<std::string> names;
        for (std::size_t k = 0; k < cur.size() && idx == cur.size(); ++k) {
          const YAML::Node e = cur[k];
          if (e.IsMap() && e["name"].IsDefined() && e["name"].IsScalar()) {
            names.push_back(e["name"].Scalar());
            if (e["name"].Scalar() == part) idx = k;
          } else if (e.IsMap() && e.size() == 1 && e.begin()->first.IsScalar()) {
            names.push_back(e.begin()->first.Scalar());
            if (names.back() == part) { idx = k; inner = true; }
          } else if (e.IsScalar()) {
            names.push_back(e.Scalar());
            if (e.Scalar() == part) { idx = k; inner = true; }
          }
        }
        if (idx == cur.size())
          throw SceneError(none, who, "'" + where + "' has no item named '" + part + "'" +
                                          did_you_mean(part, names) + "; items: " +
                                          join_names(names) + " (or use an index: " + where +
                                          ".0)");
      }
      if (last && !inner) {
        cur[idx] = value;
        return;
      }
      YAML::Node item = cur[idx];
      if (inner) {
        if (item.IsScalar()) {  // `- solid` becomes `- solid: {}`
          YAML::Node m(YAML::NodeType::Map);
          m[part] = YAML::Node(YAML::NodeType::Map);
          cur[idx] = m;
          item.reset(cur[idx]);
        }
        if (last) {
          item[part] = value;
          return;
        }
        YAML::Node cfg = item[part];
        item.reset(cfg);
      }
      cur.reset(item);
    }
    where += (where.empty() ? "" : ".") + part;
  }
}

SceneSpec parse_scene(const std::string& text, const std::string& file,
                      const std::vector<std::string>& overrides) {
  YAML::Node root = parse_scene_yaml(text, file);
  for (const auto& o : overrides) apply_override(root, o, file);
  return validate_scene(root, file);
}

SceneSpec load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  const SourceLoc loc{path, 0, 0};
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    throw SceneError(loc, "", "cannot open the scene: no such file; check the path (relative "
                              "paths are from the current directory)");
  if (fs::is_directory(st))
    throw SceneError(loc, "", "this is a directory, not a scene file; pass the .yaml file in it");
  if (!fs::is_regular_file(st))
    throw SceneError(loc, "", "not a regular file; pass a .yaml scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw SceneError(loc, "", "cannot read the scene file (permission denied?); check its "
                              "permissions");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad())
    throw SceneError(loc, "", "reading the scene file failed; check the file and the disk");
  return parse_scene(ss.str(), path, overrides);
}

}  // namespace mpsfsi
