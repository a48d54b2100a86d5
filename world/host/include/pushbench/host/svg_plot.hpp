// Line plots as self-contained SVG (no plotting library): axes with ticks,
// one polyline per series, a legend. Enough for CoM, gain and force traces.
#pragma once

#include <string>
#include <vector>

namespace pb::host {

struct Series {
  std::string label;
  std::vector<double> x, y;  // same length; non-finite points break the line
  bool dashed = false;
};

std::string svgPlot(const std::string& title, const std::string& x_label, const std::string& y_label,
                    const std::vector<Series>& series);

}  // namespace pb::host
