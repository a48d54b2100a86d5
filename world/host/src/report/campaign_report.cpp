// The files a campaign leaves in its folder (docs/campaigns.md "Results"):
// campaign.csv (one row per run), campaign.md (survival with Wilson intervals,
// survival per magnitude bin, paired comparisons), survival_magnitude.svg,
// survival_direction.svg (polar), iae_cdf.svg.
#include "pushbench/host/report/campaign_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "pushbench/host/batch/campaign_stats.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/report/reports.hpp"
#include "pushbench/host/report/plot_style.hpp"
#include "pushbench/host/report/svg_plot.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  if (!out) throw HostError(p.string() + ": cannot write");
  out << text;
}

std::string num(double v) { return std::isfinite(v) ? formatNumber(v, "%.6g") : ""; }
std::string pct(double v) { return formatNumber(100 * v, "%.1f") + " %"; }

bool survived(const CampaignRun& r) { return r.outcome == outcome::kCompleted; }

const CampaignRun* runOf(const Campaign& c, std::size_t sample, std::size_t controller) {
  return &c.runs[sample * c.spec.controllers.size() + controller];
}

// Magnitude bins: each distinct value when there are few (a grid), else 10 equal bins.
struct Bins {
  std::vector<double> lo, hi, centre;
  std::size_t of(double m) const {
    for (std::size_t i = 0; i < lo.size(); ++i)
      if (m >= lo[i] && (m < hi[i] || i + 1 == lo.size())) return i;
    return lo.size();
  }
};

Bins magnitudeBins(const Campaign& c) {
  Bins b;
  std::set<double> distinct;
  for (const auto& s : c.samples)
    if (std::isfinite(s.magnitude)) distinct.insert(s.magnitude);
  if (distinct.empty()) return b;
  if (distinct.size() <= 12) {
    for (double v : distinct) {
      b.lo.push_back(v);
      b.hi.push_back(std::nextafter(v, INFINITY));
      b.centre.push_back(v);
    }
    return b;
  }
  const double lo = *distinct.begin(), hi = *distinct.rbegin(), w = (hi - lo) / 10;
  for (int i = 0; i < 10; ++i) {
    b.lo.push_back(lo + i * w);
    b.hi.push_back(lo + (i + 1) * w);
    b.centre.push_back(lo + (i + 0.5) * w);
  }
  return b;
}

std::string csv(const Campaign& c) {
  std::ostringstream o;
  o << "run,sample,repetition,hash,controller";
  for (const auto& k : c.axis_keys) o << "," << csvCell(k);
  o << ",magnitude,direction_deg,outcome,end_time,fall_time,iae,d_max,peak_deviation,settling_time,com_error_rms,reason\n";
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const CampaignRun& r = c.runs[i];
    const CampaignSample& s = c.samples[r.sample];
    const auto& m = r.result.metrics;
    o << i << "," << s.index << "," << s.repetition << "," << r.hash << "," << c.spec.controllers[r.controller].label;
    for (const auto& v : s.values) o << "," << csvCell(v);
    o << "," << num(s.magnitude) << "," << num(s.direction_deg) << "," << r.outcome << "," << num(r.result.end_time)
      << "," << num(r.result.fall_time) << "," << num(m.iae) << "," << num(m.d_max) << "," << num(m.peak_deviation)
      << "," << num(m.settling_time) << "," << num(m.com_error_rms) << "," << csvCell(r.result.reason) << "\n";
  }
  return o.str();
}

