#include "pushbench/host/report/plot_style.hpp"

#include <algorithm>
#include <cstdint>
#include <set>

namespace pb::host {

namespace {

// The project's controllers, in the order of the palette's first colours.
const char* const kFixed[] = {"wblc_fixed", "wblc_adaptive", "joint_pd"};
constexpr std::size_t kNFixed = sizeof(kFixed) / sizeof(kFixed[0]);

// FNV-1a: a hash that is the same on every machine and in every build.
std::uint32_t fnv1a(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return h;
}

// The palette index a label has alone.
std::size_t ownIndex(const std::string& label) {
  for (std::size_t k = 0; k < kNFixed; ++k)
    if (label == kFixed[k]) return k;
  const std::size_t free = paletteColors().size() - kNFixed;
  return kNFixed + fnv1a(label) % free;
}

}  // namespace

const std::vector<std::string>& paletteColors() {
  // The first three: the fixed colours; then hues that stay apart from them and from each other on
  // white (no grey or pale olive, which read as each other and as the grid).
  static const std::vector<std::string> colors = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                                  "#8c564b", "#e377c2", "#17becf", "#b8860b"};
  return colors;
}

Palette::Palette(const std::vector<std::string>& labels) {
  std::set<std::string> sorted(labels.begin(), labels.end());
  std::set<std::size_t> used;
  // The fixed labels first: their colours are never taken by another.
  for (const auto& l : sorted)
    if (ownIndex(l) < kNFixed) {
      colors_[l] = paletteColors()[ownIndex(l)];
      used.insert(ownIndex(l));
    }
  const std::size_t n = paletteColors().size();
  for (const auto& l : sorted) {
    if (colors_.count(l)) continue;
    std::size_t k = ownIndex(l);
    // The next free colour of the non-fixed ones; past them all, colours repeat.
    for (std::size_t step = 0; step < n - kNFixed && used.count(k); ++step) k = kNFixed + (k - kNFixed + 1) % (n - kNFixed);
    used.insert(k);
    colors_[l] = paletteColors()[k];
  }
}

std::string Palette::color(const std::string& label) const {
  auto it = colors_.find(label);
  return it != colors_.end() ? it->second : paletteColors()[ownIndex(label)];
}

std::string scenarioKeyUnit(const std::string& key) {
  static const std::map<std::string, std::string> units = {
      {"force", "N"},         {"torque", "N m"},          {"point", "m"},
      {"start", "s"},         {"duration", "s"},          {"ramp", "s"},
      {"release_time", "s"},  {"control_period", "s"},    {"min_base_height", "m"},
      {"stiffness", "N/m"},   {"damping", "N s/m"},       {"angular_stiffness", "N m/rad"},
      {"angular_damping", "N m s/rad"}, {"contact_stiffness", "N/m"}, {"contact_damping", "N s/m"},
      {"joint_damping", "N m s/rad"}};
  const std::string last = key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1);
  auto it = units.find(last);
  return it != units.end() ? it->second : "";
}

std::string keyAxisLabel(const std::string& prefix, const std::string& key) {
  const std::string unit = scenarioKeyUnit(key);
  return prefix + (unit.empty() ? "" : " [" + unit + "]");
}

}  // namespace pb::host
