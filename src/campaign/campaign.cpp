#include "ehsa/campaign/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "ehsa/campaign/engine_setup.hpp"
#include "ehsa/eval/detection_metrics.hpp"
#include "ehsa/eval/prognostic_metrics.hpp"
#include "ehsa/plant/ehsa/ehsa_plant.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/params_config.hpp"
#include "parallel.hpp"

namespace ehsa::campaign {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

HistoryMetrics score_history(const HistoryResult& h, const std::vector<eval::RulPrediction>& preds,
                             const std::vector<bool>& has_point, double k1_failure,
                             const MetricsConfig& m) {
  ScoredSeries s;
  s.degraded = h.history.degraded;
  s.onset_h = h.history.onset_h;
  s.eol_h = h.history.eol_h;
  for (const auto& f : h.flights) {
    s.times.push_back(f.flight.usage_h);
    s.alarm.push_back(f.report.chains[0].alarm);
    s.size.push_back(f.flight.k1_m3_s_pa / k1_failure);
  }
  s.predictions = preds;
  s.has_point = has_point;
  HistoryMetrics out = score_series(s, m);
  out.k1_at_detection = out.leak_fraction_at_detection * k1_failure;
  return out;
}

// The campaign's parameters with this history's overrides that apply at `flight` (in the
// order given).
plant::EhsaParams history_params(const plant::EhsaParams& base, const CampaignConfig& c,
                                 const LifeHistory& life, int flight) {
  plant::EhsaParams p = base;
  for (const HistoryOverride& o : c.history_overrides) {
    if (o.degraded == life.degraded && o.id == life.id && flight >= o.from_flight)
      sim::apply_param_overrides(p, o.params);
  }
  return p;
}

// Engine: engine::PhmEngine, or engine::PhmShapeEngine for growth_form shape.
template <class Engine>
HistoryResult run_history_on(const plant::EhsaParams& base, const CampaignConfig& c,
                             const engine::EngineConfig& ec, const LifeHistory& life) {
  HistoryResult out;
  out.history = life;
  const std::uint64_t seed =
      c.seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(life.id) * 2 +
      (life.degraded ? 1 : 0);
  engine::EngineConfig cfg = ec;
  cfg.chains[0].filter.seed = seed;
  auto engine = std::make_unique<Engine>();
  // run_campaign checked this configuration before any history (it differs only by the seed);
  // a refusal here is recorded, never thrown: this runs on a worker thread.
  if (const core::Status s = engine->init(cfg); s != core::Status::kOk) {
    out.failed = true;
    out.failure_message = std::string("engine refused the configuration: ") + core::to_string(s);
    return out;
  }
  std::vector<eval::RulPrediction> preds;
  std::vector<bool> has_point;  // the median lies within the horizon
  try {
    plant::EhsaPlant plant(history_params(base, c, life, 0), seed);
    engine::HealthReport report;
    for (const Flight& f : life.flights) {
      plant::EhsaParams params = history_params(base, c, life, f.index);
      params.leakage.k1_m3_s_pa = f.k1_m3_s_pa;
      params.sensors.dp_offset_pa += f.dp_offset_pa;
      plant.set_params(params);
      sim::Environment env;
      env.oil_temp_k = f.oil_temp_k;
      env.supply_pa = f.supply_pa;
      bool any = false;
      const std::uint16_t bit_id = static_cast<std::uint16_t>(f.index + 1);
      const sim::BitResult bit =
          sim::run_bit(plant, env, c.bit, bit_id, f.usage_h,
                       [&](const core::SensorFrame& fr, const plant::PlantTruth&) {
                         (void)engine->step(fr, report);
                         any = true;
                       });
      if (any) close_bit(*engine, report);
      FlightRecord rec;
      rec.flight = f;
      rec.bit_ran = bit.ran;
      rec.true_leak_flow_rated_m3_s = f.k1_m3_s_pa * c.failure.rated_dp_pa;
      rec.true_rul_h = life.eol_h - f.usage_h;
      rec.report = report;
      out.flights.push_back(rec);
      // A prediction made from this flight's feature (continue_prediction() clears feature_new,
      // so the reference time, not that flag, says which feature the RUL belongs to).
      const engine::ChainReport& leak = report.chains[0];
      if (leak.rul_valid && leak.rul_reference_usage_h == f.usage_h &&
          engine->predictor().done()) {
        preds.push_back(prediction_from(*engine, f.usage_h));
        has_point.push_back(std::isfinite(engine->predictor().rul().median));
      }
    }
    out.plant_samples = plant.stats().samples;
  } catch (const std::exception& e) {
    out.failed = true;
    out.failure_message = e.what();
  }
  out.metrics = score_history(out, preds, has_point, c.failure.k1_m3_s_pa(), c.metrics);
  return out;
}

bool uses_shape_model(const engine::EngineConfig& ec) {
  return ec.chains[0].growth_form == prognosis::GrowthForm::kShape;
}

HistoryResult run_history(const plant::EhsaParams& base, const CampaignConfig& c,
                          const engine::EngineConfig& ec, const LifeHistory& life) {
  return uses_shape_model(ec) ? run_history_on<engine::PhmShapeEngine>(base, c, ec, life)
                              : run_history_on<engine::PhmEngine>(base, c, ec, life);
}

template <class Engine>
core::Status probe_init(const engine::EngineConfig& ec) {
  auto probe = std::make_unique<Engine>();
  return probe->init(ec);
}

AggregateMetrics aggregate(const std::vector<HistoryResult>& hs) {
  std::vector<ScoredHistory> scored;
  scored.reserve(hs.size());
  for (const auto& h : hs) scored.push_back({h.failed, h.history.degraded, h.history.eol_h, h.metrics});
  return aggregate_scored(scored);
}

// summary.json. The document is built as a JSON value (nlohmann::ordered_json: members keep
// the order they are set in); the writer below keeps the file's established layout (one line
// per top-level member, objects inline, one line per history) and number format (integers as
// such, reals with 17 significant digits, round-trip exact; non-finite reals as null).
using Json = nlohmann::ordered_json;

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
// A real that is absent (e.g. no detection): null.
Json real_or_null(bool present, double v) { return present ? Json(v) : Json(nullptr); }

void emit_inline(std::ostream& os, const Json& v) {
  switch (v.type()) {
    case Json::value_t::object: {
      os << '{';
      const char* sep = "";
      for (const auto& [key, value] : v.items()) {
        os << sep << Json(key).dump() << ": ";
        emit_inline(os, value);
        sep = ", ";
      }
      os << '}';
      return;
    }
    case Json::value_t::array: {
      os << '[';
      const char* sep = "";
      for (const auto& value : v) {
        os << sep;
        emit_inline(os, value);
        sep = ", ";
      }
      os << ']';
      return;
    }
    case Json::value_t::number_float:
      os << num(v.get<double>());
      return;
    default:  // strings (escaped by nlohmann), integers, booleans, null
      os << v.dump(-1, ' ', false, Json::error_handler_t::replace);
      return;
  }
}

void write_summary(std::ostream& os, const Json& doc) {
  os << "{\n";
  std::size_t i = 0;
  for (const auto& [key, value] : doc.items()) {
    os << "  " << Json(key).dump() << ": ";
    if (value.is_array()) {  // one element per line
      os << "[\n";
      for (std::size_t k = 0; k < value.size(); ++k) {
        os << "    ";
        emit_inline(os, value[k]);
        os << (k + 1 < value.size() ? ",\n" : "\n");
      }
      os << "  ]";
    } else {
      emit_inline(os, value);
    }
    os << (++i < doc.size() ? ",\n" : "\n");
  }
  os << "}\n";
}

std::string history_file(const HistoryResult& h) {
  char b[64];
  std::snprintf(b, sizeof b, "history_%s_%02d.csv", h.history.degraded ? "degraded" : "healthy",
                h.history.id);
  return b;
}
}  // namespace

