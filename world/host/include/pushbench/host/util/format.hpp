// Number formatting for messages, tables and reports: one printf-style helper
// so every place that prints a number agrees on how.
#pragma once

#include <string>
#include <utility>

namespace pb::host {

// printf of one double with `spec` (e.g. "%.3f", "%.17g"; %.17g round-trips exactly).
std::string formatNumber(double v, const char* spec = "%.17g");
// Same, but "n/a" for a non-finite value (tables: a metric that is not available).
std::string formatOrNa(double v, const char* spec = "%.4g");
// The value and its unit ("0.0123 m s"), or "n/a" alone: no unit after a number that is not there.
std::string formatWithUnit(double v, const std::string& unit, const char* spec = "%.4g");
// "%.3f" of both, with more decimals (up to 17 significant digits) until they
// read differently, so "a < b" never prints as "0.500 < 0.500".
std::pair<std::string, std::string> formatDistinct(double a, double b);
// A duration [s] as a clock, "mm:ss" or "h:mm:ss" (progress lines); "--:--" for a negative or
// non-finite one (not known yet).
std::string formatClock(double seconds);

}  // namespace pb::host
