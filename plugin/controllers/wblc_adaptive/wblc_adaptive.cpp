// wblc_adaptive: the WBLC of Section 2.1 with the online gain adaptation of
// Section 3 (Lee et al. 2021, Algorithm 1) as a pushbench plugin.
#include "adaptive_controller.hpp"

PB_WBLC_DEFINE_PLUGIN(pb::wblc_adaptive::AdaptiveController, "wblc_adaptive", "1.0.0",
                      "WBLC with online gain adaptation to unknown disturbances (Lee et al. 2021, Sec. 3)")
