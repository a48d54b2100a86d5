// Line plots as self-contained SVG (no plotting library): axes with ticks,
// one polyline per series, shaded x intervals (push windows), a legend in as
// many columns as it needs. A long series is reduced per pixel column to its
// first, minimum, maximum and last points, so no peak is lost however many
// ticks a log has.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace pb::host {

struct Series {
  std::string label;
  std::vector<double> x, y;  // same length; non-finite points break the line
  bool dashed = false;
  bool markers = false;  // a dot at every point (sparse data: one point per run)
  std::string color;     // "#rrggbb" (Palette); "" -> the series' place in the palette
  std::string dash;      // an SVG stroke-dasharray ("6 4") instead of the default for `dashed`
  bool steps = false;    // a step function: from each point level to the next x, then up or down (an empirical CDF)
};

// The y range of a plot; a missing end is fitted to the data.
struct PlotRange {
  double y0 = NAN, y1 = NAN;
};

// An x interval drawn as a shaded band behind the series.
struct Band {
  double x0 = 0, x1 = 0;
};

// The SVG document, or "" if no series has a finite point (write no empty plot).
std::string svgPlot(const std::string& title, const std::string& x_label, const std::string& y_label,
                    const std::vector<Series>& series, const std::vector<Band>& bands = {}, const PlotRange& range = {});

// Plots stacked top to bottom in one SVG document (small multiples), "" if every one is empty.
std::string svgStack(const std::vector<std::string>& plots);

// The indices of s.x/s.y drawn for a plot `columns` pixels wide spanning
// [x0, x1]: every point if there are few, else per pixel column the first,
// minimum, maximum and last point (in order). Non-finite points are kept
// (they break the line).
std::vector<std::size_t> reducePoints(const Series& s, double x0, double x1, int columns);

}  // namespace pb::host
