// wblc_fixed: the fixed-gain WBLC of Section 2.1 (eqs. 1-6) as a pushbench plugin.
#include "pushbench/wblc/plugin_glue.hpp"

PB_WBLC_DEFINE_PLUGIN(pb::wblc::WblcController, "wblc_fixed", "1.0.0",
                      "fixed-gain whole-body locomotion controller (Lee et al. 2021, Sec. 2.1)")
