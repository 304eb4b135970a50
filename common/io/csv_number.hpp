// One number as a CSV cell, the way every CSV of a run writes it (probes,
// fluid_ppe.csv, fluid_front.csv, fluid_gauge.csv): the shortest text that
// reads back to the same double, and an empty cell where the value is not
// finite (a CSV never holds "nan").
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace mpsfsi {

inline void append_csv_number(std::string& s, double v) {
  if (!std::isfinite(v)) return;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}

inline std::string csv_number(double v) {
  std::string s;
  append_csv_number(s, v);
  return s;
}

}  // namespace mpsfsi
