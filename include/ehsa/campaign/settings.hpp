#pragma once
// The campaign's settings from YAML, with the plant file's rules (every key known and present,
// typed, finite, inside [min, max]; ConfigError naming file:line:column: key):
//   config/life.yaml      the life histories (LifeConfig), the environment range of the BITs
//                         (EnvironmentRange) and the physical failure definition
//   config/campaign.yaml  the campaign run (history counts, seed, threshold sweep, detector,
//                         particle filter, metrics) and select-features' sweep
// together with config/bit.yaml and config/engine.yaml (ehsa/sim/bit_config.hpp,
// ehsa/sim/engine_config.hpp). Each is compiled into the binaries (<builtin>/life.yaml, ...):
// an empty path below means that copy.
#include <string>
#include <string_view>

#include "ehsa/campaign/campaign.hpp"
#include "ehsa/campaign/failure.hpp"
#include "ehsa/campaign/life.hpp"
#include "ehsa/campaign/selection.hpp"
#include "ehsa/sim/field_table.hpp"

namespace ehsa::campaign {

// The tables of the two files, bound to the given structs (which must outlive them).
sim::FieldTable life_field_table(LifeConfig& life, FailureDefinition& failure);
sim::FieldTable campaign_field_table(CampaignConfig& c, SelectionConfig& selection);

// life.yaml into c.life and c.failure; campaign.yaml into the rest of c and into `selection`.
// Cross-field rules (a range's max below its min, persistence k above n) are reported at the
// line of the key that breaks them.
void load_life_text(std::string_view text, const std::string& file, LifeConfig& life,
                    FailureDefinition& failure);
void load_campaign_text(std::string_view text, const std::string& file, CampaignConfig& c,
                        SelectionConfig& selection);

struct CampaignFiles {
  std::string campaign;  ///< campaign.yaml ("" = built in)
  std::string life;      ///< life.yaml
  std::string bit;       ///< bit.yaml
  std::string engine;    ///< engine.yaml
};

// All four files into one configuration (jobs, measurement_sd_relative and the history
// overrides are left as default-constructed: they come from the command line).
CampaignConfig load_campaign_config(const CampaignFiles& files,
                                    SelectionConfig* selection = nullptr);

// life.yaml alone (ehsa-hil reads the failure definition from it).
void load_life_file(const std::string& path, LifeConfig& life, FailureDefinition& failure);

}  // namespace ehsa::campaign
