// The files `pushbench compare` and `pushbench sweep` leave in their output
// folder (docs/cli.md): tables as Markdown and CSV, plots as SVG.
#pragma once

#include <string>
#include <vector>

#include "pushbench/host/batch/compare.hpp"

namespace pb::host {

// compare.md, compare.csv, com_{x,y,z}.svg, gains_<label>.svg, force_estimate.svg.
void writeCompareReport(const CompareResult& c);

// sweep.csv, sweep.md.
void writeSweepReport(const SweepResult& s);

// Which configuration each controller got (ChildRun::configuration), one row
// per label: a Markdown table, and the indented lines the commands print.
std::string configurationMarkdown(const std::vector<ChildRun>& runs);
std::string configurationText(const std::vector<ChildRun>& runs);

// A CSV cell: quoted when it holds a comma, a quote or a newline.
std::string csvCell(const std::string& s);

}  // namespace pb::host