// Polar plot: survival rate (radius 0..1) per direction sector, one closed line per controller in its
// colour. Lines that coincide (two controllers surviving every push of a sector) stay visible: each
// later controller is drawn thinner and dashed over the wider earlier ones, with a marker per sector.
std::string polarSvg(const std::string& title, const std::vector<std::string>& labels,
                     const std::vector<std::vector<double>>& rate, int sectors) {
  const Palette palette(labels);
  const double cx = 270, cy = 260, R = 180;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"700\" height=\"540\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << cx << "\" y=\"24\" text-anchor=\"middle\" font-size=\"14\">" << title << "</text>\n";
  for (int ring = 1; ring <= 4; ++ring)
    o << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << R * ring / 4 << "\" fill=\"none\" stroke=\"#ccc\"/>\n"
      << "<text x=\"" << cx + 3 << "\" y=\"" << cy - R * ring / 4 - 2 << "\" fill=\"#888\">" << ring * 25 << " %</text>\n";
  for (int deg = 0; deg < 360; deg += 45) {
    const double a = deg * M_PI / 180;
    // World x to the right, y up: the direction a push acts in, seen from above.
    o << "<line x1=\"" << cx << "\" y1=\"" << cy << "\" x2=\"" << cx + R * std::cos(a) << "\" y2=\"" << cy - R * std::sin(a)
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << cx + (R + 16) * std::cos(a) << "\" y=\"" << cy - (R + 16) * std::sin(a) + 4
      << "\" text-anchor=\"middle\">" << deg << "°</text>\n";
  }
  const char* const kDashes[] = {"", "10 5", "3 3", "10 3 3 3"};
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const std::string color = palette.color(labels[k]);
    const double width = std::max(1.5, 6.0 - 2.0 * static_cast<double>(k));
    const std::string dash = k ? std::string(" stroke-dasharray=\"") + kDashes[k % 4 ? k % 4 : 1] + "\"" : "";
    std::ostringstream pts, dots;
    for (int s = 0; s < sectors; ++s) {
      const double v = std::isfinite(rate[k][static_cast<std::size_t>(s)]) ? rate[k][static_cast<std::size_t>(s)] : 0.0;
      const double a = (s + 0.5) * 2 * M_PI / sectors;
      const std::string x = formatNumber(cx + R * v * std::cos(a), "%.1f"), y = formatNumber(cy - R * v * std::sin(a), "%.1f");
      pts << x << "," << y << " ";
      dots << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << std::max(2.0, width / 2 + 1) << "\" fill=\"" << color
           << "\"/>\n";
    }
    o << "<polygon fill=\"none\" stroke=\"" << color << "\" stroke-width=\"" << width << "\" stroke-opacity=\"0.85\"" << dash
      << " points=\"" << pts.str() << "\"/>\n" << dots.str();
    // Legend: the line as drawn, then the label.
    const double ly = 60 + 20 * static_cast<double>(k);
    o << "<line x1=\"490\" y1=\"" << ly - 4 << "\" x2=\"520\" y2=\"" << ly - 4 << "\" stroke=\"" << color << "\" stroke-width=\""
      << width << "\"" << dash << "/>\n<text x=\"528\" y=\"" << ly << "\">" << labels[k] << "</text>\n";
  }
  o << "<text x=\"" << cx << "\" y=\"" << cy + R + 44 << "\" text-anchor=\"middle\" fill=\"#555\">survival rate per " << 360 / sectors
    << "° sector of push direction</text>\n<text x=\"" << cx << "\" y=\"" << cy + R + 62
    << "\" text-anchor=\"middle\" fill=\"#555\">(world xy seen from above: 0° = +x forward, 90° = +y left)</text>\n</svg>\n";
  return o.str();
}

}  // namespace

CampaignSummary summarizeCampaign(const Campaign& c) {
  CampaignSummary S;
  const std::size_t nc = c.spec.controllers.size();
  const Bins bins = magnitudeBins(c);
  S.bin_centre = bins.centre;
  for (std::size_t k = 0; k < nc; ++k) {
    CampaignSummary::Controller s;
    s.label = c.spec.controllers[k].label;
    s.bin_runs.assign(bins.lo.size(), 0);
    s.bin_survived.assign(bins.lo.size(), 0);
    for (std::size_t i = 0; i < c.samples.size(); ++i) {
      const CampaignRun& r = *runOf(c, i, k);
      ++s.runs;
      if (survived(r)) ++s.survived;
      if (r.outcome == outcome::kFell) ++s.fell;
      if (r.outcome != outcome::kFell && !survived(r)) ++s.failed;
      if (survived(r) && std::isfinite(r.result.metrics.iae)) s.iae.push_back(r.result.metrics.iae);
      const std::size_t b = std::isfinite(c.samples[i].magnitude) ? bins.of(c.samples[i].magnitude) : bins.lo.size();
      if (b < bins.lo.size()) {
        ++s.bin_runs[b];
        if (survived(r)) ++s.bin_survived[b];
      }
    }
    std::sort(s.iae.begin(), s.iae.end());
    S.controllers.push_back(s);
  }
  for (std::size_t k = 1; k < nc; ++k) {
    CampaignSummary::Pair p;
    p.a = c.spec.controllers[0].label;
    p.b = c.spec.controllers[k].label;
    std::vector<double> ia, ib;
    for (std::size_t i = 0; i < c.samples.size(); ++i) {
      const CampaignRun &ra = *runOf(c, i, 0), &rb = *runOf(c, i, k);
      if (survived(ra) && !survived(rb)) ++p.only_a;
      if (!survived(ra) && survived(rb)) ++p.only_b;
      if (survived(ra) && survived(rb)) {
        ++p.both;
        const double a = ra.result.metrics.iae, b = rb.result.metrics.iae;
        if (std::isfinite(a) && std::isfinite(b)) {
          if (b < a) ++p.b_lower_iae;
          if (b > a) ++p.a_lower_iae;
          ia.push_back(a);
          ib.push_back(b);
        }
      }
    }
    p.survival_p = signTestP(p.only_a, p.only_b);
    p.iae_p = signTestP(p.a_lower_iae, p.b_lower_iae);
    p.iae_ratio = bootstrapRatio(ia, ib, 2000, c.spec.seed);
    S.pairs.push_back(p);
  }
  return S;
}

