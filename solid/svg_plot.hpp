// A minimal SVG line plot (linear axes), so that the solid cases can write their
// curves without gnuplot.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mpsfsi {

std::string svg_line_plot(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                          const std::vector<std::pair<double, double>>& pts);

}  // namespace mpsfsi
