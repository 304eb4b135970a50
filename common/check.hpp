// Check: one measured quantity against its reference, for summary.json.
#pragma once

#include <cmath>
#include <string>

namespace mpsfsi {

struct Check {
  std::string name;
  double measured = 0.0;
  double reference = 0.0;
  double error = 0.0;      // as defined by `relative`
  double tolerance = 0.0;
  bool relative = true;
  bool pass = false;
  std::string note;        // what is measured and why the tolerance

  static Check make(std::string name, double measured, double reference, double tolerance,
                    bool relative, std::string note = "") {
    Check c{std::move(name), measured, reference, 0.0, tolerance, relative, false, std::move(note)};
    const double d = std::abs(measured - reference);
    c.error = relative ? (reference != 0.0 ? d / std::abs(reference) : d) : d;
    c.pass = std::isfinite(c.error) && c.error <= tolerance;
    return c;
  }
};

}  // namespace mpsfsi
