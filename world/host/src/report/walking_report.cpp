// Walking columns of the reports (walking_report.hpp).
#include "pushbench/host/report/walking_report.hpp"

#include <algorithm>
#include <cstdio>

#include "pushbench/host/util/format.hpp"
#include "pushbench/host/report/reports.hpp"

namespace pb::host {

namespace {

std::string count(int v) { return v < 0 ? "n/a" : std::to_string(v); }

std::string verdict(const WalkingMetrics& w) { return w.completed ? "completed" : "not completed"; }

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : sep) + e;
  return s;
}

// "steps landed / swings planned"; the plan's count is known once it reaches the final stand.
std::string steps(const WalkingMetrics& w) {
  if (w.steps_completed < 0 && w.swings_planned < 0) return "n/a";
  return count(w.steps_completed) + "/" + count(w.swings_planned);
}

constexpr const char* kHeader =
    "| run | walk | steps landed/planned | swings ended | placement max [m] | slip max [m] | CoM IAE [m s] |"
    " CoM err max [m] | final CoM err [m] | failed checks | unchecked |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|\n";

// The walking cells of one run (n/a cells when it does not walk).
std::string walkingCells(const RunResult& r) {
  const WalkingMetrics& w = r.walking;
  if (!w.available) return " n/a | n/a | n/a | n/a | n/a | n/a | n/a | n/a | | |";
  return " " + verdict(w) + " | " + steps(w) + " | " + count(w.swings_ended) + " | " + formatOrNa(w.placement_error_max) +
         " | " + formatOrNa(w.slip_max) + " | " + formatOrNa(w.com_iae) + " | " + formatOrNa(w.com_error_max) + " | " +
         formatOrNa(w.final_com_error) + " | " + joined(w.failed_checks, ", ") + " | " + joined(w.unchecked, ", ") + " |";
}

}  // namespace

bool anyWalks(const std::vector<ChildRun>& runs) {
  return std::any_of(runs.begin(), runs.end(), [](const ChildRun& r) { return r.result.walking.available; });
}

std::string walkingMarkdown(const std::vector<ChildRun>& runs, const std::vector<std::string>& rows) {
  if (!anyWalks(runs)) return "";
  const WalkingTolerances tol;
  std::string md = "## Walking\n\nFrom the true feet and CoM against the controller's plan (docs/cli.md \"walking\"); a walk "
                   "is completed when it reaches the final stance with every foot within " +
                   formatOrNa(tol.placement) + " m of its footstep, stance slip <= " + formatOrNa(tol.slip) +
                   " m and the final CoM within " + formatOrNa(tol.final_com) + " m of its reference.\n\n";
  md += kHeader;
  for (std::size_t i = 0; i < runs.size(); ++i)
    md += "| " + (i < rows.size() ? rows[i] : runs[i].label) + " |" + walkingCells(runs[i].result) + "\n";
  return md + "\n";
}

std::string walkingCsv(const std::vector<ChildRun>& runs) {
  if (!anyWalks(runs)) return "";
  auto exact = [](double v) { return formatOrNa(v, "%.17g"); };
  std::string csv =
      "controller,dir,walk_completed,steps_completed,swings_planned,swings_ended,placement_error_max,slip_max,com_iae,"
      "com_error_max,final_com_error,failed_checks,unchecked\n";
  for (const auto& run : runs) {
    const WalkingMetrics& w = run.result.walking;
    csv += csvCell(run.label) + "," + csvCell(run.dir) + "," + (w.available ? (w.completed ? "true" : "false") : "n/a") + "," +
           count(w.steps_completed) + "," + count(w.swings_planned) + "," + count(w.swings_ended) + "," +
           exact(w.placement_error_max) + "," + exact(w.slip_max) + "," + exact(w.com_iae) + "," + exact(w.com_error_max) + "," +
           exact(w.final_com_error) + "," + csvCell(joined(w.failed_checks, " ")) + "," + csvCell(joined(w.unchecked, " ")) + "\n";
  }
  return csv;
}

std::string walkingText(const std::vector<ChildRun>& runs) {
  if (!anyWalks(runs)) return "";
  char line[512];
  std::snprintf(line, sizeof line, "%-16s %-13s %7s %10s %10s %10s %10s  %s\n", "controller", "walk", "steps", "place[m]",
                "slip[m]", "IAE[m s]", "finCoM[m]", "failed checks");
  std::string s = line;
  for (const auto& run : runs) {
    const WalkingMetrics& w = run.result.walking;
    if (!w.available) continue;
    std::snprintf(line, sizeof line, "%-16s %-13s %7s %10s %10s %10s %10s  %s\n", run.label.c_str(), verdict(w).c_str(),
                  steps(w).c_str(), formatOrNa(w.placement_error_max).c_str(), formatOrNa(w.slip_max).c_str(),
                  formatOrNa(w.com_iae).c_str(), formatOrNa(w.final_com_error).c_str(), joined(w.failed_checks, ",").c_str());
    s += line;
  }
  return s;
}

}  // namespace pb::host
