#include "pushbench/host/report/reports.hpp"

#include <pushbench/telemetry_names.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "pushbench/host/util/format.hpp"
#include "pushbench/host/record/log_table.hpp"
#include "pushbench/host/report/plot_style.hpp"
#include "pushbench/host/record/run_folder.hpp"
#include "pushbench/host/report/svg_plot.hpp"
#include "pushbench/host/report/walking_report.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

void writeText(const fs::path& p, const std::string& s) {
  claimOutputFile(p.string());
  std::ofstream out(p, std::ios::binary);
  if (!out) throw HostError(p.string() + ": cannot write");
  out << s;
}

std::string na(double v) { return formatOrNa(v); }
std::string exact(double v) { return formatOrNa(v, "%.17g"); }

std::string compareMarkdown(const CompareResult& c) {
  const auto& m = c.scenario.metrics;
  std::string md = "# " + c.scenario.name + ": " + std::to_string(c.runs.size()) + " controllers\n\n";
  md += "Metrics window [" + na(m.t0) + ", " + na(m.t1) + "] s, settling band " + na(m.settling_band) + " m.\n\n";
  md += "| controller | outcome | end [s] | IAE [m s] | d_max CoM [m] | peak dev [m] | settling [s] | CoM RMS [m] | tick median [us] | tick p99 [us] | clamps | reason |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& run : c.runs) {
    const RunResult& r = run.result;
    md += "| " + run.label + " | " + r.outcome + " | " + formatOrNa(r.end_time, "%.3f") + " | " + na(r.metrics.iae) + " | " +
          na(r.metrics.d_max) + " | " + na(r.metrics.peak_deviation) + " | " + na(r.metrics.settling_time) + " | " +
          na(r.metrics.com_error_rms) + " | " + na(r.tick_median_us) + " | " + na(r.tick_p99_us) + " | " +
          std::to_string(r.clampsTotal()) + " | " + r.reason + " |\n";
  }
  return md + "\n" + configurationMarkdown(c.runs);
}

std::string compareCsv(const CompareResult& c) {
  std::string csv = "controller,outcome,end_time,iae,d_max_com,peak_com_deviation,settling_time,com_error_rms,tick_median_us,tick_p99_us,clamps,reason,configuration\n";
  for (const auto& run : c.runs) {
    const RunResult& r = run.result;
    csv += csvCell(run.label) + "," + r.outcome + "," + exact(r.end_time) + "," + exact(r.metrics.iae) + "," +
           exact(r.metrics.d_max) + "," + exact(r.metrics.peak_deviation) + "," + exact(r.metrics.settling_time) + "," +
           exact(r.metrics.com_error_rms) + "," + exact(r.tick_median_us) + "," + exact(r.tick_p99_us) + "," +
           std::to_string(r.clampsTotal()) + "," + csvCell(r.reason) + "," + csvCell(run.configuration) + "\n";
  }
  return csv;
}

// The disturbance windows, shaded behind every time plot.
std::vector<Band> pushWindows(const CompareResult& c) {
  std::vector<Band> pushes;
  for (const auto& d : c.scenario.disturbances) pushes.push_back({d.start, d.start + d.duration});
  return pushes;
}

// Writes one plot and returns its markdown line, or nothing if it would be empty.
std::string plotFile(const CompareResult& c, const std::string& file, const std::string& alt, const std::string& svg) {
  if (svg.empty()) return "";
  writeText(fs::path(c.out_dir) / file, svg);
  return "![" + alt + "](" + file + ")\n\n";
}

// The palette of a batch's controller labels (plot_style.hpp).
Palette paletteOf(const std::vector<ChildRun>& runs) {
  std::vector<std::string> labels;
  for (const auto& r : runs) labels.push_back(r.label);
  return Palette(labels);
}

Series line(const std::string& label, const std::vector<double>& x, const std::vector<double>& y, const std::string& color,
            bool dashed = false) {
  Series s;
  s.label = label;
  s.x = x;
  s.y = y;
  s.dashed = dashed;
  s.color = color;
  return s;
}

// CoM per axis, every controller (dashed: its com.des if published), in the controller's colour.
std::string comPlots(const CompareResult& c, const std::vector<LogTable>& logs) {
  std::string md;
  const Palette palette = paletteOf(c.runs);
  const std::pair<const char*, const char*> axes[] = {{"y", PB_TM_COM_DES_Y}, {"x", PB_TM_COM_DES_X}, {"z", PB_TM_COM_DES_Z}};
  for (const auto& [axis, des] : axes) {
    std::vector<Series> ss;
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      const std::string color = palette.color(c.runs[i].label);
      const auto* t = logs[i].column("time");
      const auto* v = logs[i].column(std::string("com.") + axis);
      if (t && v) ss.push_back(line(c.runs[i].label, *t, *v, color));
      const auto* d = logs[i].column(std::string("tm.") + des);
      if (t && d) ss.push_back(line(c.runs[i].label + " desired", *t, *d, color, true));
    }
    md += plotFile(c, std::string("com_") + axis + ".svg", "CoM " + std::string(axis),
                   svgPlot("CoM " + std::string(axis) + " - " + c.scenario.name, "time [s]", std::string("CoM ") + axis + " [m]",
                           ss, pushWindows(c)));
  }
  return md;
}