HistoryOverride parse_history_override(const std::string& text) {
  const auto fail = [&](const std::string& msg) {
    throw sim::ConfigError("--history-param", 0, 0, "", "'" + text + "': " + msg);
  };
  const auto c1 = text.find(':');
  const auto c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
  if (c2 == std::string::npos) fail("expected degraded:ID:key=value or healthy:ID:key=value");
  HistoryOverride o;
  const std::string kind = text.substr(0, c1);
  if (kind != "degraded" && kind != "healthy") fail("the population must be degraded or healthy");
  o.degraded = kind == "degraded";
  const std::string where = text.substr(c1 + 1, c2 - c1 - 1);
  const auto at = where.find('@');
  const auto number = [&](const std::string& digits, const char* what) {
    if (digits.empty() || digits.size() > 6 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      fail(std::string(what) + " must be a non-negative integer");
    return std::stoi(digits);
  };
  o.id = number(where.substr(0, at), "the history id");
  if (at != std::string::npos) o.from_flight = number(where.substr(at + 1), "the flight");
  o.params.push_back(text.substr(c2 + 1));
  return o;
}

engine::EngineConfig campaign_engine_config(const CampaignConfig& c, const FeatureThreshold& t) {
  engine::EngineConfig e = sim::bit_engine_config(c.engine.front, c.bit);
  sim::apply_campaign_settings(c.engine.campaign, e);
  engine::ChainConfig& ch = e.chains[0];
  ch.failure = t.threshold;
  ch.detector.baseline_count = static_cast<std::size_t>(c.life.baseline_flights);
  ch.detector.confidence_level = c.detector_confidence;
  ch.detector.persistence_k = c.persistence_k;
  ch.detector.persistence_n = c.persistence_n;
  ch.filter.particle_count = c.particles;
  // The feature's scatter grows with the fault (its temperature sensitivity does): the same
  // model sweep that maps the threshold gives the growth, as sd at failure over the indicator
  // at failure, both relative to the healthy mean.
  ch.temperature_exponent = t.temperature_exponent;
  ch.feature_temperature_exponent = t.feature_temperature_exponent;
  // Supply compensation: the window's mean supply pressure from the legacy supply transducer,
  // screened as an auxiliary channel (a doubtful value leaves the mean, the frame is kept).
  if (t.feature_supply_exponent != 0.0 || t.supply_exponent != 0.0) {
    ch.feature_supply_exponent = t.feature_supply_exponent;
    ch.supply_exponent = t.supply_exponent;
    ch.supply_reference_pa = t.supply_reference_pa;
    engine::FrameChecks& checks = e.checks;
    if (engine::find_channel(checks, core::kChSupply) == nullptr) {
      if (checks.channel_count >= engine::kMaxScreenedChannels)
        throw std::invalid_argument("campaign: no room in the frame checks for the supply channel");
      checks.channels[checks.channel_count++] = engine::ScreenedChannel{
          core::kChSupply, engine::ChannelRole::kAuxiliary, engine::kEhsaSupplyLimits};
    }
    e.supply_channel = core::kChSupply;
  }
  ch.measurement_sd_relative =
      std::isfinite(c.measurement_sd_relative) ? c.measurement_sd_relative
      : t.failure_indicator_mean > 0.0 ? t.failure_indicator_sd / t.failure_indicator_mean
                                       : 0.0;
  ch.filter.adaptation.enabled = c.adapt_process_noise;
  // Process noise in units of the failure indicator: the indicator's range at failure is set by
  // the plant (the BIT feature's healthy level), and the same relative noise gives the same
  // filter behaviour whatever that range is.
  ch.indicator_noise_sd_per_sqrt_h =
      (ch.growth_form == prognosis::GrowthForm::kShape
           ? c.engine.campaign.shape_indicator_noise_rel_sd_per_sqrt_h
           : c.indicator_noise_rel_sd_per_sqrt_h) *
      std::fabs(t.threshold.mean);
  ch.growth_noise_sd_per_sqrt_h = c.growth_noise_sd_per_sqrt_h;
  return e;
}

CampaignResult run_campaign(const plant::EhsaParams& base, const CampaignConfig& c) {
  if (c.degraded_histories < 0 || c.healthy_histories < 0 ||
      c.degraded_histories + c.healthy_histories == 0)
    throw std::invalid_argument("campaign: need at least one history");
  if (c.jobs < 1) throw std::invalid_argument("campaign: --jobs must be >= 1");
  // The clogging model is a filter's (seed 001), not the EHSA's leakage: no engine here runs it.
  if (c.engine.campaign.growth_form == prognosis::GrowthForm::kClogging)
    throw std::invalid_argument("campaign: growth_form 'clogging' models a filter's clogging "
                                "ratio (PhmClogEngine); the campaign's leakage chain runs "
                                "exponential, power_law, linear or shape");
  if (c.shard_count < 1 || c.shard_index < 0 || c.shard_index >= c.shard_count)
    throw std::invalid_argument("campaign: shard index must be in [0, shard count)");
  for (const HistoryOverride& o : c.history_overrides) {
    const int n = o.degraded ? c.degraded_histories : c.healthy_histories;
    if (o.from_flight < 0) {
      throw sim::ConfigError("--history-param", 0, 0, "", "the flight must be >= 0");
    }
    if (o.id < 0 || o.id >= n) {
      throw sim::ConfigError("--history-param", 0, 0, "",
                             std::string(o.degraded ? "degraded" : "healthy") + " history " +
                                 std::to_string(o.id) + " does not exist (the campaign has " +
                                 std::to_string(n) + ", ids from 0)");
    }
    plant::EhsaParams trial = base;
    try {
      sim::apply_param_overrides(trial, o.params);
    } catch (const sim::ConfigError& e) {  // named after the option it came from
      throw sim::ConfigError("--history-param", 0, 0, e.key_path(), e.message());
    }
  }
  CampaignResult r;
  r.threshold = map_failure_to_feature(base, c.bit, c.engine.front, c.failure,
                                       c.life.environment, c.threshold_samples, c.seed, c.jobs,
                                       c.supply_compensation);
  r.engine_config = campaign_engine_config(c, r.threshold);
  // Once here, before any thread: an engine that refuses the campaign's configuration (e.g. a
  // baseline too short for the detector) is a configuration error of the whole campaign.
  {
    const core::Status s = uses_shape_model(r.engine_config)
                               ? probe_init<engine::PhmShapeEngine>(r.engine_config)
                               : probe_init<engine::PhmEngine>(r.engine_config);
    if (s != core::Status::kOk) {
      throw std::invalid_argument(std::string("campaign: the engine refuses this configuration (") +
                                  core::to_string(s) + "); check --baseline, --particles and "
                                  "the detector settings");
    }
  }
  // The healthy leakage is the plant's: the one the threshold sweep's healthy BITs ran at.
  const double k1_healthy = base.leakage.k1_m3_s_pa;
  std::vector<LifeHistory> lives;
  for (int i = 0; i < c.degraded_histories; ++i)
    lives.push_back(make_history(c.life, c.failure, k1_healthy, c.seed, i, true));
  for (int i = 0; i < c.healthy_histories; ++i)
    lives.push_back(make_history(c.life, c.failure, k1_healthy, c.seed, i, false));
  // This shard's histories, dealt round robin over the jobs as before.
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < lives.size(); ++i)
    if (i % static_cast<std::size_t>(c.shard_count) == static_cast<std::size_t>(c.shard_index))
      mine.push_back(i);
  r.histories.resize(lives.size());
  auto work = [&](std::size_t first) {
    for (std::size_t k = first; k < mine.size(); k += static_cast<std::size_t>(c.jobs))
      r.histories[mine[k]] = run_history(base, c, r.engine_config, lives[mine[k]]);
  };
  detail::run_parallel(c.jobs, [&](int j) { work(static_cast<std::size_t>(j)); });
  r.aggregate = aggregate(r.histories);
  for (const auto& h : r.histories) r.plant_samples += h.plant_samples;
  return r;
}

