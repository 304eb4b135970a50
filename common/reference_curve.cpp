#include "common/reference_curve.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mpsfsi {

double Curve::at(double t) const {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (t <= x.front()) return y.front();
  if (t >= x.back()) return y.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin());
  const double a = (t - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + a * (y[k] - y[k - 1]);
}

Curve read_curve_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the reference curve");
  Curve c;
  std::string line;
  bool header = false;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    if (!header) { header = true; continue; }
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    double a, b;
    std::string rest;
    if (!(s >> a >> b) || (s >> rest) || !std::isfinite(a) || !std::isfinite(b))
      throw std::runtime_error(where + "expected two finite numbers 'x,y'");
    if (!c.x.empty() && !(a > c.x.back()))
      throw std::runtime_error(where + "x = " + std::to_string(a) + " does not increase (the row before has " +
                               std::to_string(c.x.back()) + "); sort the rows by x");
    c.x.push_back(a);
    c.y.push_back(b);
  }
  if (c.x.size() < 2) throw std::runtime_error(path + ": a reference curve needs at least two rows after its header");
  return c;
}

double rms_difference(const Curve& curve, const Curve& ref, int& points) {
  points = 0;
  double sum = 0.0;
  if (curve.x.empty()) return std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < ref.x.size(); ++k) {
    if (ref.x[k] < curve.x.front() || ref.x[k] > curve.x.back()) continue;
    const double d = curve.at(ref.x[k]) - ref.y[k];
    sum += d * d;
    ++points;
  }
  return points > 0 ? std::sqrt(sum / points) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace mpsfsi
