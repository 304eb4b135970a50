// The SVG plot (common/io/svg_plot.hpp): one polyline per series, markers and legend
// entries where asked, escaped text, round linear grid steps and decade log axes.
#include "common/io/svg_plot.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mpsfsi {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(SvgPlot, OnePolylinePerSeriesWithMarkersAndLegendWhereAsked) {
  const std::vector<PlotSeries> series{{"computed", {{0.0, 0.0}, {0.5, 0.4}, {0.9875, 1.537}}, false},
                                       {"a < b & c", {{0.0, 0.0}, {1.0, 2.0}}, true}};
  const std::string svg = svg_plot({"title", "t / t_f", "Phi"}, series);
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_EQ(count(svg, "<circle"), 2u);  // the second series' two points only
  EXPECT_NE(svg.find(">computed</text>"), std::string::npos);
  EXPECT_NE(svg.find(">a &lt; b &amp; c</text>"), std::string::npos);
  // x from 0 to 1 in steps of 0.2, y from 0 to 2 in steps of 0.5: round grid labels.
  for (const char* label : {">0.2</text>", ">0.8</text>", ">1</text>", ">0.5</text>", ">1.5</text>", ">2</text>"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
}

TEST(SvgPlot, LogAxesSpanDecadesAndLeaveOutPointsThatCannotBeDrawn) {
  const std::vector<PlotSeries> series{{"error", {{85.0, 0.418}, {4257.0, 0.057}, {0.0, 1.0}, {100.0, -1.0}}, true}};
  const std::string svg = svg_plot({"t", "particles", "error", true, true}, series);
  EXPECT_EQ(count(svg, "<circle"), 2u);  // x = 0 and y < 0 have no place on log axes
  for (const char* label : {">1e1</text>", ">1e4</text>", ">1e-2</text>", ">1e0</text>"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  EXPECT_NE(svg.find("text-anchor='end' fill='#1f77b4'>error</text>"), std::string::npos);  // legend on the right
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(SvgPlot, NothingToDrawGivesAnEmptyFrameNotNan) {
  const std::string svg = svg_plot({"empty", "x", "y"}, {});
  EXPECT_NE(svg.find("<rect x="), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

}  // namespace
}  // namespace mpsfsi
