#pragma once
// The helicopter campaign's settings (HeliCampaignConfig) from YAML, with the plant file's rules
// (every key known and present, typed, finite, inside [min, max]; ConfigError naming
// file:line:column: key), as config/life.yaml and config/campaign.yaml are the EHSA campaign's:
//   config/heli_campaign.yaml  histories and their draws, the end of life and hazard zone, the
//                              windows, the features' corrections, the detectors' floors, the
//                              filter model and the metrics
// compiled into the binaries (<builtin>/heli_campaign.yaml): an empty path means that copy.
// `jobs` is not in the file (it does not change a result): the command line sets it.
#include <string>
#include <string_view>

#include "ehsa/campaign/heli_campaign.hpp"
#include "ehsa/sim/field_table.hpp"

namespace ehsa::campaign {

// The file's table, bound to `c` (which must outlive it).
sim::FieldTable heli_campaign_field_table(HeliCampaignConfig& c);

// The whole document into `c` (jobs left as it is). Cross-field rules (the hazard zone around
// c_eol, settle_s below window_s, a growth form the helicopter's chains run) are reported at the
// line of the key that breaks them. On error `c` is unchanged.
void load_heli_campaign_text(std::string_view text, const std::string& file, HeliCampaignConfig& c);

// The file at `path` ("" = the built-in copy) over a default HeliCampaignConfig.
HeliCampaignConfig load_heli_campaign_settings(const std::string& path);

// One "key=value" of heli_campaign.yaml (the --setting syntax) through the file's table, then
// the cross-field rules; ConfigError ("<source>: key: message") on failure, `c` unchanged then.
void apply_heli_campaign_setting(HeliCampaignConfig& c, std::string_view assignment, std::string_view source);

// The cross-field rules alone on `c` as it is (after the command-line options), ConfigError
// naming `source` and the key.
void check_heli_campaign_settings(const HeliCampaignConfig& c, std::string_view source);

}  // namespace ehsa::campaign
