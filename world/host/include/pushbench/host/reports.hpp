// The files `pushbench compare` and `pushbench sweep` leave in their output
// folder (docs/cli.md): tables as Markdown and CSV, plots as SVG.
#pragma once

#include <string>

#include "pushbench/host/compare.hpp"

namespace pb::host {

// compare.md, compare.csv, com_{x,y,z}.svg, gains_<label>.svg, force_estimate.svg.
void writeCompareReport(const CompareResult& c);

// sweep.csv, sweep.md.
void writeSweepReport(const SweepResult& s);

// A CSV cell: quoted when it holds a comma, a quote or a newline.
std::string csvCell(const std::string& s);

}  // namespace pb::host
