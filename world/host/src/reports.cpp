#include "pushbench/host/reports.hpp"

#include <pushbench/telemetry_names.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "pushbench/host/format.hpp"
#include "pushbench/host/log_table.hpp"
#include "pushbench/host/run_folder.hpp"
#include "pushbench/host/svg_plot.hpp"
#include "pushbench/host/walking_report.hpp"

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
  return md + "\n";
}

std::string compareCsv(const CompareResult& c) {
  std::string csv = "controller,outcome,end_time,iae,d_max_com,peak_com_deviation,settling_time,com_error_rms,tick_median_us,tick_p99_us,clamps,reason\n";
  for (const auto& run : c.runs) {
    const RunResult& r = run.result;
    csv += csvCell(run.label) + "," + r.outcome + "," + exact(r.end_time) + "," + exact(r.metrics.iae) + "," +
           exact(r.metrics.d_max) + "," + exact(r.metrics.peak_deviation) + "," + exact(r.metrics.settling_time) + "," +
           exact(r.metrics.com_error_rms) + "," + exact(r.tick_median_us) + "," + exact(r.tick_p99_us) + "," +
           std::to_string(r.clampsTotal()) + "," + csvCell(r.reason) + "\n";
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

// CoM per axis, every controller (dashed: its com.des if published).
std::string comPlots(const CompareResult& c, const std::vector<LogTable>& logs) {
  std::string md;
  const std::pair<const char*, const char*> axes[] = {{"y", PB_TM_COM_DES_Y}, {"x", PB_TM_COM_DES_X}, {"z", PB_TM_COM_DES_Z}};
  for (const auto& [axis, des] : axes) {
    std::vector<Series> ss;
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      const auto* t = logs[i].column("time");
      const auto* v = logs[i].column(std::string("com.") + axis);
      if (t && v) ss.push_back({c.runs[i].label, *t, *v, false});
      const auto* d = logs[i].column(std::string("tm.") + des);
      if (t && d) ss.push_back({c.runs[i].label + " desired", *t, *d, true});
    }
    md += plotFile(c, std::string("com_") + axis + ".svg", "CoM " + std::string(axis),
                   svgPlot("CoM " + std::string(axis) + " - " + c.scenario.name, "time [s]", std::string("CoM ") + axis + " [m]",
                           ss, pushWindows(c)));
  }
  return md;
}

// Every gain channel of each controller that publishes any.
std::string gainPlots(const CompareResult& c, const std::vector<LogTable>& logs) {
  std::string md;
  const std::string prefix = std::string("tm.") + PB_TM_GAIN_PREFIX;
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    std::vector<Series> ss;
    const auto* t = logs[i].column("time");
    for (std::size_t k = 0; t && k < logs[i].header.size(); ++k)
      if (logs[i].header[k].rfind(prefix, 0) == 0) ss.push_back({logs[i].header[k].substr(3), *t, logs[i].columns[k], false});
    if (ss.empty()) continue;
    md += plotFile(c, "gains_" + c.runs[i].label + ".svg", "gains " + c.runs[i].label,
                   svgPlot("gains - " + c.runs[i].label, "time [s]", "gain", ss, pushWindows(c)));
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
  const std::pair<const char*, const char*> axes[] = {{"x", PB_TM_EST_FORCE_X}, {"y", PB_TM_EST_FORCE_Y}, {"z", PB_TM_EST_FORCE_Z}};
  for (const auto& [axis, est] : axes) {
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      const auto* t = logs[i].column("time");
      if (!t) continue;
      std::vector<double> sum(t->size(), 0.0);
      const bool any = trueForce(logs[i], axis, sum);
      if (const auto* e = logs[i].column(std::string("tm.") + est)) {
        ss.push_back({c.runs[i].label + " est " + axis, *t, *e, false});
        any_estimate = true;
      }
      if (any && i == 0) ss.push_back({std::string("true ") + axis, *t, sum, true});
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
  md += "\n| controller | run |";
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
  for (const auto& [file, metric] : plots) {
    const bool end_time = std::string(file) == "sweep_end_time.svg";
    std::vector<Series> ss;
    for (const auto& b : s.best) {
      std::vector<std::pair<double, double>> pts;
      for (const std::size_t i : b.run_of) {
        const RunResult& r = s.runs[i].result;
        pts.push_back({s.amplitude[s.point_of[i]], end_time ? r.end_time : r.metrics.peak_deviation});
      }
      std::sort(pts.begin(), pts.end());
      Series series{b.at.empty() ? b.label : b.label + " " + b.at, {}, {}, false, true};
      for (const auto& p : pts) {
        series.x.push_back(p.first);
        series.y.push_back(p.second);
      }
      ss.push_back(series);
    }
    const std::string svg = svgPlot(std::string(metric) + " - " + s.scenario.name, "amplitude |" + s.keys[0] + "|", metric, ss);
    if (svg.empty()) continue;
    writeText(fs::path(s.out_dir) / file, svg);
    md += "![" + std::string(metric) + "](" + file + ")\n\n";
  }
  return md;
}

}  // namespace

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
