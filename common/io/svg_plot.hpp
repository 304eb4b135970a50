// A small SVG line plot (linear or log-log axes, one or more labelled series), so that
// the cases and the benchmarks can write their curves without gnuplot or Python.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mpsfsi {

struct PlotSeries {
  std::string label;                              // legend text; empty: no legend entry
  std::vector<std::pair<double, double>> points;  // (x, y), drawn in this order
  bool markers = false;                           // a dot at every point
};

struct PlotAxes {
  std::string title, xlabel, ylabel;
  bool log = false;  // log-log axes with decade grid lines; points with x <= 0 or y <= 0 are left out
  bool legend_right = false;  // the legend in the top right corner (default: top left)
};

// The whole SVG document. Linear axes span the data's range widened to round grid steps
// (1, 2 or 5 times a power of ten); log axes span whole decades. Series take the colours
// blue, red, green, black in turn; text is XML-escaped.
std::string svg_plot(const PlotAxes& axes, const std::vector<PlotSeries>& series);

}  // namespace mpsfsi