// "gain.kp.lKnee" -> {"kp", "Knee", left}: the gain's kind, its joint without the side, and the side
// ('l'/'r' or "left"/"right" before an upper-case letter; none: 0).
struct GainName {
  std::string kind, joint;
  int side = 0;  // 1 left, 2 right
};

GainName gainName(const std::string& channel) {
  GainName g;
  const std::string rest = channel.substr(channel.find('.') + 1);  // after "gain."
  const std::size_t dot = rest.find('.');
  g.kind = dot == std::string::npos ? "" : rest.substr(0, dot);
  g.joint = dot == std::string::npos ? rest : rest.substr(dot + 1);
  for (const auto& [prefix, side] : {std::pair<const char*, int>{"left", 1}, {"right", 2}, {"l", 1}, {"r", 2}}) {
    const std::size_t n = std::string(prefix).size();
    if (g.joint.size() > n && g.joint.compare(0, n, prefix) == 0 && std::isupper(static_cast<unsigned char>(g.joint[n]))) {
      g.joint = g.joint.substr(n);
      g.side = side;
      break;
    }
  }
  return g;
}

// Every gain channel of each controller that publishes any: one panel per kind of gain (kp, kd, ...),
// stacked; in a panel one colour per joint, left solid, right dashed.
std::string gainPlots(const CompareResult& c, const std::vector<LogTable>& logs) {
  std::string md;
  const std::string prefix = std::string("tm.") + PB_TM_GAIN_PREFIX;
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const auto* t = logs[i].column("time");
    std::vector<std::string> kinds, joints;
    std::vector<std::pair<GainName, std::size_t>> gains;  // name, column
    for (std::size_t k = 0; t && k < logs[i].header.size(); ++k) {
      if (logs[i].header[k].rfind(prefix, 0) != 0) continue;
      const GainName g = gainName(logs[i].header[k].substr(3));
      if (std::find(kinds.begin(), kinds.end(), g.kind) == kinds.end()) kinds.push_back(g.kind);
      if (std::find(joints.begin(), joints.end(), g.joint) == joints.end()) joints.push_back(g.joint);
      gains.push_back({g, k});
    }
    if (gains.empty()) continue;
    std::vector<std::string> panels;
    for (const auto& kind : kinds) {
      std::vector<Series> ss;
      for (const auto& [g, k] : gains) {
        if (g.kind != kind) continue;
        const std::size_t j = static_cast<std::size_t>(std::find(joints.begin(), joints.end(), g.joint) - joints.begin());
        Series s = line(logs[i].header[k].substr(3), *t, logs[i].columns[k], paletteColors()[j % paletteColors().size()]);
        if (g.side == 2) s.dash = "6 3";
        ss.push_back(s);
      }
      panels.push_back(svgPlot("gains " + (kind.empty() ? std::string() : kind + " ") + "- " + c.runs[i].label +
                                   " (colour: joint; solid: left, dashed: right)",
                               "time [s]", kind.empty() ? "gain" : kind, ss, pushWindows(c)));
    }
    md += plotFile(c, "gains_" + c.runs[i].label + ".svg", "gains " + c.runs[i].label, svgStack(panels));
  }
  return md;
}

// Sum of the logged disturbance forces along one axis ("dist.<i>.force.<axis>").
bool trueForce(const LogTable& log, const char* axis, std::vector<double>& sum) {
  bool any = false;
  const std::string tail = std::string(".force.") + axis;
  for (std::size_t k = 0; k < log.header.size(); ++k) {
    const std::string& h = log.header[k];
    if (h.rfind("dist.", 0) == 0 && h.size() > tail.size() && h.compare(h.size() - tail.size(), tail.size(), tail) == 0) {
      for (std::size_t r = 0; r < sum.size(); ++r) sum[r] += log.columns[k][r];
      any = true;
    }
  }
  return any;
}

