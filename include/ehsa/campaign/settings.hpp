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

// One "key=value" of life.yaml / campaign.yaml (the --param syntax), through the file's table
// (the cross-field rules: check_settings, once all keys are set); ConfigError
// ("<source>: key: message") on failure, nothing changed then.
void apply_life_setting(LifeConfig& life, FailureDefinition& failure, std::string_view assignment,
                        std::string_view source);
void apply_campaign_setting(CampaignConfig& c, SelectionConfig& selection,
                            std::string_view assignment, std::string_view source);

// life.yaml's rules alone (ehsa-hil reads only that file of the four).
void check_life_settings(const LifeConfig& life, const FailureDefinition& failure,
                         std::string_view source);

// Every rule of the four files (each key's, the cross-field ones) on `c` as it is, e.g. after
// --setting and the command-line options; ConfigError naming `source` and the key.
void check_settings(const CampaignConfig& c, const SelectionConfig& selection,
                    std::string_view source);

// "file:key=value" with file campaign, life, bit or engine (the --setting option of
// ehsa-campaign): one key of that file's settings, through its table. ConfigError
// ("--setting: key: message") on failure.
void apply_setting(CampaignConfig& c, SelectionConfig& selection, std::string_view text);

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
