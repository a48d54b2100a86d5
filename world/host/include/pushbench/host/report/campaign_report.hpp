// The results of a campaign as data (summarizeCampaign) and as files
// (writeCampaignReport: campaign.csv, campaign.md, *.svg; docs/campaigns.md).
#pragma once

#include <string>
#include <vector>

#include "pushbench/host/batch/campaign.hpp"
#include "pushbench/host/batch/campaign_stats.hpp"

namespace pb::host {

struct CampaignSummary {
  struct Controller {
    std::string label;
    long runs = 0, survived = 0, fell = 0, failed = 0;  // failed: failed, crashed or timeout
    std::vector<double> iae;                            // [m s] of the runs that survived, sorted
    std::vector<long> bin_runs, bin_survived;           // per magnitude bin
  };
  struct Pair {  // controller b against the first controller a, sample by sample
    std::string a, b;
    long both = 0, only_a = 0, only_b = 0;
    double survival_p = 1;  // sign test on the discordant pairs
    long a_lower_iae = 0, b_lower_iae = 0;
    double iae_p = 1;       // sign test on IAE, pairs where both survived
    RatioInterval iae_ratio;  // IAE(b) / IAE(a)
  };
  std::vector<double> bin_centre;  // magnitude bins
  std::vector<Controller> controllers;
  std::vector<Pair> pairs;
};

// Every run must have finished (executeCampaign).
CampaignSummary summarizeCampaign(const Campaign& c);
void writeCampaignReport(const Campaign& c);

}  // namespace pb::host