// Estimated external force per controller against the true applied force (dashed).
std::string forcePlot(const CompareResult& c, const std::vector<LogTable>& logs) {
  std::vector<Series> ss;
  bool any_estimate = false;
  const Palette palette = paletteOf(c.runs);
  // The controller by colour, the axis by line style; the true force in black.
  const struct {
    const char *axis, *est, *dash;
  } axes[] = {{"x", PB_TM_EST_FORCE_X, ""}, {"y", PB_TM_EST_FORCE_Y, "8 3"}, {"z", PB_TM_EST_FORCE_Z, "2 2"}};
  for (const auto& a : axes) {
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      const auto* t = logs[i].column("time");
      if (!t) continue;
      std::vector<double> sum(t->size(), 0.0);
      const bool any = trueForce(logs[i], a.axis, sum);
      if (const auto* e = logs[i].column(std::string("tm.") + a.est)) {
        Series s = line(c.runs[i].label + " est " + a.axis, *t, *e, palette.color(c.runs[i].label));
        s.dash = a.dash;
        ss.push_back(s);
        any_estimate = true;
      }
      if (any && i == 0) {
        Series s = line(std::string("true ") + a.axis, *t, sum, "#000000");
        s.dash = *a.dash ? a.dash : "1 0";
        ss.push_back(s);
      }
    }
  }
  // While the harness holds the robot the estimate contains the harness force (it is an
  // external force too): plot from half a second after the release.
  const auto& h = c.scenario.harness;
  const double t_from = h.enabled && std::isfinite(h.release_time) ? h.release_time + 0.5 : 0.0;
  for (Series& s : ss) {
    std::size_t k = 0;
    while (k < s.x.size() && s.x[k] < t_from) ++k;
    s.x.erase(s.x.begin(), s.x.begin() + static_cast<long>(k));
    s.y.erase(s.y.begin(), s.y.begin() + static_cast<long>(k));
  }
  if (!any_estimate) return "";  // no controller estimates the force: the true force alone says nothing new
  return plotFile(c, "force_estimate.svg", "force estimate",
                  svgPlot("external force: estimated vs true - " + c.scenario.name, "time [s]", "force [N]", ss, pushWindows(c)));
}

std::string sweepCsv(const SweepResult& s) {
  std::string csv = "controller,run";
  for (const auto& k : s.keys) csv += "," + csvCell(k);
  csv += ",amplitude,outcome,end_time,iae,d_max_com,peak_com_deviation,settling_time,com_error_rms,tick_median_us,clamps,reason\n";
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const RunResult& r = s.runs[i].result;
    const std::size_t p = s.point_of[i];
    csv += csvCell(s.runs[i].label) + "," + csvCell(s.point_name[p]);
    for (std::size_t k = 0; k < s.keys.size(); ++k) csv += "," + csvCell(s.values[k][s.grid[p][k]]);
    csv += "," + exact(s.amplitude[p]) + "," + r.outcome + "," + exact(r.end_time) + "," + exact(r.metrics.iae) + "," +
           exact(r.metrics.d_max) + "," + exact(r.metrics.peak_deviation) + "," + exact(r.metrics.settling_time) + "," +
           exact(r.metrics.com_error_rms) + "," + exact(r.tick_median_us) + "," + std::to_string(r.clampsTotal()) + "," +
           csvCell(r.reason) + "\n";
  }
  return csv;
}

std::string sweepMarkdown(const SweepResult& s) {
  std::string md = "# sweep of " + s.scenario.name + "\n\nSwept: ";
  for (std::size_t k = 0; k < s.keys.size(); ++k) md += (k ? ", " : "") + std::string("`") + s.keys[k] + "`";
  md += " (amplitude = |" + s.keys[0] + "|).\n\n";
  const bool per_axis = s.keys.size() > 1;
  if (per_axis)
    md += "Largest amplitude survived: per controller and per combination of the other swept values, the largest "
          "amplitude whose run completed at those values (never the best over them).\n\n";
  md += std::string("| controller |") + (per_axis ? " at |" : "") + " largest amplitude survived | runs survived |\n|---|" +
        (per_axis ? "---|" : "") + "---|---|\n";
  for (const auto& b : s.best)
    md += "| " + b.label + " |" + (per_axis ? " `" + b.at + "` |" : "") + " " + na(b.amplitude) + " | " +
          std::to_string(b.completed) + "/" + std::to_string(b.run_of.size()) + " |\n";
  md += "\n" + configurationMarkdown(s.runs);
  md += "| controller | run |";
  for (const auto& k : s.keys) md += " " + k + " |";
  md += " outcome | end [s] | IAE [m s] | d_max [m] | settling [s] | reason |\n|---|---|";
  for (std::size_t k = 0; k < s.keys.size(); ++k) md += "---|";
  md += "---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const RunResult& r = s.runs[i].result;
    md += "| " + s.runs[i].label + " | " + s.point_name[s.point_of[i]] + " |";
    for (std::size_t k = 0; k < s.keys.size(); ++k) md += " `" + s.values[k][s.grid[s.point_of[i]][k]] + "` |";
    md += " " + r.outcome + " | " + formatOrNa(r.end_time, "%.3f") + " | " + na(r.metrics.iae) + " | " + na(r.metrics.d_max) +
          " | " + na(r.metrics.settling_time) + " | " + r.reason + " |\n";
  }
  return md;
}

