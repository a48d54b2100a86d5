#include "pushbench/host/util/format.hpp"

#include <cmath>
#include <cstdio>

namespace pb::host {

std::string formatNumber(double v, const char* spec) {
  char b[64];
  std::snprintf(b, sizeof b, spec, v);
  return b;
}

std::string formatOrNa(double v, const char* spec) { return std::isfinite(v) ? formatNumber(v, spec) : "n/a"; }

std::string formatWithUnit(double v, const std::string& unit, const char* spec) {
  return std::isfinite(v) ? formatNumber(v, spec) + " " + unit : "n/a";
}

std::pair<std::string, std::string> formatDistinct(double a, double b) {
  for (const char* spec : {"%.3f", "%.4f", "%.5f", "%.6f"}) {
    std::pair<std::string, std::string> s{formatNumber(a, spec), formatNumber(b, spec)};
    if (s.first != s.second || a == b) return s;
  }
  return {formatNumber(a), formatNumber(b)};
}

std::string formatClock(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%02ld:%02ld", t / 60, t % 60);
  return b;
}

}  // namespace pb::host
