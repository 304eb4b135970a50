// XML text and attribute escaping, for the files written as XML by hand (.pvd, .svg).
#pragma once

#include <string>

namespace mpsfsi {

// Escapes &, <, >, " and ' (valid in text and in attribute values).
std::string xml_escape(const std::string& s);

}  // namespace mpsfsi