// Over the amplitude, per controller (and combination of the other axes): the peak CoM deviation and the end time
// (a fall ends the run early), one marker per run.
std::string sweepPlots(const SweepResult& s) {
  std::string md = "\n";
  const std::pair<const char*, const char*> plots[] = {{"sweep_peak_deviation.svg", "peak CoM deviation [m]"},
                                                       {"sweep_end_time.svg", "end time [s]"}};
  const Palette palette = paletteOf(s.runs);
  const char* const kDashes[] = {"", "8 3", "2 2", "8 3 2 3"};  // the other axes' combinations of one controller
  for (const auto& [file, metric] : plots) {
    const bool end_time = std::string(file) == "sweep_end_time.svg";
    std::vector<Series> ss;
    std::map<std::string, int> combination;  // per label: how many of its rows are drawn
    for (const auto& b : s.best) {
      std::vector<std::pair<double, double>> pts;
      for (const std::size_t i : b.run_of) {
        const RunResult& r = s.runs[i].result;
        pts.push_back({s.amplitude[s.point_of[i]], end_time ? r.end_time : r.metrics.peak_deviation});
      }
      std::sort(pts.begin(), pts.end());
      Series series;
      series.label = b.at.empty() ? b.label : b.label + " " + b.at;
      series.markers = true;
      series.color = palette.color(b.label);
      series.dash = kDashes[combination[b.label]++ % 4];
      for (const auto& p : pts) {
        series.x.push_back(p.first);
        series.y.push_back(p.second);
      }
      ss.push_back(series);
    }
    const std::string svg =
        svgPlot(std::string(metric) + " - " + s.scenario.name, keyAxisLabel("amplitude |" + s.keys[0] + "|", s.keys[0]), metric, ss);
    if (svg.empty()) continue;
    writeText(fs::path(s.out_dir) / file, svg);
    md += "![" + std::string(metric) + "](" + file + ")\n\n";
  }
  return md;
}

}  // namespace

namespace {

// The runs' controllers, one per label, in the order they first appear.
std::vector<const ChildRun*> firstRunPerLabel(const std::vector<ChildRun>& runs) {
  std::vector<const ChildRun*> out;
  for (const auto& r : runs)
    if (std::none_of(out.begin(), out.end(), [&](const ChildRun* o) { return o->label == r.label; })) out.push_back(&r);
  return out;
}

}  // namespace

std::string configurationMarkdown(const std::vector<ChildRun>& runs) {
  std::string md = "Configuration of each controller:\n\n| controller | plugin | configuration |\n|---|---|---|\n";
  for (const ChildRun* r : firstRunPerLabel(runs))
    md += "| " + r->label + " | " + r->controller + " | " + r->configuration + " |\n";
  return md + "\n";
}

std::string configurationText(const std::vector<ChildRun>& runs) {
  std::string text = "configuration:\n";
  for (const ChildRun* r : firstRunPerLabel(runs)) {
    char line[64];
    std::snprintf(line, sizeof line, "  %-16s ", r->label.c_str());
    text += line + r->controller + ": " + r->configuration + "\n";
  }
  return text;
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

void writeCompareReport(const CompareResult& c) {
  std::vector<LogTable> logs;
  for (const auto& run : c.runs) logs.push_back(readLogTable(run.dir));
  const std::string md = compareMarkdown(c) + walkingMarkdown(c.runs) + comPlots(c, logs) + gainPlots(c, logs) + forcePlot(c, logs);
  writeText(fs::path(c.out_dir) / "compare.md", md);
  writeText(fs::path(c.out_dir) / "compare.csv", compareCsv(c));
  if (anyWalks(c.runs)) writeText(fs::path(c.out_dir) / "walking.csv", walkingCsv(c.runs));
}

void writeSweepReport(const SweepResult& s) {
  writeText(fs::path(s.out_dir) / "sweep.csv", sweepCsv(s));
  std::vector<std::string> rows;
  for (std::size_t i = 0; i < s.runs.size(); ++i) rows.push_back(s.runs[i].label + " " + s.point_name[s.point_of[i]]);
  writeText(fs::path(s.out_dir) / "sweep.md", sweepMarkdown(s) + walkingMarkdown(s.runs, rows) + sweepPlots(s));
  if (anyWalks(s.runs)) writeText(fs::path(s.out_dir) / "walking.csv", walkingCsv(s.runs));
}

}  // namespace pb::host
