// The static-report SVG writer: the per-column reduction keeps every peak
// (the old every-Nth-point stride drew a -1496 N impact as -1406 N), push
// windows are shaded, the legend grows columns, an empty plot is not written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include "pushbench/host/report/plot_style.hpp"
#include "pushbench/host/report/svg_plot.hpp"

namespace {

using pb::host::Band;
using pb::host::reducePoints;
using pb::host::Series;
using pb::host::svgPlot;

Series impactSeries(std::size_t n, std::size_t at, double peak) {
  Series s;
  s.label = "force";
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(0.001 * static_cast<double>(i));
    s.y.push_back(std::sin(0.01 * static_cast<double>(i)));
  }
  s.y[at] = peak;
  return s;
}

// The smallest and largest y pixel of the polylines of an SVG. Scanned by
// hand: libstdc++'s std::regex recurses once per character it matches, and
// the points of a 30,000-sample series overflowed the stack under
// AddressSanitizer (whose frames are larger).
std::pair<double, double> polylineYRange(const std::string& svg) {
  double lo = INFINITY, hi = -INFINITY;
  const std::string key = "points=\"";
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) {
    const std::size_t attr = svg.find(key, at), tag_end = svg.find('>', at);
    if (attr == std::string::npos || attr > tag_end) continue;
    const std::size_t from = attr + key.size();
    std::istringstream pts(svg.substr(from, svg.find('"', from) - from));
    for (std::string xy; pts >> xy;) {  // "x,y"
      const double y = std::stod(xy.substr(xy.find(',') + 1));
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  }
  return {lo, hi};
}

TEST(SvgPlot, ReductionKeepsEveryExtremeOfEveryColumn) {
  for (std::size_t at : {0ul, 12346ul, 24001ul, 29999ul}) {
    const Series s = impactSeries(30000, at, -1496.0);
    const auto keep = reducePoints(s, 0.0, 29.999, 620);
    EXPECT_LE(keep.size(), 4u * 621u);
    EXPECT_TRUE(std::is_sorted(keep.begin(), keep.end()));
    EXPECT_NE(std::find(keep.begin(), keep.end(), at), keep.end()) << "spike at " << at << " dropped";
    // And per column, the column's own min and max.
    const double scale = 620 / 29.999;
    for (long c = 0; c < 620; c += 37) {
      double mn = INFINITY, mx = -INFINITY, kmn = INFINITY, kmx = -INFINITY;
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (static_cast<long>(std::floor(s.x[i] * scale)) == c) mn = std::min(mn, s.y[i]), mx = std::max(mx, s.y[i]);
      for (std::size_t i : keep)
        if (static_cast<long>(std::floor(s.x[i] * scale)) == c) kmn = std::min(kmn, s.y[i]), kmx = std::max(kmx, s.y[i]);
      EXPECT_EQ(mn, kmn);
      EXPECT_EQ(mx, kmx);
    }
  }
  // Few points: all of them.
  EXPECT_EQ(reducePoints(impactSeries(100, 5, 3.0), 0, 0.099, 620).size(), 100u);
}

TEST(SvgPlot, ImpactPeakReachesTheBottomOfThePlot) {
  // The y range is padded by 5 % each side: the minimum is drawn at
  // H - B - 0.05 / 1.1 * (H - T - B) = 370 - 15 = 355 px.
  // Tick 12346 is not a multiple of the old stride (30000 / 2000 = 15).
  const std::string svg = svgPlot("t", "x", "y", {impactSeries(30000, 12346, -1496.0)});
  const auto [lo, hi] = polylineYRange(svg);
  EXPECT_NEAR(hi, 370.0 - 0.05 / 1.1 * 330.0, 0.01);
  EXPECT_NEAR(lo, 40.0 + 0.05 / 1.1 * 330.0, 0.01);
}

TEST(SvgPlot, PushWindowsAreShadedWhenInRange) {
  const Series s = impactSeries(3000, 10, 2.0);
  const std::string with = svgPlot("t", "x", "y", {s}, {Band{1.0, 2.0}});
  EXPECT_NE(with.find("push window"), std::string::npos);
  EXPECT_NE(with.find("fill=\"#ff00ff\" fill-opacity=\"0.12\""), std::string::npos);
  const std::string outside = svgPlot("t", "x", "y", {s}, {Band{10.0, 12.0}});
  EXPECT_EQ(outside.find("push window"), std::string::npos);
}

TEST(SvgPlot, ManySeriesGetLegendColumnsAndDistinctStyles) {
  std::vector<Series> ss;
  for (int k = 0; k < 30; ++k) {
    Series s = impactSeries(50, 1, k);
    s.label = "gain." + std::to_string(k);
    ss.push_back(s);
  }
  const std::string svg = svgPlot("gains", "t", "g", ss);
  for (int k = 0; k < 30; ++k) EXPECT_NE(svg.find(">gain." + std::to_string(k) + "<"), std::string::npos) << k;
  EXPECT_NE(svg.find("width=\"1100\""), std::string::npos);  // 2 legend columns of 18
  EXPECT_NE(svg.find("stroke-dasharray=\"2 2\""), std::string::npos);
}

