#include "pushbench/host/report/svg_plot.hpp"

#include "pushbench/host/util/format.hpp"
#include "pushbench/host/report/plot_style.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pb::host {

namespace {

const char* kBandColor = "#ff00ff";  // the push colour of the viewer too

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string num(double v) { return formatNumber(v, "%.6g"); }

// "Nice" tick step (1, 2 or 5 x 10^k) giving about n ticks over [lo, hi].
double tickStep(double lo, double hi, int n) {
  const double raw = (hi - lo) / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

}  // namespace

std::vector<std::size_t> reducePoints(const Series& s, double x0, double x1, int columns) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  std::vector<std::size_t> keep;
  if (n <= 4 * static_cast<std::size_t>(std::max(1, columns)) || !(x1 > x0)) {
    keep.resize(n);
    for (std::size_t i = 0; i < n; ++i) keep[i] = i;
    return keep;
  }
  const double scale = columns / (x1 - x0);
  long col = 0;
  std::size_t first = 0, lo = 0, hi = 0, last = 0;
  bool open = false;
  auto flush = [&]() {
    if (!open) return;
    std::size_t b[4] = {first, lo, hi, last};
    std::sort(b, b + 4);
    for (int k = 0; k < 4; ++k)
      if (k == 0 || b[k] != b[k - 1]) keep.push_back(b[k]);
    open = false;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      keep.push_back(i);  // a gap
      continue;
    }
    const long c = static_cast<long>(std::floor((s.x[i] - x0) * scale));
    if (!open || c != col) {
      flush();
      col = c;
      first = lo = hi = last = i;
      open = true;
      continue;
    }
    if (s.y[i] < s.y[lo]) lo = i;
    if (s.y[i] > s.y[hi]) hi = i;
    last = i;
  }
  flush();
  return keep;
}

namespace {

// The canvas (pixels) and the data range it shows.
struct Canvas {
  static constexpr int kLegendRows = 18;  // legend entries per column
  double L = 80, T = 40, B = 50, R = 200, W = 900, H = 420;  // margins and size
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  double px(double x) const { return L + (x - x0) / (x1 - x0) * (W - L - R); }
  double py(double y) const { return H - B - (y - y0) / (y1 - y0) * (H - T - B); }
  // Where legend entry k goes: columns of kLegendRows entries.
  void legendAt(std::size_t k, double& lx, double& ly) const {
    lx = W - R + 12 + 200.0 * static_cast<double>(k / kLegendRows);
    ly = T + 14 + 18 * static_cast<double>(k % kLegendRows);
  }
};

// The finite data range of every series, padded by 5 % (a given end is kept as it is); false if there is no
// finite point.
bool fitRange(const std::vector<Series>& series, const PlotRange& range, Canvas& c) {
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        c.x0 = std::min(c.x0, s.x[i]);
        c.x1 = std::max(c.x1, s.x[i]);
        c.y0 = std::min(c.y0, s.y[i]);
        c.y1 = std::max(c.y1, s.y[i]);
      }
  if (!std::isfinite(c.x0)) return false;
  if (c.x1 - c.x0 < 1e-12) c.x1 = c.x0 + 1;
  if (c.y1 - c.y0 < 1e-12 * std::max(1.0, std::abs(c.y0))) {
    const double pad = std::max(1e-6, 0.05 * std::abs(c.y0));
    c.y0 -= pad;
    c.y1 += pad;
  } else {
    const double pad = 0.05 * (c.y1 - c.y0);
    c.y0 -= pad;
    c.y1 += pad;
  }
  if (std::isfinite(range.y0)) c.y0 = range.y0;
  if (std::isfinite(range.y1)) c.y1 = range.y1;
  if (!(c.y1 > c.y0)) c.y1 = c.y0 + 1;
  return true;
}

// Shaded intervals, drawn first (behind the grid and the series); true if any is visible.
bool drawBands(const std::vector<Band>& bands, const Canvas& c, std::string& o) {
  bool any = false;
  for (const Band& b : bands) {
    const double a = std::max(b.x0, c.x0), e = std::min(b.x1, c.x1);
    if (!(e > a)) continue;
    any = true;
    o += "<rect x=\"" + num(c.px(a)) + "\" y=\"" + num(c.T) + "\" width=\"" + num(std::max(1.0, c.px(e) - c.px(a))) +
         "\" height=\"" + num(c.H - c.T - c.B) + "\" fill=\"" + kBandColor + "\" fill-opacity=\"0.12\"/>\n";
  }
  return any;
}

