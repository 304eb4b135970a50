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

std::vector<std::vector<double>> read_numeric_csv(const std::string& path, std::size_t columns,
                                                  std::vector<int>* lines) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the file");
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = false;
  int line_no = 0;
  const std::string expected = "expected " + std::to_string(columns) + " finite numbers separated by commas";
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (!header) { header = true; continue; }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    std::vector<double> row(columns);
    for (double& v : row)
      if (!(s >> v) || !std::isfinite(v)) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + expected);
    std::string rest;
    if (s >> rest) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + expected + ", got more");
    rows.push_back(std::move(row));
    if (lines) lines->push_back(line_no);
  }
  if (rows.empty()) throw std::runtime_error(path + ": no rows after the header line; " + expected + " per row");
  return rows;
}

Curve read_curve_csv(const std::string& path) {
  Curve c;
  std::vector<int> lines;
  const auto rows = read_numeric_csv(path, 2, &lines);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k > 0 && !(rows[k][0] > c.x.back()))
      throw std::runtime_error(path + ":" + std::to_string(lines[k]) + ": x = " + std::to_string(rows[k][0]) +
                               " does not increase (the row before has " + std::to_string(c.x.back()) +
                               "); sort the rows by x");
    c.x.push_back(rows[k][0]);
    c.y.push_back(rows[k][1]);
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