TEST(SvgPlot, NoFiniteDataNoPlot) {
  EXPECT_EQ(svgPlot("t", "x", "y", {}), "");
  Series nan;
  nan.x = {0, 1};
  nan.y = {NAN, NAN};
  EXPECT_EQ(svgPlot("t", "x", "y", {nan}), "");
}

// One colour per controller label, whatever the company or order: the project's controllers keep
// theirs, others are separated within a figure.
TEST(Palette, OneColourPerLabelInEveryFigure) {
  using pb::host::Palette;
  const Palette ab({"wblc_adaptive", "wblc_fixed"}), ba({"wblc_fixed", "joint_pd", "wblc_adaptive"});
  EXPECT_EQ(ab.color("wblc_fixed"), "#1f77b4");
  EXPECT_EQ(ab.color("wblc_adaptive"), "#d62728");
  EXPECT_EQ(ba.color("wblc_adaptive"), ab.color("wblc_adaptive"));
  EXPECT_EQ(ba.color("joint_pd"), "#2ca02c");
  // Other labels: the same colour in both orders, never a fixed one, all distinct within one figure.
  const std::vector<std::string> labels = {"inv", "paper", "stiff", "soft", "a", "b"};  // as many as the free colours
  std::vector<std::string> reversed(labels.rbegin(), labels.rend());
  reversed.push_back("wblc_fixed");
  const Palette p(labels), q(reversed);
  std::set<std::string> seen;
  for (const auto& l : labels) {
    EXPECT_EQ(p.color(l), q.color(l)) << l;
    EXPECT_NE(p.color(l), "#1f77b4");
    EXPECT_NE(p.color(l), "#d62728");
    EXPECT_NE(p.color(l), "#2ca02c");
    EXPECT_TRUE(seen.insert(p.color(l)).second) << l << " shares " << p.color(l);
  }
  // A label alone has the colour it has in company when nothing collides with it.
  EXPECT_EQ(Palette({}).color("wblc_adaptive"), "#d62728");
}

TEST(SvgPlot, SeriesColourStepsAndAFixedYRange) {
  Series cdf;
  cdf.label = "cdf";
  cdf.x = {1, 1, 2, 4};
  cdf.y = {0, 0.5, 0.75, 1};
  cdf.color = "#123456";
  cdf.steps = true;
  const std::string svg = svgPlot("t", "x", "y", {cdf}, {}, pb::host::PlotRange{0.0, 1.0});
  EXPECT_NE(svg.find("stroke=\"#123456\""), std::string::npos);
  // The y axis is [0, 1] exactly: the tick 0 is drawn at the bottom of the frame (y pixel 370).
  EXPECT_NE(svg.find("y=\"374\" text-anchor=\"end\">0<"), std::string::npos) << svg;
  EXPECT_EQ(polylineYRange(svg), std::make_pair(40.0, 370.0));
  // Steps: every level is held to the next x (horizontal, then vertical), so 4 points draw 7 vertices.
  const std::size_t at = svg.find("points=\"") + 8;
  const std::string pts = svg.substr(at, svg.find('"', at) - at);
  EXPECT_EQ(std::count(pts.begin(), pts.end(), ','), 7) << pts;
  cdf.steps = false;
  const std::string lines = svgPlot("t", "x", "y", {cdf}, {}, pb::host::PlotRange{0.0, 1.0});
  const std::size_t at2 = lines.find("points=\"") + 8;
  const std::string pts2 = lines.substr(at2, lines.find('"', at2) - at2);
  EXPECT_EQ(std::count(pts2.begin(), pts2.end(), ','), 4) << pts2;
}

TEST(SvgPlot, StackedPanelsShareOneDocument) {
  const std::string a = svgPlot("a", "x", "y", {impactSeries(10, 1, 2)});
  const std::string stack = pb::host::svgStack({a, "", a});
  EXPECT_EQ(stack.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"900\" height=\"840\"", 0), 0u) << stack.substr(0, 120);
  EXPECT_NE(stack.find("<svg y=\"0\" xmlns="), std::string::npos);
  EXPECT_NE(stack.find("<svg y=\"420\" xmlns="), std::string::npos);
  EXPECT_EQ(pb::host::svgStack({"", ""}), "");
}

TEST(PlotStyle, ScenarioKeysHaveTheirUnitOnAnAxis) {
  EXPECT_EQ(pb::host::keyAxisLabel("amplitude |disturbances.0.force|", "disturbances.0.force"),
            "amplitude |disturbances.0.force| [N]");
  EXPECT_EQ(pb::host::scenarioKeyUnit("harness.stiffness"), "N/m");
  EXPECT_EQ(pb::host::scenarioKeyUnit("disturbances.1.duration"), "s");
  EXPECT_EQ(pb::host::keyAxisLabel("x", "sensors.seed"), "x");
}

}  // namespace
