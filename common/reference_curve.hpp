// A reference curve y(x): read from a two-column CSV file (the dam-break fronts of the
// refdata, a creep master curve) and compared with a computed curve. Shared by the
// physics modules' checks.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mpsfsi {

struct Curve {
  std::vector<double> x, y;   // x strictly increasing
  double at(double t) const;  // linear interpolation, clamped at the ends; NaN when empty
};

// A numeric CSV table: '#' lines and blank lines are comments; the first other line is a
// header (its names are not read, only their number: `columns`); every later line holds
// `columns` finite numbers. Throws std::runtime_error whose text begins "PATH:LINE: " (or
// "PATH: ") and says what is wrong: a file that cannot be opened, a row that is not
// `columns` finite numbers, no row at all. lines, if given, gets each row's line number.
std::vector<std::vector<double>> read_numeric_csv(const std::string& path, std::size_t columns,
                                                  std::vector<int>* lines = nullptr);

// A curve: read_numeric_csv with the columns x,y, and also an x that does not increase or
// fewer than two rows.
Curve read_curve_csv(const std::string& path);

// RMS over the reference's points x_k that lie within [curve.x.front(), curve.x.back()] of
// curve.at(x_k) - ref.y_k (absolute, in y's units). points: how many were compared; NaN
// when none was.
double rms_difference(const Curve& curve, const Curve& ref, int& points);

}  // namespace mpsfsi
