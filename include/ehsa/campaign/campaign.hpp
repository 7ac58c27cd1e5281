#pragma once
// The seed 000 campaign: per history, per flight, BIT on the plant -> the engine's feature ->
// detector (baseline = the first flights) -> particle filter after detection -> RUL in flight
// hours; then detection and Saxena metrics per history and over the campaign.
// Results are identical for any number of jobs: each history has its own seeded streams, and
// histories are collected by index.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "ehsa/campaign/failure.hpp"
#include "ehsa/campaign/life.hpp"
#include "ehsa/campaign/scoring.hpp"
#include "ehsa/engine/health_report.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/plant/ehsa/params.hpp"
#include "ehsa/sim/bit.hpp"
#include "ehsa/sim/engine_config.hpp"

namespace ehsa::campaign {


// Plant parameters of one history only, on top of the campaign's: e.g. a history whose
// integrator settings make CVODE fail, to show that the campaign records the failure and goes
// on with the others. Every other history keeps exactly the campaign's parameters.
struct HistoryOverride {
  bool degraded = true;               ///< the population: degraded or healthy histories
  int id = 0;                         ///< the history's id within it (0-based)
  std::vector<std::string> params;    ///< "key=value" in the --param syntax (ehsa::sim)
  int from_flight = 0;                ///< applied from this flight's BIT on (0: the whole life)
};

// "degraded:ID:key=value" or "healthy:ID:key=value", optionally "degraded:ID@FLIGHT:key=value"
// from flight FLIGHT (0-based) on (the --history-param syntax of ehsa-campaign run). The
// flight's leakage is set after the overrides: leakage.k1_m3_s_pa cannot be overridden this way. ehsa::sim::ConfigError ("--history-param: ...") if malformed; the key and
// value are checked when the campaign starts.
HistoryOverride parse_history_override(const std::string& text);

// The values are those of config/campaign.yaml, life.yaml, bit.yaml and engine.yaml
// (load_campaign_config, campaign/settings.hpp); no numbers here.
struct CampaignConfig {
  int degraded_histories = 0;
  int healthy_histories = 0;
  std::uint64_t seed = 0;
  int jobs = 1;                     ///< worker threads (results do not depend on it)
  LifeConfig life;
  sim::BitConfig bit;
  sim::EngineSettings engine;       ///< front end and the campaign profile (engine.yaml)
  FailureDefinition failure;
  int threshold_samples = 0;        ///< BITs at failure leakage for the feature threshold
  MetricsConfig metrics;
  // Detector level and persistence, particle count, filter process noise and its adaptation
  // (the reasons for the values are in config/campaign.yaml).
  double detector_confidence = 0.0;
  std::size_t persistence_k = 0;
  std::size_t persistence_n = 0;
  std::size_t particles = 0;
  double indicator_noise_rel_sd_per_sqrt_h = 0.0;  ///< per failure indicator (1/sqrt(h))
  double growth_noise_sd_per_sqrt_h = 0.0;     ///< (1/h per sqrt(h))
  // NaN: derived from the threshold sweep (see campaign_engine_config); --meas-rel sets it.
  double measurement_sd_relative = std::numeric_limits<double>::quiet_NaN();
  bool adapt_process_noise = false;
  // Identify and apply the supply-pressure compensation of the BIT feature (failure.hpp).
  bool supply_compensation = false;
  // Per-history parameter overrides, checked (key, type, range, the plant's cross-field rules,
  // id within the population) before anything runs: a bad one is an ehsa::sim::ConfigError.
  std::vector<HistoryOverride> history_overrides;
  // A deterministic share of the histories (campaign/shard.hpp): history i (degraded first,
  // then healthy) runs when i % shard_count == shard_index; the others stay default in the
  // result. 0 of 1: all.
  int shard_index = 0;
  int shard_count = 1;
};

struct FlightRecord {
  Flight flight;
  bool bit_ran = false;
  double true_leak_flow_rated_m3_s = 0.0;  ///< k1 * rated dP: the failure criterion's quantity
  double true_rul_h = 0.0;                 ///< eol - usage (inf for healthy histories)
  engine::HealthReport report;
};


struct HistoryResult {
  LifeHistory history;
  std::vector<FlightRecord> flights;
  HistoryMetrics metrics;
  // A plant/solver error stopped this history: failure_message is the error's text (for a
  // CVODE failure: the call, the flag name, the simulated time and the state). `flights` holds
  // the flights completed before it; a failed history is left out of every aggregate metric
  // but failed_histories (its metrics would describe a history cut short).
  bool failed = false;
  std::string failure_message;
  long plant_samples = 0;
};


struct CampaignResult {
  FeatureThreshold threshold;
  engine::EngineConfig engine_config;
  std::vector<HistoryResult> histories;  ///< degraded first, then healthy, by id
  AggregateMetrics aggregate;
  long plant_samples = 0;
};

engine::EngineConfig campaign_engine_config(const CampaignConfig& c, const FeatureThreshold& t);

// The campaign's aggregate over these histories (failed ones are counted, not scored).
AggregateMetrics aggregate_metrics(const std::vector<HistoryResult>& histories);

// Runs every history (a history stopped by a plant/solver error is recorded as failed and the
// campaign goes on). Throws ehsa::sim::ConfigError for a bad history override, and what the
// threshold mapping on `base` throws (that run is shared by all histories).
CampaignResult run_campaign(const plant::EhsaParams& base, const CampaignConfig& config);

// Output directory: summary.json, history_<kind>_<id>.csv per history; returns the files.
std::vector<std::string> write_campaign(const CampaignResult& r, const CampaignConfig& c,
                                        const std::string& dir);

// Markdown results table in the shape of seed 001's results paragraph.
std::string results_markdown(const CampaignResult& r, const CampaignConfig& c);

}  // namespace ehsa::campaign