// Grid lines with tick labels, the plot frame and the axis labels.
void drawAxes(const std::string& x_label, const std::string& y_label, const Canvas& c, std::string& o) {
  const double L = c.L, T = c.T, B = c.B, R = c.R, W = c.W, H = c.H;
  const double sx = tickStep(c.x0, c.x1, 8), sy = tickStep(c.y0, c.y1, 6);
  for (double x = std::ceil(c.x0 / sx) * sx; x <= c.x1 + 1e-9 * sx; x += sx) {
    o += "<line x1=\"" + num(c.px(x)) + "\" y1=\"" + num(T) + "\" x2=\"" + num(c.px(x)) + "\" y2=\"" + num(H - B) +
         "\" stroke=\"#e0e0e0\"/>\n<text x=\"" + num(c.px(x)) + "\" y=\"" + num(H - B + 16) + "\" text-anchor=\"middle\">" +
         num(std::abs(x) < 1e-12 * sx ? 0.0 : x) + "</text>\n";
  }
  for (double y = std::ceil(c.y0 / sy) * sy; y <= c.y1 + 1e-9 * sy; y += sy) {
    o += "<line x1=\"" + num(L) + "\" y1=\"" + num(c.py(y)) + "\" x2=\"" + num(W - R) + "\" y2=\"" + num(c.py(y)) +
         "\" stroke=\"#e0e0e0\"/>\n<text x=\"" + num(L - 6) + "\" y=\"" + num(c.py(y) + 4) + "\" text-anchor=\"end\">" +
         num(std::abs(y) < 1e-12 * sy ? 0.0 : y) + "</text>\n";
  }
  o += "<rect x=\"" + num(L) + "\" y=\"" + num(T) + "\" width=\"" + num(W - L - R) + "\" height=\"" + num(H - T - B) +
       "\" fill=\"none\" stroke=\"black\"/>\n";
  o += "<text x=\"" + num((L + W - R) / 2) + "\" y=\"" + num(H - 10) + "\" text-anchor=\"middle\">" + esc(x_label) + "</text>\n";
  o += "<text x=\"16\" y=\"" + num((T + H - B) / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " +
       num((T + H - B) / 2) + ")\">" + esc(y_label) + "</text>\n";
}

// Series k: its polylines (broken at non-finite points), markers and legend entry.
void drawSeries(const Series& s, std::size_t k, const Canvas& c, std::string& o) {
  const std::size_t n_colors = paletteColors().size();
  const std::string color = s.color.empty() ? paletteColors()[k % n_colors] : s.color;
  // Past the palette, solid lines become dotted so that no two series look alike.
  const std::string dash = !s.dash.empty()          ? " stroke-dasharray=\"" + s.dash + "\""
                           : s.dashed                ? " stroke-dasharray=\"6 4\""
                           : s.color.empty() && (k / n_colors) % 2 ? " stroke-dasharray=\"2 2\""
                                                     : "";
  std::string pts, dots;
  double prev_y = NAN;
  auto flush = [&]() {
    if (!pts.empty())
      o += "<polyline fill=\"none\" stroke=\"" + color + "\" stroke-width=\"1.5\"" + dash + " points=\"" + pts + "\"/>\n";
    pts.clear();
  };
  for (std::size_t i : reducePoints(s, c.x0, c.x1, static_cast<int>(c.W - c.L - c.R))) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      prev_y = NAN;
      continue;
    }
    // A step holds the previous level up to this x.
    if (s.steps && !pts.empty() && std::isfinite(prev_y)) pts += num(c.px(s.x[i])) + "," + num(c.py(prev_y)) + " ";
    pts += num(c.px(s.x[i])) + "," + num(c.py(s.y[i])) + " ";
    prev_y = s.y[i];
    if (s.markers)
      dots += "<circle cx=\"" + num(c.px(s.x[i])) + "\" cy=\"" + num(c.py(s.y[i])) + "\" r=\"3\" fill=\"" + color + "\"/>\n";
  }
  flush();
  o += dots;
  double lx, ly;
  c.legendAt(k, lx, ly);
  o += "<line x1=\"" + num(lx) + "\" y1=\"" + num(ly - 4) + "\" x2=\"" + num(lx + 24) + "\" y2=\"" + num(ly - 4) +
       "\" stroke=\"" + color + "\" stroke-width=\"2\"" + dash + "/>\n<text x=\"" + num(lx + 30) + "\" y=\"" + num(ly) +
       "\">" + esc(s.label) + "</text>\n";
}

}  // namespace

std::string svgPlot(const std::string& title, const std::string& x_label, const std::string& y_label,
                    const std::vector<Series>& series, const std::vector<Band>& bands, const PlotRange& range) {
  Canvas c;
  if (!fitRange(series, range, c)) return "";
  // The legend takes as many columns as it needs; the plot area stays the same.
  const int legend_cols = std::max(1, static_cast<int>((series.size() + 1 + Canvas::kLegendRows - 1) / Canvas::kLegendRows));
  c.R = 200.0 * legend_cols;
  c.W = 700 + c.R;
  std::string o = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(c.W) + "\" height=\"" + num(c.H) +
                  "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o += "<text x=\"" + num((c.L + c.W - c.R) / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" + esc(title) +
       "</text>\n";
  const bool any_band = drawBands(bands, c, o);
  drawAxes(x_label, y_label, c, o);
  for (std::size_t k = 0; k < series.size(); ++k) drawSeries(series[k], k, c, o);
  if (any_band) {
    double lx, ly;
    c.legendAt(series.size(), lx, ly);
    o += "<rect x=\"" + num(lx) + "\" y=\"" + num(ly - 10) + "\" width=\"24\" height=\"10\" fill=\"" + kBandColor +
         "\" fill-opacity=\"0.25\"/>\n<text x=\"" + num(lx + 30) + "\" y=\"" + num(ly) + "\">push window</text>\n";
  }
  return o + "</svg>\n";
}

std::string svgStack(const std::vector<std::string>& plots) {
  double width = 0, height = 0;
  std::string body;
  const std::string head = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
  for (const auto& p : plots) {
    if (p.rfind(head, 0) != 0) continue;  // empty (or not ours)
    const double w = std::strtod(p.c_str() + head.size(), nullptr);
    const std::size_t hat = p.find("height=\"");
    const double h = std::strtod(p.c_str() + hat + 8, nullptr);
    // The plot as a nested <svg> placed below the previous ones.
    body += "<svg y=\"" + num(height) + "\"" + p.substr(p.find(' ', 4));
    width = std::max(width, w);
    height += h;
  }
  if (body.empty()) return "";
  return head + num(width) + "\" height=\"" + num(height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n" + body +
         "</svg>\n";
}

}  // namespace pb::host
