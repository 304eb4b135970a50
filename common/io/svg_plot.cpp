#include "common/io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/io/xml_escape.hpp"

namespace mpsfsi {

namespace {

bool drawable(const PlotAxes& a, double x, double y) {
  return std::isfinite(x) && std::isfinite(y) && (!a.log || (x > 0.0 && y > 0.0));
}

// Widens [lo, hi] to multiples of a round step (1, 2 or 5 times a power of ten, the
// smallest not below a fifth of the range), which divides it into 2 to 6 intervals; n
// gets their number.
void nice_range(double& lo, double& hi, int& n) {
  const double raw = (hi - lo) / 5.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * mag;
  for (const double m : {1.0, 2.0, 5.0})
    if (m * mag >= raw) { step = m * mag; break; }
  lo = std::floor(lo / step + 1e-9) * step;
  hi = std::ceil(hi / step - 1e-9) * step;
  n = std::max(1, static_cast<int>(std::lround((hi - lo) / step)));
}

}  // namespace

std::string svg_plot(const PlotAxes& axes, const std::vector<PlotSeries>& series) {
  const double W = 560, H = 400, L = 70, R = 20, T = 40, B = 55;
  const auto f = [&](double v) { return axes.log ? std::log10(v) : v; };
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : series)
    for (const auto& [x, y] : s.points) {
      if (!drawable(axes, x, y)) continue;
      x0 = std::min(x0, f(x)); x1 = std::max(x1, f(x));
      y0 = std::min(y0, f(y)); y1 = std::max(y1, f(y));
    }
  if (x0 > x1) x0 = x1 = y0 = y1 = 0.0;  // nothing to draw: an empty frame
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  int nx = 0, ny = 0;  // grid intervals
  if (axes.log) {
    x0 = std::floor(x0); x1 = std::ceil(x1); y0 = std::floor(y0); y1 = std::ceil(y1);
    nx = static_cast<int>(x1 - x0);
    ny = static_cast<int>(y1 - y0);
  } else {
    nice_range(x0, x1, nx);
    nice_range(y0, y1, ny);
  }
  const auto X = [&](double x) { return L + (f(x) - x0) / (x1 - x0) * (W - L - R); };
  const auto Y = [&](double y) { return H - B - (f(y) - y0) / (y1 - y0) * (H - T - B); };

  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << W / 2 << "' y='22' text-anchor='middle' font-size='14'>" << xml_escape(axes.title) << "</text>\n";
  // Grid: decades on log axes, round steps on linear ones (v is in the axis' own units).
  for (int k = 0; k <= nx; ++k) {
    const double v = x0 + (x1 - x0) * k / nx, px = L + (v - x0) / (x1 - x0) * (W - L - R);
    o << "<line x1='" << px << "' y1='" << T << "' x2='" << px << "' y2='" << H - B << "' stroke='#ddd'/>\n";
    o << "<text x='" << px << "' y='" << H - B + 16 << "' text-anchor='middle'>";
    if (axes.log) o << "1e" << static_cast<int>(std::lround(v)); else o << v;
    o << "</text>\n";
  }
  for (int k = 0; k <= ny; ++k) {
    const double v = y0 + (y1 - y0) * k / ny, py = H - B - (v - y0) / (y1 - y0) * (H - T - B);
    o << "<line x1='" << L << "' y1='" << py << "' x2='" << W - R << "' y2='" << py << "' stroke='#ddd'/>\n";
    o << "<text x='" << L - 6 << "' y='" << py + 4 << "' text-anchor='end'>";
    if (axes.log) o << "1e" << static_cast<int>(std::lround(v)); else o << v;
    o << "</text>\n";
  }
  o << "<rect x='" << L << "' y='" << T << "' width='" << W - L - R << "' height='" << H - T - B
    << "' fill='none' stroke='black'/>\n";
  static const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#000000"};
  int legend = 0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const char* c = colours[k % 4];
    const auto& s = series[k];
    o << "<polyline fill='none' stroke='" << c << "' stroke-width='2' points='";
    for (const auto& [x, y] : s.points)
      if (drawable(axes, x, y)) o << X(x) << ',' << Y(y) << ' ';
    o << "'/>\n";
    if (s.markers)
      for (const auto& [x, y] : s.points)
        if (drawable(axes, x, y)) o << "<circle cx='" << X(x) << "' cy='" << Y(y) << "' r='3.5' fill='" << c << "'/>\n";
    if (!s.label.empty())
      o << "<text x='" << (axes.legend_right ? W - R - 8 : L + 8) << "' y='" << T + 16 + 16 * legend++
        << "' text-anchor='" << (axes.legend_right ? "end" : "start") << "' fill='" << c << "'>"
        << xml_escape(s.label) << "</text>\n";
  }
  o << "<text x='" << (L + W - R) / 2 << "' y='" << H - 15 << "' text-anchor='middle'>" << xml_escape(axes.xlabel)
    << "</text>\n";
  o << "<text x='18' y='" << (T + H - B) / 2 << "' text-anchor='middle' transform='rotate(-90 18 " << (T + H - B) / 2
    << ")'>" << xml_escape(axes.ylabel) << "</text>\n</svg>\n";
  return o.str();
}

}  // namespace mpsfsi
