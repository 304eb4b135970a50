// Small yaml-cpp helpers shared by the scene reader, loader and builder.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "common/scene/scene_error.hpp"
#include "common/vec.hpp"

namespace mpsfsi {

// Position of a node in `file`; `fallback` when the node has none (it was
// created by a default or a --set override).
SourceLoc loc_of(const YAML::Node& node, const std::string& file, const SourceLoc& fallback);

enum class NumberParse { ok, not_a_number, not_finite, overflow };

// Parses a YAML scalar as a double: decimal or exponent notation, YAML's .nan
// and .inf spellings (reported as not_finite), overflow such as 1e400.
NumberParse parse_number(const std::string& text, double& out);

// Shortest text that reads back as the same double ("0.001", "1e-06").
std::string format_number(double v);

// Scalar nodes for defaults written into the scene tree.
YAML::Node number_node(double v);
YAML::Node vec2_node(const Vec2& v);  // flow sequence [x, y]

// Short description of a node's type for messages: "a list", "a map", "no value".
std::string node_kind(const YAML::Node& n);

}  // namespace mpsfsi
