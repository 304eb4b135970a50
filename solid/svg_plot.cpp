#include "solid/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mpsfsi {

std::string svg_line_plot(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                          const std::vector<std::pair<double, double>>& pts) {
  const double W = 560, H = 400, L = 70, R = 20, T = 40, B = 55;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (!pts.empty()) {
    x0 = x1 = pts[0].first;
    y0 = y1 = pts[0].second;
    for (auto [x, y] : pts) {
      x0 = std::min(x0, x); x1 = std::max(x1, x);
      y0 = std::min(y0, y); y1 = std::max(y1, y);
    }
  }
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * (W - L - R); };
  auto Y = [&](double y) { return H - B - (y - y0) / (y1 - y0) * (H - T - B); };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << W / 2 << "' y='22' text-anchor='middle' font-size='14'>" << title << "</text>\n";
  for (int k = 0; k <= 5; ++k) {
    const double xv = x0 + (x1 - x0) * k / 5.0, yv = y0 + (y1 - y0) * k / 5.0;
    o << "<line x1='" << X(xv) << "' y1='" << T << "' x2='" << X(xv) << "' y2='" << H - B << "' stroke='#ddd'/>\n";
    o << "<text x='" << X(xv) << "' y='" << H - B + 16 << "' text-anchor='middle'>" << xv << "</text>\n";
    o << "<line x1='" << L << "' y1='" << Y(yv) << "' x2='" << W - R << "' y2='" << Y(yv) << "' stroke='#ddd'/>\n";
    o << "<text x='" << L - 6 << "' y='" << Y(yv) + 4 << "' text-anchor='end'>" << yv << "</text>\n";
  }
  o << "<rect x='" << L << "' y='" << T << "' width='" << W - L - R << "' height='" << H - T - B
    << "' fill='none' stroke='black'/>\n<polyline fill='none' stroke='#d62728' stroke-width='2' points='";
  for (auto [x, y] : pts) o << X(x) << ',' << Y(y) << ' ';
  o << "'/>\n<text x='" << (L + W - R) / 2 << "' y='" << H - 15 << "' text-anchor='middle'>" << xlabel << "</text>\n";
  o << "<text x='18' y='" << (T + H - B) / 2 << "' text-anchor='middle' transform='rotate(-90 18 " << (T + H - B) / 2
    << ")'>" << ylabel << "</text>\n</svg>\n";
  return o.str();
}

}  // namespace mpsfsi