AggregateMetrics aggregate_metrics(const std::vector<HistoryResult>& histories) {
  return aggregate(histories);
}

namespace {
Json summary_json(const CampaignResult& r, const CampaignConfig& c) {
  const auto& a = r.aggregate;
  const auto& m = c.metrics;
  const auto& t = r.threshold;
  Json doc;
  doc["seed"] = c.seed;
  doc["failure"] = {{"definition", "internal leakage at rated dP exceeds limit"},
                    {"leak_flow_limit_m3_s", c.failure.leak_flow_limit_m3_s},
                    {"rated_dp_pa", c.failure.rated_dp_pa},
                    {"k1_m3_s_pa", c.failure.k1_m3_s_pa()}};
  doc["feature_threshold"] = {
      {"feature", "engine_spool_per_pressure_m_pa"},
      {"units", t.threshold.units == engine::ThresholdUnits::kIndicator
                    ? "indicator (temperature-compensated)"
                    : "feature"},
      {"temperature_exponent", t.temperature_exponent},
      {"feature_temperature_exponent", t.feature_temperature_exponent},
      {"feature_supply_exponent", t.feature_supply_exponent},
      {"supply_exponent", t.supply_exponent},
      {"supply_reference_pa", t.supply_reference_pa},
      {"failure_indicator_sd", t.failure_indicator_sd},
      {"mean", t.threshold.mean},
      {"sd", t.threshold.sd},
      {"lower", t.threshold.lower},
      {"upper", t.threshold.upper},
      {"healthy_mean", t.healthy_mean},
      {"healthy_sd", t.healthy_sd},
      {"samples", t.samples}};
  doc["metrics_parameters"] = {
      {"alpha_lambda_alpha", m.alpha_lambda_alpha},
      {"lambda", m.lambda},
      {"beta", m.beta},
      {"horizon_alpha", m.horizon_alpha},
      {"horizon_variant", "constant band r* +/- alpha t_EoL, first entry"},
      {"rul_point", "median; predictions with the median beyond the horizon are left out of RA, "
                    "CRA and convergence"}};
  doc["detector"] = {
      {"baseline", c.life.baseline_flights},
      {"confidence_level", c.detector_confidence},
      {"persistence", std::to_string(c.persistence_k) + " of " + std::to_string(c.persistence_n)}};
  doc["aggregate"] = {{"degraded", a.degraded},
                      {"healthy", a.healthy},
                      {"detected", a.detected},
                      {"missed_detections", a.missed},
                      {"false_alarms_healthy", a.false_alarms_healthy},
                      {"false_alarms_degraded_before_onset", a.false_alarms_degraded},
                      {"failed_histories", a.failed_histories},
                      {"mean_leak_fraction_at_detection", a.mean_leak_fraction_at_detection},
                      {"mean_detection_lead_h", a.mean_detection_lead_h},
                      {"horizons_found", a.horizons_found},
                      {"mean_prognostic_horizon_h", a.mean_prognostic_horizon_h},
                      {"alpha_lambda_evaluated", a.alpha_lambda_evaluated},
                      {"alpha_lambda_passed", a.alpha_lambda_passed},
                      {"mean_ra_at_lambda", a.mean_ra_at_lambda},
                      {"mean_cra", a.mean_cra},
                      {"mean_convergence", a.mean_convergence},
                      {"mean_abs_rul_error_at_lambda_h", a.mean_abs_rul_error_at_lambda_h}};
  Json histories = Json::array();
  for (const auto& h : r.histories) {
    const auto& hm = h.metrics;
    const bool al = hm.alpha_lambda_evaluated;
    histories.push_back(
        {{"id", h.history.id},
         {"kind", h.history.degraded ? "degraded" : "healthy"},
         {"file", history_file(h)},
         {"flights", h.flights.size()},
         {"shape", to_string(h.history.shape)},
         {"power_exponent", h.history.power_exponent},
         {"temp_class", to_string(h.history.temp_class)},
         {"dp_fault", h.history.dp_fault},
         {"dp_offset_pa", h.history.dp_offset_pa},
         {"dp_drift_pa_per_h", h.history.dp_drift_pa_per_h},
         {"onset_h", h.history.onset_h},
         {"eol_h", h.history.eol_h},
         {"failed", h.failed},
         {"failure_message", h.failure_message},
         {"detected", hm.detected},
         {"detection_h", real_or_null(hm.detected, hm.detection_h)},
         {"leak_fraction_at_detection", real_or_null(hm.detected, hm.leak_fraction_at_detection)},
         {"false_alarm", hm.false_alarm},
         {"missed", hm.missed},
         {"predictions", hm.predictions},
         {"point_predictions", hm.point_predictions},
         {"prognostic_horizon_h", real_or_null(hm.horizon_found, hm.prognostic_horizon_h)},
         {"alpha_lambda_pass", al ? Json(hm.alpha_lambda_pass) : Json(nullptr)},
         {"ra_at_lambda", real_or_null(al, hm.ra_at_lambda)},
         {"cra", real_or_null(al, hm.cra)},
         {"convergence", real_or_null(al, hm.convergence)},
         {"rul_error_at_lambda_h", real_or_null(al, hm.rul_error_at_lambda_h)}});
  }
  doc["histories"] = std::move(histories);
  return doc;
}
}  // namespace

