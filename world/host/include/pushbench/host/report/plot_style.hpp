// What every figure pushbench draws agrees on: the colour of a controller
// label (compare, sweep and campaign plots, the viewer) and the unit of a
// scenario key on an axis.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace pb::host {

// One colour per controller label, the same in every figure. The project's
// controllers keep fixed colours (wblc_fixed blue, wblc_adaptive red,
// joint_pd green); any other label takes a colour of the rest of the palette
// chosen by a hash of its text, so it does not depend on the order or the
// company it is drawn in. Labels of one figure that would share a colour are
// moved to the next free one, in sorted order (so the same labels get the
// same colours in every figure); only past the palette's size do colours
// repeat.
class Palette {
 public:
  explicit Palette(const std::vector<std::string>& labels);
  // "#rrggbb"; a label not given to the constructor gets the colour it would have alone.
  std::string color(const std::string& label) const;

 private:
  std::map<std::string, std::string> colors_;
};

// The colours of the palette, in order (the first three are the fixed ones).
const std::vector<std::string>& paletteColors();

// The unit of a scenario key's value, "" if it is a pure number or unknown:
// by its last name component (docs/scenarios.md), "disturbances.0.force" -> "N".
std::string scenarioKeyUnit(const std::string& key);

// "amplitude |disturbances.0.force| [N]": an axis label naming the key and its unit when known.
std::string keyAxisLabel(const std::string& prefix, const std::string& key);

}  // namespace pb::host