namespace {

std::string campaignMarkdown(const Campaign& c, const CampaignSummary& S, const std::vector<std::string>& plots) {
  std::ostringstream md;
  md << "# Campaign " << fs::path(c.spec.file).stem().string() << "\n\n";
  if (!c.spec.description.empty()) md << c.spec.description << "\n\n";
  md << "Base scenario `" << fs::path(c.spec.scenario).filename().string() << "`, " << c.samples.size() << " samples x "
     << c.spec.controllers.size() << " controllers = " << c.runs.size() << " runs";
  if (!c.spec.random.empty()) md << " (random seed " << c.spec.seed << ")";
  md << ". Survival = the run completed (no fall, no failure, no timeout); 95 % Wilson intervals.\n\n";
  md << "| controller | runs | survived | rate | 95 % CI | fell | failed/timeout | median IAE [m s] |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : S.controllers) {
    const auto ci = wilsonInterval(s.survived, s.runs);
    const double med = s.iae.empty() ? NAN : s.iae[s.iae.size() / 2];
    md << "| " << s.label << " | " << s.runs << " | " << s.survived << " | " << pct(s.runs ? double(s.survived) / s.runs : NAN)
       << " | [" << pct(ci.first) << ", " << pct(ci.second) << "] | " << s.fell << " | " << s.failed << " | "
       << formatOrNa(med) << " |\n";
  }
  if (!S.bin_centre.empty()) {
    md << "\n## Survival against magnitude (`" << c.spec.magnitude_key << "`)\n\n| magnitude |";
    for (const auto& s : S.controllers) md << " " << s.label << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < S.controllers.size(); ++k) md << "---|";
    md << "\n";
    for (std::size_t b = 0; b < S.bin_centre.size(); ++b) {
      md << "| " << formatNumber(S.bin_centre[b], "%.4g") << " |";
      for (const auto& s : S.controllers) {
        const auto ci = wilsonInterval(s.bin_survived[b], s.bin_runs[b]);
        md << " " << s.bin_survived[b] << "/" << s.bin_runs[b] << " [" << pct(ci.first) << ", " << pct(ci.second) << "] |";
      }
      md << "\n";
    }
  }
  for (const auto& p : S.pairs) {
    md << "\n## Paired: " << p.b << " against " << p.a << " (same samples)\n\n"
       << "- survival: both " << p.both << ", only " << p.a << " " << p.only_a << ", only " << p.b << " " << p.only_b
       << "; sign test on the discordant pairs p = " << formatNumber(p.survival_p, "%.3g") << "\n"
       << "- IAE where both survived: " << p.b << " lower in " << p.b_lower_iae << ", higher in " << p.a_lower_iae
       << " (sign test p = " << formatNumber(p.iae_p, "%.3g") << "); geometric-mean ratio IAE(" << p.b << ")/IAE(" << p.a
       << ") = " << formatOrNa(p.iae_ratio.ratio) << ", 95 % bootstrap CI [" << formatOrNa(p.iae_ratio.lo) << ", "
       << formatOrNa(p.iae_ratio.hi) << "] over " << p.iae_ratio.pairs << " pairs\n";
  }
  md << "\nFiles: campaign.csv (one row per run)";
  for (const auto& p : plots) md << ", " << p;
  md << "; run folders runs/<controller>/<hash>/.\n";
  for (const auto& p : plots) md << "\n![" << p.substr(0, p.size() - 4) << "](" << p << ")\n";
  return md.str();
}

std::vector<std::string> labelsOf(const CampaignSummary& S) {
  std::vector<std::string> labels;
  for (const auto& s : S.controllers) labels.push_back(s.label);
  return labels;
}