std::vector<std::string> write_campaign(const CampaignResult& r, const CampaignConfig& c,
                                        const std::string& dir) {
  std::vector<std::string> files;
  auto open = [&](const std::string& name) {
    const std::string path = dir + "/" + name;
    std::ofstream os(path);
    if (!os) throw std::runtime_error("cannot write " + path);
    files.push_back(path);
    return os;
  };
  for (const auto& h : r.histories) {
    std::ofstream os = open(history_file(h));
    os << "flight,usage_h,k1_m3_s_pa,leak_flow_rated_m3_s,oil_temp_k,supply_pa,bit_ran,"
          "feature_m_pa,indicator,detector_state,confidence,alarm,fault_mean,fault_lower,"
          "fault_upper,rul_valid,rul_mean_h,rul_median_h,rul_lower_h,rul_upper_h,"
          "rul_beyond_horizon,true_rul_h,status\n";
    for (const auto& f : h.flights) {
      const auto& p = f.report.chains[0];
      char line[1024];
      std::snprintf(line, sizeof line,
                    "%d,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.9g,%.9g,%d,%.9g,%d,%.9g,%.9g,%.9g,%d,%.9g,"
                    "%.9g,%.9g,%.9g,%.9g,%.9g,%u\n",
                    f.flight.index, f.flight.usage_h, f.flight.k1_m3_s_pa,
                    f.true_leak_flow_rated_m3_s, f.flight.oil_temp_k, f.flight.supply_pa,
                    f.bit_ran ? 1 : 0, p.feature, p.indicator, static_cast<int>(p.detector_state),
                    p.confidence, p.alarm ? 1 : 0, p.fault_mean, p.fault_lower, p.fault_upper,
                    p.rul_valid ? 1 : 0, p.rul_mean_h, p.rul_median_h, p.rul_lower_h,
                    p.rul_upper_h, p.rul_beyond_horizon, f.true_rul_h, f.report.status);
      os << line;
    }
  }
  std::ofstream js = open("summary.json");
  write_summary(js, summary_json(r, c));
  return files;
}

std::string results_markdown(const CampaignResult& r, const CampaignConfig& c) {
  const auto& a = r.aggregate;
  const auto& m = c.metrics;
  std::ostringstream o;
  char b[512];
  o << "| metric (" << a.degraded << " degraded + " << a.healthy << " healthy histories) | value |\n";
  o << "|---|---|\n";
  std::snprintf(b, sizeof b, "| mean leakage at detection (%% of the failure leakage) | %.1f %% |\n",
                100.0 * a.mean_leak_fraction_at_detection);
  o << b;
  std::snprintf(b, sizeof b, "| mean detection lead before end of life | %.0f h |\n",
                a.mean_detection_lead_h);
  o << b;
  std::snprintf(b, sizeof b, "| detections / missed | %d / %d |\n", a.detected, a.missed);
  o << b;
  std::snprintf(b, sizeof b, "| false alarms (healthy histories; degraded before onset) | %d of %d; %d |\n",
                a.false_alarms_healthy, a.healthy, a.false_alarms_degraded);
  o << b;
  std::snprintf(b, sizeof b,
                "| prognostic horizon (alpha %.2g, beta %.2g, constant band, first entry) | %.0f h (%d found) |\n",
                m.horizon_alpha, m.beta, a.mean_prognostic_horizon_h, a.horizons_found);
  o << b;
  std::snprintf(b, sizeof b, "| alpha-lambda pass (alpha %.2g, lambda %.2g, beta %.2g) | %d of %d |\n",
                m.alpha_lambda_alpha, m.lambda, m.beta, a.alpha_lambda_passed,
                a.alpha_lambda_evaluated);
  o << b;
  std::snprintf(b, sizeof b, "| relative accuracy RA at lambda %.2g | %.1f %% |\n", m.lambda,
                100.0 * a.mean_ra_at_lambda);
  o << b;
  std::snprintf(b, sizeof b, "| cumulative relative accuracy CRA (to t_lambda) | %.1f %% |\n",
                100.0 * a.mean_cra);
  o << b;
  std::snprintf(b, sizeof b, "| mean abs RUL error at t_lambda | %.0f h |\n",
                a.mean_abs_rul_error_at_lambda_h);
  o << b;
  std::snprintf(b, sizeof b, "| convergence of abs RUL error (distance to centroid) | %.0f |\n",
                a.mean_convergence);
  o << b;
  if (a.failed_histories > 0) {
    std::snprintf(b, sizeof b, "| histories stopped by a solver error | %d |\n", a.failed_histories);
    o << b;
  }
  return o.str();
}

}  // namespace ehsa::campaign