// Survival against magnitude, with the interval as dashed lines of the same controller; true if written.
bool writeSurvivalMagnitudePlot(const fs::path& out, const Campaign& c, const CampaignSummary& S) {
  std::vector<Series> surv;
  const Palette palette(labelsOf(S));
  for (const auto& s : S.controllers) {
    Series rate, lo, hi;
    rate.label = s.label;
    rate.markers = true;
    lo.dashed = hi.dashed = true;
    rate.color = lo.color = hi.color = palette.color(s.label);
    for (std::size_t b = 0; b < S.bin_centre.size(); ++b) {
      if (s.bin_runs[b] == 0) continue;
      const auto ci = wilsonInterval(s.bin_survived[b], s.bin_runs[b]);
      rate.x.push_back(S.bin_centre[b]);
      rate.y.push_back(double(s.bin_survived[b]) / s.bin_runs[b]);
      lo.x.push_back(S.bin_centre[b]);
      lo.y.push_back(ci.first);
      hi.x.push_back(S.bin_centre[b]);
      hi.y.push_back(ci.second);
    }
    hi.label = s.label + " 95 % CI (upper)";
    lo.label = s.label + " 95 % CI (lower)";
    surv.insert(surv.end(), {rate, lo, hi});
  }
  const std::string sm = svgPlot("Survival rate against push magnitude", keyAxisLabel(c.spec.magnitude_key, c.spec.magnitude_key),
                                 "survival rate", surv, {}, PlotRange{0.0, 1.0});
  if (!sm.empty()) writeText(out / "survival_magnitude.svg", sm);
  return !sm.empty();
}

// Survival per direction sector, when the magnitude axis is a planar force; true if written.
bool writeSurvivalDirectionPlot(const fs::path& out, const Campaign& c) {
  constexpr int kSectors = 12;
  bool any_direction = false;
  std::vector<std::string> labels;
  std::vector<std::vector<double>> rate;
  for (std::size_t k = 0; k < c.spec.controllers.size(); ++k) {
    std::vector<long> n(kSectors, 0), ok(kSectors, 0);
    for (std::size_t i = 0; i < c.samples.size(); ++i) {
      const double d = c.samples[i].direction_deg;
      if (!std::isfinite(d)) continue;
      any_direction = true;
      const int s = std::min(kSectors - 1, static_cast<int>(d / (360.0 / kSectors)));
      ++n[static_cast<std::size_t>(s)];
      if (survived(*runOf(c, i, k))) ++ok[static_cast<std::size_t>(s)];
    }
    labels.push_back(c.spec.controllers[k].label);
    rate.emplace_back();
    for (int s = 0; s < kSectors; ++s) rate.back().push_back(n[s] ? double(ok[s]) / n[s] : NAN);
  }
  if (any_direction) writeText(out / "survival_direction.svg", polarSvg("Survival per push direction", labels, rate, kSectors));
  return any_direction;
}

// IAE distribution of the runs that survived: the empirical CDF per controller, a step function from 0
// (below the smallest IAE) to 1, on a y axis of [0, 1]; true if written.
bool writeIaeCdfPlot(const fs::path& out, const CampaignSummary& S) {
  std::vector<Series> cdf;
  const Palette palette(labelsOf(S));
  for (const auto& s : S.controllers) {
    Series e;
    e.label = s.label + " (" + std::to_string(s.iae.size()) + " runs)";
    e.color = palette.color(s.label);
    e.steps = true;
    if (!s.iae.empty()) {
      e.x.push_back(s.iae[0]);
      e.y.push_back(0.0);
    }
    for (std::size_t i = 0; i < s.iae.size(); ++i) {
      e.x.push_back(s.iae[i]);
      e.y.push_back(double(i + 1) / s.iae.size());
    }
    cdf.push_back(e);
  }
  const std::string ic = svgPlot("IAE of the runs that survived (empirical CDF)", "IAE [m s]", "fraction of runs", cdf, {},
                                 PlotRange{0.0, 1.0});
  if (!ic.empty()) writeText(out / "iae_cdf.svg", ic);
  return !ic.empty();
}

}  // namespace

void writeCampaignReport(const Campaign& c) {
  const fs::path out(c.out_dir);
  fs::create_directories(out);
  writeText(out / "campaign.csv", csv(c));
  const CampaignSummary S = summarizeCampaign(c);
  // The plots first, so that campaign.md lists only those written (and a rerun drops a stale one).
  std::vector<std::string> plots;
  const std::pair<const char*, bool> written[] = {{"survival_magnitude.svg", writeSurvivalMagnitudePlot(out, c, S)},
                                                  {"survival_direction.svg", writeSurvivalDirectionPlot(out, c)},
                                                  {"iae_cdf.svg", writeIaeCdfPlot(out, S)}};
  for (const auto& [file, ok] : written) {
    if (ok) {
      plots.push_back(file);
    } else {
      std::error_code ec;
      fs::remove(out / file, ec);
    }
  }
  writeText(out / "campaign.md", campaignMarkdown(c, S, plots));
}

}  // namespace pb::host
