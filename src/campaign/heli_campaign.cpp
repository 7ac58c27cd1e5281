#include "ehsa/campaign/heli_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "ehsa/core/heli_channels.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/features/filter_resistance.hpp"
#include "ehsa/plant/components/filter.hpp"
#include "ehsa/plant/components/fluid.hpp"
#include "ehsa/plant/heli/heli_frame.hpp"
#include "ehsa/plant/heli/heli_plant.hpp"
#include "ehsa/plant/heli/life.hpp"
#include "ehsa/plant/heli/mission.hpp"
#include "ehsa/plant/heli/slow_states.hpp"
#include "ehsa/plant/components/debris.hpp"
#include "ehsa/prognosis/pump_wear.hpp"
#include "heli_windows.hpp"
#include "parallel.hpp"

namespace ehsa::campaign {

namespace hc = core::heli;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kT40 = 313.15;
using detail::extractor_config;
using detail::kReliefWindowLimitM3S;
using detail::window_params;

void check(bool ok, const char* key, double v, const char* limit) {
  if (ok) return;
  std::ostringstream os;
  os << "heli campaign: " << key << " = " << v << " is out of range (" << limit << ")";
  throw std::invalid_argument(os.str());
}

void check_config(const HeliCampaignConfig& c) {
  check(c.degraded_histories >= 0 && c.degraded_histories <= 1000, "histories", c.degraded_histories, "0 .. 1000");
  check(c.healthy_histories >= 0 && c.healthy_histories <= 1000, "healthy", c.healthy_histories, "0 .. 1000");
  check(c.jobs >= 1 && c.jobs <= 64, "jobs", c.jobs, "1 .. 64");
  check(c.accelerated_every >= 0, "accelerated_every", c.accelerated_every, ">= 0");
  check(c.acceleration >= 1.0 && c.acceleration <= 1000.0, "acceleration", c.acceleration, "1 .. 1000");
  check(c.c_eol > 0.0 && c.c_eol < 1.0, "c_eol", c.c_eol, "(0, 1)");
  check(c.hazard_c_lower > 0.0 && c.hazard_c_lower <= c.c_eol, "hazard_c_lower", c.hazard_c_lower, "(0, c_eol]");
  check(c.hazard_c_upper >= c.c_eol && c.hazard_c_upper < 1.0, "hazard_c_upper", c.hazard_c_upper, "[c_eol, 1)");
  check(c.max_fh > 0.0 && c.max_fh <= 1e5, "max_fh", c.max_fh, "(0, 1e5]");
  check(c.healthy_fh > 0.0 && c.healthy_fh <= 1e5, "healthy_fh", c.healthy_fh, "(0, 1e5]");
  check(c.window_s >= 0.5 && c.window_s <= 600.0, "window_s", c.window_s, "[0.5, 600]");
  check(c.settle_s >= 0.0 && c.settle_s < c.window_s, "settle_s", c.settle_s, "[0, window_s)");
  check(c.baseline_windows >= 2 && c.baseline_windows <= 1000, "baseline_windows", c.baseline_windows, "2 .. 1000");
  check(c.window_segment >= -1 && c.window_segment <= 2, "window_segment", c.window_segment, "-1 .. 2 (the reference pool)");
  check(c.min_flow_m3_s >= 0.0 && c.min_flow_m3_s <= 1e-2, "min_flow_m3_s", c.min_flow_m3_s, "[0, 0.01]");
  check(c.broadband_scale >= 0.0 && c.broadband_scale <= 10.0, "broadband_scale", c.broadband_scale, "[0, 10]");
  check(c.pump_wear_log_sd >= 0.0 && c.pump_wear_log_sd <= 2.0, "pump_wear_log_sd", c.pump_wear_log_sd, "[0, 2]");
  check(c.capacity_spread >= 0.0 && c.capacity_spread < 0.9, "capacity_spread", c.capacity_spread, "[0, 0.9)");
  check(c.seal_wear_rel_sd >= 0.0 && c.seal_wear_rel_sd <= 2.0, "seal_wear_rel_sd", c.seal_wear_rel_sd, "[0, 2]");
  check(c.growth_form != prognosis::GrowthForm::kShape, "growth_form", static_cast<double>(c.growth_form),
        "clogging, exponential, power_law or linear");
  check(c.particles >= 10 && c.particles <= engine::kMaxParticles, "particles", static_cast<double>(c.particles),
        "10 .. the engine's capacity");
}

// Both solutions' features over 4 windows' worth of one pool segment at HS01 clogging c, 40 C,
// and the mean true HP flow over those samples.
struct ReferenceWindow {
  std::array<double, kHeliSolutions> feature{};
  double mean_flow_m3_s = 0.0;
};
ReferenceWindow reference_features(const plant::HeliParams& base, const HeliCampaignConfig& c, double tare,
                                   double tare_exponent, const std::array<double, kHeliSolutions>& turbulent,
                                   double clogging,
                                   const plant::MissionSegment& segment, bool flow_gate, std::uint64_t repeat) {
  plant::HeliParams p = window_params(base, c);
  for (auto& s : p.condition.system) s.oil_temp_k = kT40;
  p.condition.system[0].hp_clogging = clogging;
  plant::HeliPlant plant(p, (c.seed ^ 0xca1ULL) + 0x9e3779b97f4a7c15ULL * repeat);
  const plant::HeliMission mission = detail::ramped_into(segment);
  std::array<features::FilterResistanceExtractor, kHeliSolutions> x;
  for (int s = 0; s < kHeliSolutions; ++s) {
    features::FilterResistanceConfig fc =
        extractor_config(c, tare, tare_exponent, turbulent[static_cast<std::size_t>(s)], p, s);
    if (!flow_gate) fc.min_flow_m3_s = 0.0;  // the ground calibration over the pool's low flows too
    (void)x[static_cast<std::size_t>(s)].configure(fc, 1.0 / p.controller.sample_period_s);
  }
  // The settling flight before the window, then 4 windows' worth.
  const long pre = std::lround(detail::kReferenceSettleS / p.controller.sample_period_s);
  const long n = pre + std::lround(4.0 * c.window_s / p.controller.sample_period_s);
  plant::HeliInputs in;
  in.fuel_temp_k = kT40;
  double q_sum = 0.0, relief_sum = 0.0;
  for (long k = 0; k < n; ++k) {
    in.command = mission.command(static_cast<double>(k) * p.controller.sample_period_s);
    const plant::HeliSensorFrame s = plant.step(in);
    if (k < pre) continue;
    q_sum += plant.truth().system[0].hp_flow_m3_s;
    relief_sum += plant.truth().system[0].relief_m3_s;
    const core::SensorFrame f = plant::to_sensor_frame(s, plant::stroke_commands(plant.model(), in.command),
                                                       plant::HeliFrameContext{});
    for (auto& e : x) {
      if (k == pre) e.begin(f);
      e.add(f);
    }
  }
  ReferenceWindow out;
  out.mean_flow_m3_s = q_sum / static_cast<double>(n - pre);
  // The plant check: a run with HS01's relief valve open is no reference (NaN: the median
  // leaves it out).
  const bool relief_open = relief_sum / static_cast<double>(n - pre) > kReliefWindowLimitM3S;
  for (int s = 0; s < kHeliSolutions; ++s) {
    const auto r = x[static_cast<std::size_t>(s)].finish();
    out.feature[static_cast<std::size_t>(s)] = r.status == core::Status::kOk && !relief_open ? r.value : kNaN;
  }
  return out;
}

// HS01's HP flow with the commands held at the forward-flight trim, clean element, oil at temp_k.
double tare_flow_once(const plant::HeliParams& base, const HeliCampaignConfig& c, double temp_k, std::uint64_t repeat) {
  plant::HeliParams p = window_params(base, c);
  for (auto& s : p.condition.system) s.oil_temp_k = temp_k;
  plant::HeliPlant plant(p, (c.seed ^ 0x7a4eULL) + 0x9e3779b97f4a7c15ULL * repeat);
  const plant::HeliScenario sc = plant::heli_scenario("forward-flight");
  plant::HeliInputs in;
  in.command = sc.mission.segments.front().trim;
  in.loads_on = false;  // on the ground at rest
  in.fuel_temp_k = temp_k;
  const long n = std::lround(3.0 / p.controller.sample_period_s);
  double sum = 0.0, relief = 0.0;
  long used = 0;
  for (long k = 0; k < n; ++k) {
    (void)plant.step(in);
    if (k < 2 * n / 3) continue;
    sum += plant.truth().system[0].hp_flow_m3_s;
    relief += plant.truth().system[0].relief_m3_s;
    ++used;
  }
  // The plant check: with HS01's relief valve open the measurement is not the tare (the state
  // of include/ehsa/plant/README.md; on seed 2 it turned a 4 l/min tare at 0 C into 27 l/min).
  if (relief / static_cast<double>(used) > kReliefWindowLimitM3S) return kNaN;
  return sum / static_cast<double>(used);
}

// Each calibration quantity is the median of three runs on their own noise and load streams:
// one run of seed 2's calibration once came out far off (F_fo2's clean feature, kappa 6.4 for
// the closed form's 1.2), where a single window on the plant decided the whole chain's law.
constexpr std::uint64_t kCalibrationRepeats = 3;
// The median of the finite values among three (NaN: a run the plant check rejected).
double median3(double a, double b, double c) {
  const bool fa = std::isfinite(a), fb = std::isfinite(b), fc = std::isfinite(c);
  if (fa && fb && fc) return std::max(std::min(a, b), std::min(std::max(a, b), c));
  if (fa && fb) return 0.5 * (a + b);
  if (fa && fc) return 0.5 * (a + c);
  if (fb && fc) return 0.5 * (b + c);
  return fa ? a : (fb ? b : (fc ? c : kNaN));
}

double tare_flow(const plant::HeliParams& base, const HeliCampaignConfig& c, double temp_k) {
  double v[kCalibrationRepeats];
  for (std::uint64_t r = 0; r < kCalibrationRepeats; ++r) v[r] = tare_flow_once(base, c, temp_k, r);
  return median3(v[0], v[1], v[2]);
}

ReferenceWindow reference_median(const plant::HeliParams& base, const HeliCampaignConfig& c, double tare,
                                 double tare_exponent, const std::array<double, kHeliSolutions>& turbulent,
                                 double clogging, const plant::MissionSegment& segment, bool flow_gate = true) {
  ReferenceWindow w[kCalibrationRepeats];
  for (std::uint64_t r = 0; r < kCalibrationRepeats; ++r)
    w[r] = reference_features(base, c, tare, tare_exponent, turbulent, clogging, segment, flow_gate, r);
  ReferenceWindow out;
  out.mean_flow_m3_s = median3(w[0].mean_flow_m3_s, w[1].mean_flow_m3_s, w[2].mean_flow_m3_s);
  for (std::size_t s = 0; s < kHeliSolutions; ++s) out.feature[s] = median3(w[0].feature[s], w[1].feature[s], w[2].feature[s]);
  return out;
}

// Degraded history `id` runs at the accelerated wear.
bool accelerated(const HeliCampaignConfig& c, int id) { return c.accelerated_every > 0 && id % c.accelerated_every == 0; }

// Per-history draws (3.7 step 1), its own stream: fixed order pump, capacity, seals.
struct HistoryDraw {
  double pump = 1.0, capacity = 1.0, seal = 1.0, acceleration = 1.0;
};
HistoryDraw draw_history(const HeliCampaignConfig& c, bool degraded, int id) {
  const std::uint64_t index = static_cast<std::uint64_t>(id) * 2 + (degraded ? 0 : 1);
  core::Rng rng(c.seed, kHeliCampaignStream + index);
  HistoryDraw d;
  d.pump = std::exp(rng.normal(0.0, c.pump_wear_log_sd));
  d.capacity = rng.uniform(1.0 - c.capacity_spread, 1.0 + c.capacity_spread);
  d.seal = std::max(0.0, rng.normal(1.0, c.seal_wear_rel_sd));
  if (degraded && accelerated(c, id)) d.acceleration = c.acceleration;
  if (!degraded) d.pump = d.seal = 0.0;  // healthy: no wear, no debris
  return d;
}

// The life's observer: HS01's frames into the two engines, window by window; one row per flight.
template <class Engine>
class EngineFeed final : public plant::LifeObserver {
 public:
  EngineFeed(std::array<std::unique_ptr<Engine>, kHeliSolutions>& engines, HeliHistoryResult& out,
             std::array<ScoredSeries, kHeliSolutions>& series, double c_eol, double window_s,
             const HeliPumpWearEstimate& pump_wear)
      : engines_(engines), out_(out), series_(series), c_eol_(c_eol), window_s_(window_s), pump_wear_(pump_wear) {}

  void on_sample(const plant::HeliPlant& plant, const plant::HeliInputs& in, const plant::HeliSensorFrame& s,
                 const plant::LifeWindow& w, bool first) override {
    if (first) {
      ++window_id_;
      if (w.window == 0) start_flight(plant, w);
    }
    relief_sum_m3_ += plant.truth().system[0].relief_m3_s * plant.params().controller.sample_period_s;
    plant::HeliFrameContext ctx;
    // The usage clock runs through the flight: its windows are spread over it.
    ctx.usage_h = w.usage_h + w.duration_h * static_cast<double>(w.window) / static_cast<double>(w.windows);
    ctx.phase = core::Phase::kFlight;
    ctx.window_id = window_id_;
    const core::SensorFrame f = plant::to_sensor_frame(s, plant::stroke_commands(plant.model(), in.command), ctx);
    for (std::size_t k = 0; k < engines_.size(); ++k) (void)engines_[k]->step(f, reports_[k]);
  }

  void on_window_end(const plant::LifeWindow& w) override {
    // A plant check: HS01's relief valve passes nothing in normal operation (its cracking is
    // above the compensator's dead-head); a window with more than 0.5 l/min through it on
    // average is counted (the feature of such a window sees a wrong flow split).
    if (relief_sum_m3_ > kReliefWindowLimitM3S * window_s_) ++out_.relief_windows;
    relief_sum_m3_ = 0.0;
    for (std::size_t k = 0; k < engines_.size(); ++k) {
      engine::HealthReport& r = reports_[k];
      (void)engines_[k]->end_window(r);
      const engine::ChainReport& ch = r.chains[0];
      // Read before the prediction runs: continue_prediction() clears feature_new.
      if (ch.feature_new) row_.feature[k] = ch.feature;
      while (r.status & engine::kHealthPredictionPending) (void)engines_[k]->continue_prediction(r);
      row_.alarm[k] = ch.alarm;
      row_.indicator_mean[k] = ch.prognosis_active ? ch.fault_mean : kNaN;
      if constexpr (std::is_same_v<Engine, engine::PhmClogEngine>) {
        if (ch.prognosis_active) {
          const auto& f = engines_[k]->filter();
          row_.clog_mean[k] = f.mean(prognosis::ClogGrowthModel::kC);
          row_.clog_sd[k] = std::sqrt(f.variance(prognosis::ClogGrowthModel::kC));
          const HeliPumpWearEstimate& e = pump_wear_;
          const double hp = prognosis::filter_deposit_m3(e.packing, e.capacity_m3, row_.clog_mean[k]);
          prognosis::PumpWearTerms t{hp, hp * e.lp_share / e.hp_share, 0.0, 0.0, e.fines_share};
          row_.pump_worn_estimate_m3[k] = prognosis::pump_wear_volume_m3(t);
        }
      }
      const double usage = w.usage_h + w.duration_h * static_cast<double>(w.window) / static_cast<double>(w.windows);
      if (ch.rul_valid && ch.rul_reference_usage_h == usage && engines_[k]->predictor().done() &&
          w.window == w.windows - 1) {
        row_.rul_median_h[k] = ch.rul_median_h;
        row_.rul_lower_h[k] = ch.rul_lower_h;
        row_.rul_upper_h[k] = ch.rul_upper_h;
        series_[k].predictions.push_back(prediction_from(*engines_[k], usage));
        series_[k].has_point.push_back(std::isfinite(engines_[k]->predictor().rul().median));
      }
    }
    if (w.window == w.windows - 1 && !w.after_install) {
      ++out_.monitored_flights;
      for (std::size_t k = 0; k < engines_.size(); ++k) {
        series_[k].times.push_back(w.usage_h);
        series_[k].alarm.push_back(row_.alarm[k]);
        series_[k].size.push_back(row_.clogging);
      }
    }
  }

  bool on_flight_end(const plant::FlightRecord& r) override {
    out_.flights.push_back(row_);
    if (out_.degraded && r.hp_clogging >= c_eol_) {
      // The truth end of life, interpolated between the flight's start and end clogging.
      const double c0 = row_.clogging, c1 = r.hp_clogging;
      const double t0 = row_.usage_h, t1 = r.fh;
      out_.eol_h = c1 > c0 ? t0 + (t1 - t0) * (c_eol_ - c0) / (c1 - c0) : t1;
      return false;
    }
    return true;
  }

 private:
  void start_flight(const plant::HeliPlant& plant, const plant::LifeWindow& w) {
    row_ = HeliFlightRow{};
    row_.usage_h = w.usage_h;
    row_.clogging = plant.condition().hp_clogging[0];
    row_.pump_worn_m3 = plant.slow_states().pump_worn_m3(0);
    row_.ambient_temp_k = plant.condition().temp_k[0];
    for (std::size_t k = 0; k < kHeliSolutions; ++k) {
      row_.feature[k] = row_.indicator_mean[k] = kNaN;
      row_.clog_mean[k] = row_.clog_sd[k] = row_.pump_worn_estimate_m3[k] = kNaN;
      row_.rul_median_h[k] = row_.rul_lower_h[k] = row_.rul_upper_h[k] = kNaN;
    }
  }

  std::array<std::unique_ptr<Engine>, kHeliSolutions>& engines_;
  HeliHistoryResult& out_;
  std::array<ScoredSeries, kHeliSolutions>& series_;
  double c_eol_;
  double window_s_ = 0.0;
  double relief_sum_m3_ = 0.0;
  HeliPumpWearEstimate pump_wear_;
  std::array<engine::HealthReport, kHeliSolutions> reports_{};
  HeliFlightRow row_{};
  std::uint16_t window_id_ = 0;
};

template <class Engine>
HeliHistoryResult run_heli_history(const plant::HeliParams& base, const HeliCampaignConfig& c,
                                   const std::array<engine::EngineConfig, kHeliSolutions>& ec,
                                   const HeliPumpWearEstimate& pump_wear, bool degraded, int id) {
  HeliHistoryResult out;
  out.id = id;
  out.degraded = degraded;
  const HistoryDraw d = draw_history(c, degraded, id);
  out.acceleration = d.acceleration;
  out.pump_wear_factor = d.pump;
  out.capacity_factor = d.capacity;
  out.seal_wear_factor = d.seal;
  plant::HeliParams p = window_params(base, c);
  p.debris.pump_wear_coef_m3_n_m *= d.pump;
  p.hp_filter.capacity_m3 *= d.capacity;
  p.piston_seal.wear_coef_m3_n_m *= d.seal;
  p.gland_seal.wear_coef_m3_n_m *= d.seal;
  const std::uint64_t seed = c.seed * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(id) * 2 + (degraded ? 1 : 0);
  std::array<std::unique_ptr<Engine>, kHeliSolutions> engines;
  for (std::size_t k = 0; k < engines.size(); ++k) {
    engine::EngineConfig cfg = ec[k];
    cfg.chains[0].filter.seed = seed + k;
    engines[k] = std::make_unique<Engine>();
    if (const core::Status s = engines[k]->init(cfg); s != core::Status::kOk) {
      out.failed = true;
      out.failure_message = std::string("engine refused the configuration: ") + core::to_string(s);
      return out;
    }
  }
  std::array<ScoredSeries, kHeliSolutions> series;
  for (auto& s : series) {
    s.degraded = degraded;
    s.onset_h = 0.0;  // the element clogs from its installation on
  }
  plant::LifeSettings ls;
  ls.flight_hours = degraded ? c.max_fh : c.healthy_fh;
  ls.window_s = c.window_s;
  ls.acceleration = d.acceleration;
  ls.seed = c.seed;
  ls.history = static_cast<std::uint64_t>(id) * 2 + (degraded ? 0 : 1);
  ls.replace_hp_clogging = 10.0;  // the history ends at the element's end of life
  ls.install_windows = c.baseline_windows;
  ls.window_segment = c.window_segment;
  EngineFeed<Engine> feed(engines, out, series, c.c_eol, c.window_s, pump_wear);
  try {
    (void)plant::run_life(p, ls, &feed);
  } catch (const std::exception& e) {
    out.failed = true;
    out.failure_message = e.what();
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    series[k].eol_h = out.eol_h;
    out.metrics[k] = score_series(series[k], c.metrics);
    out.alarm_raised[k] = !series[k].alarm.empty() && series[k].alarm.back() ? 1 : 0;
  }
  // A degraded history that never reached its end of life has no truth to score prognosis on.
  if (degraded && !std::isfinite(out.eol_h) && !out.failed) {
    out.failed = true;
    out.failure_message = "the element did not reach its end of life within max_fh";
  }
  return out;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

using Json = nlohmann::ordered_json;

Json real(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json aggregate_json(const AggregateMetrics& a, int healthy_flights_alarm, int healthy_flights) {
  Json j;
  j["degraded"] = a.degraded;
  j["healthy"] = a.healthy;
  j["failed_histories"] = a.failed_histories;
  j["detected"] = a.detected;
  j["missed"] = a.missed;
  j["false_alarms_healthy_histories"] = a.false_alarms_healthy;
  j["healthy_monitored_flights"] = healthy_flights;
  j["healthy_flights_raising_an_alarm"] = healthy_flights_alarm;
  j["mean_clogging_at_detection"] = real(a.detected > 0 ? a.mean_leak_fraction_at_detection : kNaN);
  j["mean_detection_lead_h"] = real(a.detected > 0 ? a.mean_detection_lead_h : kNaN);
  j["horizons_found"] = a.horizons_found;
  j["mean_prognostic_horizon_h"] = real(a.horizons_found > 0 ? a.mean_prognostic_horizon_h : kNaN);
  j["alpha_lambda_evaluated"] = a.alpha_lambda_evaluated;
  j["alpha_lambda_passed"] = a.alpha_lambda_passed;
  j["mean_ra_at_lambda"] = real(a.alpha_lambda_evaluated > 0 ? a.mean_ra_at_lambda : kNaN);
  j["mean_cra"] = real(a.alpha_lambda_evaluated > 0 ? a.mean_cra : kNaN);
  j["mean_abs_rul_error_at_lambda_h"] = real(a.alpha_lambda_evaluated > 0 ? a.mean_abs_rul_error_at_lambda_h : kNaN);
  return j;
}

}  // namespace

const char* heli_solution_name(int solution) { return solution == 0 ? "solution-01" : "solution-02"; }

HeliCalibration calibrate_heli_features(const plant::HeliParams& p, const HeliCampaignConfig& c) {
  HeliCalibration cal;
  cal.tare_flow_m3_s = tare_flow(p, c, kT40);
  if (!std::isfinite(cal.tare_flow_m3_s))
    throw std::runtime_error("heli campaign: every tare measurement at 40 C had HS01's relief valve open");
  // The tare's change with the oil: measured at rest at 0 C too, as a power of mu_40 / mu(T).
  if (c.tare_temperature) {
    const double t0 = 273.15;
    const double ratio = features::filter_viscosity_ratio(extractor_config(c, 0.0, 0.0, 0.0, p, 1), t0);
    const double e = std::log(tare_flow(p, c, t0) / cal.tare_flow_m3_s) / std::log(ratio);
    // Between a turbulent tare (0: null flows through sharp edges) and a laminar one (1: leaks);
    // outside, the measurement is not the tare's (0 when none was valid).
    cal.tare_viscosity_exponent = std::isfinite(e) ? std::clamp(e, 0.0, 1.0) : 0.0;
  }
  // The clean element's turbulent coefficient from its data sheet (the clean drop at the rated
  // flow and its laminar share: eq. 8's b rho = (1 - f_lam) dP_clean / Q_ref^2), for both
  // solutions. Cross-check on the plant: solution 01's uncorrected clean feature against the
  // flow over the segment pool (F = a mu_40 + b rho Q at 40 C, least squares). Solution 02 has
  // no flow sensor to measure it with: its own fit over the pool's low flows (4-5 l/min, the
  // tare's level) once came out at 2.8 times the data sheet and broke its calibration.
  const std::vector<plant::PoolSegment> pool = plant::reference_segment_pool();
  if (c.turbulent_correction) {
    const plant::FilterParams& hp = p.hp_filter;
    const double b = (1.0 - hp.clean_laminar_fraction) * hp.clean_dp_pa / (hp.clean_ref_flow_m3_s * hp.clean_ref_flow_m3_s);
    cal.turbulent_coef = {b, b};
    double sq = 0.0, sf = 0.0, sqq = 0.0, sqf = 0.0;
    for (const auto& seg : pool) {
      const ReferenceWindow w = reference_median(p, c, cal.tare_flow_m3_s, cal.tare_viscosity_exponent, {0.0, 0.0},
                                                 0.0, seg.segment, false);
      const double f = w.feature[0], q = w.mean_flow_m3_s;
      sq += q;
      sf += f;
      sqq += q * q;
      sqf += q * f;
    }
    const double m = static_cast<double>(pool.size());
    cal.turbulent_coef_measured = (m * sqf - sq * sf) / (m * sqq - sq * sq);
  }
  cal.clogging = {0.0, 0.2, 0.4, 0.6, 0.8, c.hazard_c_lower, c.c_eol, c.hazard_c_upper};
  // The windows' segment (forward flight when the windows fly the drawn segments).
  const plant::MissionSegment& reference = pool[static_cast<std::size_t>(c.window_segment >= 0 ? c.window_segment : 1)].segment;
  for (double cl : cal.clogging) {
    const ReferenceWindow w = reference_median(p, c, cal.tare_flow_m3_s, cal.tare_viscosity_exponent, cal.turbulent_coef, cl, reference);
    for (int s = 0; s < kHeliSolutions; ++s)
      cal.feature[static_cast<std::size_t>(s)].push_back(w.feature[static_cast<std::size_t>(s)]);
  }
  for (std::size_t s = 0; s < kHeliSolutions; ++s) {
    const std::vector<double>& f = cal.feature[s];
    for (double v : f)
      if (!std::isfinite(v) || !(v > 0.0))
        throw std::runtime_error(std::string("heli campaign: the calibration gave no feature for ") +
                                 heli_solution_name(static_cast<int>(s)));
    // ln(F/F0 - 1) - ln c = ln kappa - n ln(1 - c): least squares in (ln kappa, n).
    double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
    int m = 0;
    for (std::size_t i = 1; i < f.size(); ++i) {
      const double rise = f[i] / f[0] - 1.0;
      if (!(rise > 0.0)) continue;
      const double x = std::log(1.0 - cal.clogging[i]);
      const double y = std::log(rise) - std::log(cal.clogging[i]);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      ++m;
    }
    const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    cal.exponent[s] = -slope;
    cal.kappa[s] = std::exp((sy - slope * sx) / m);
    const auto at = [&](double cl) {
      for (std::size_t i = 0; i < cal.clogging.size(); ++i)
        if (cal.clogging[i] == cl) return f[i];
      return kNaN;
    };
    cal.threshold[s] = at(c.c_eol);
    cal.threshold_lower[s] = std::min(at(c.hazard_c_lower), cal.threshold[s]);
    cal.threshold_upper[s] = std::max(at(c.hazard_c_upper), cal.threshold[s]);
  }
  return cal;
}

engine::EngineConfig heli_engine_config(const HeliCampaignConfig& c, const HeliCalibration& cal,
                                        const plant::HeliParams& p, int solution) {
  engine::EngineConfig e = engine::default_engine_config();
  e.sample_hz = 1.0 / p.controller.sample_period_s;
  e.temperature_channel = engine::kNoChannel;  // the feature refers itself to 40 C
  e.checks.channel_count = 0;
  const features::FilterResistanceConfig fr =
      extractor_config(c, cal.tare_flow_m3_s, cal.tare_viscosity_exponent,
                       cal.turbulent_coef[static_cast<std::size_t>(solution)], p, solution);
  const auto add = [&](std::uint8_t ch, double lo, double hi) {
    engine::ScreenedChannel& s = e.checks.channels[e.checks.channel_count++];
    s.channel = ch;
    s.role = engine::ChannelRole::kRequired;
    s.limits = engine::ChannelLimits{lo, hi, kInf, 0.0, 0};
  };
  add(fr.dp_channel, -1e7, 1e7);    // Pa: beyond any transducer's range
  add(fr.temp_channel, 200.0, 450.0);  // K
  if (solution == 0) {
    add(fr.flow_channel, -1.0, 1.0);  // m^3/s
  } else {
    for (std::uint32_t j = 0; j < fr.rod_count; ++j) add(fr.rod_channel[j], -1.0, 1.0);  // m
  }
  engine::ChainConfig& ch = e.chains[0];
  ch.window_phase = core::Phase::kFlight;
  ch.feature_kind = features::FeatureKind::kFilterResistance;
  ch.filter_resistance = fr;
  ch.detector.direction = detect::Direction::kRising;
  ch.detector.baseline_count = static_cast<std::size_t>(c.baseline_windows);
  ch.detector.min_relative_sd = c.detector_min_relative_sd[static_cast<std::size_t>(solution)];
  const auto s = static_cast<std::size_t>(solution);
  ch.failure.units = engine::ThresholdUnits::kFeature;
  ch.failure.mean = cal.threshold[s];
  ch.failure.lower = cal.threshold_lower[s];
  ch.failure.upper = cal.threshold_upper[s];
  ch.failure.sd = 0.25 * (cal.threshold_upper[s] - cal.threshold_lower[s]);
  ch.growth_form = c.growth_form;
  // The clogging model's measurement law h(c), as the calibration measured it.
  ch.clog_kappa = cal.kappa[s];
  ch.clog_exponent = std::clamp(cal.exponent[s], 0.0, 4.0);
  ch.growth_rate_prior_mean = 0.0;
  ch.growth_rate_prior_sd = c.growth_rate_prior_sd;
  ch.growth_noise_sd_per_sqrt_h = c.growth_noise_sd_per_sqrt_h;
  ch.measurement_sd_relative = c.measurement_sd_relative;
  ch.filter.particle_count = c.particles;
  ch.prediction_dt_h = c.prediction_dt_h;
  ch.horizon_steps = c.horizon_steps;
  // The grid scales with the remaining life (accelerated lives are 10x shorter).
  ch.prediction_span_factor = 3.0;
  ch.prediction_dt_min_h = 0.05;
  ch.prediction_dt_max_h = 20.0;
  e.prediction_budget = 1u << 30;  // the campaign runs each prediction to completion
  return e;
}

HeliCampaignResult run_heli_campaign(const plant::HeliParams& p, const HeliCampaignConfig& c) {
  check_config(c);
  return run_heli_campaign(p, c, calibrate_heli_features(p, c));
}

HeliCampaignResult run_heli_campaign(const plant::HeliParams& p, const HeliCampaignConfig& c,
                                     const HeliCalibration& calibration) {
  check_config(c);
  HeliCampaignResult r;
  r.calibration = calibration;
  for (int s = 0; s < kHeliSolutions; ++s) {
    r.engine_config[static_cast<std::size_t>(s)] = heli_engine_config(c, r.calibration, p, s);
    const core::Status st = c.growth_form == prognosis::GrowthForm::kClogging
                                ? std::make_unique<engine::PhmClogEngine>()->init(r.engine_config[static_cast<std::size_t>(s)])
                                : std::make_unique<engine::PhmEngine>()->init(r.engine_config[static_cast<std::size_t>(s)]);
    if (st != core::Status::kOk)
      throw std::invalid_argument(std::string("heli campaign: the engine refuses the ") + heli_solution_name(s) +
                                  " configuration: " + core::to_string(st));
  }
  {
    const plant::DebrisTable t = plant::make_debris_table(p.debris.hp, p.debris.lp, p.debris.seal, p.debris.pump);
    r.pump_wear.hp_share = t.pump.hp;
    r.pump_wear.lp_share = t.pump.lp;
    r.pump_wear.fines_share = t.pump.fines;
    r.pump_wear.packing = p.hp_filter.packing;
    r.pump_wear.capacity_m3 = p.hp_filter.capacity_m3;
  }
  const int n = c.degraded_histories + c.healthy_histories;
  r.histories.resize(static_cast<std::size_t>(n));
  // Longest first on a shared queue: the degraded histories at natural wear (300-550 FH), the
  // healthy ones (healthy_fh), then the accelerated ones (30-40 FH). Dealt round robin, with
  // accelerated_every = 2 one worker got every accelerated history and the other every long
  // one (10 + 10 on 2 jobs: 111 % CPU over a 25 min run).
  std::vector<int> order;
  for (int i = 0; i < c.degraded_histories; ++i)
    if (!accelerated(c, i)) order.push_back(i);
  for (int i = c.degraded_histories; i < n; ++i) order.push_back(i);
  for (int i = 0; i < c.degraded_histories; ++i)
    if (accelerated(c, i)) order.push_back(i);
  detail::run_queue(c.jobs, order, [&](int i) {
    const bool degraded = i < c.degraded_histories;
    const int id = degraded ? i : i - c.degraded_histories;
    r.histories[static_cast<std::size_t>(i)] =
        c.growth_form == prognosis::GrowthForm::kClogging
            ? run_heli_history<engine::PhmClogEngine>(p, c, r.engine_config, r.pump_wear, degraded, id)
            : run_heli_history<engine::PhmEngine>(p, c, r.engine_config, r.pump_wear, degraded, id);
  });
  for (std::size_t s = 0; s < kHeliSolutions; ++s) {
    std::vector<ScoredHistory> scored;
    for (const auto& h : r.histories) scored.push_back({h.failed, h.degraded, h.eol_h, h.metrics[s]});
    r.aggregate[s] = aggregate_scored(scored);
  }
  // The pump-wear estimate against truth at three points of each degraded life.
  for (std::size_t s = 0; s < kHeliSolutions; ++s) {
    for (std::size_t q = 0; q < kPumpWearPoints; ++q) {
      double sum = 0.0, sum_abs = 0.0;
      int n_ok = 0;
      for (const auto& h : r.histories) {
        if (!h.degraded || h.failed || !std::isfinite(h.eol_h)) continue;
        const double t = kPumpWearLifeFractions[q] * h.eol_h;
        const HeliFlightRow* best = nullptr;
        for (const auto& row : h.flights)
          if (row.usage_h <= t && std::isfinite(row.pump_worn_estimate_m3[s]) && row.pump_worn_m3 > 0.0) best = &row;
        if (best == nullptr) continue;
        const double e = best->pump_worn_estimate_m3[s] / best->pump_worn_m3 - 1.0;
        sum += e;
        sum_abs += std::fabs(e);
        ++n_ok;
      }
      r.pump_wear_error_mean[s][q] = n_ok > 0 ? sum / n_ok : kNaN;
      r.pump_wear_error_abs[s][q] = n_ok > 0 ? sum_abs / n_ok : kNaN;
      r.pump_wear_histories[s][q] = n_ok;
    }
  }
  for (const auto& h : r.histories) {
    if (h.degraded || h.failed) continue;
    r.healthy_monitored_flights += h.monitored_flights;
    for (std::size_t s = 0; s < kHeliSolutions; ++s) r.healthy_flights_with_new_alarm[s] += h.alarm_raised[s];
  }
  return r;
}

std::string heli_results_markdown(const HeliCampaignResult& r, const HeliCampaignConfig& c) {
  std::ostringstream o;
  char b[256];
  o << "| metric (definition) | seed 01 | ours 01 (F_fo1) | seed 02 | ours 02 (F_fo2) |\n|---|---|---|---|---|\n";
  const AggregateMetrics& a = r.aggregate[0];
  const AggregateMetrics& z = r.aggregate[1];
  const auto pct = [](double v) { return std::isfinite(v) ? std::to_string(static_cast<int>(std::lround(100.0 * v))) + " %" : std::string("-"); };
  std::snprintf(b, sizeof b, "| clogging ratio at detection (truth c at the first latched alarm, mean) | 54 %% | %s | 57 %% | %s |\n",
                pct(a.detected ? a.mean_leak_fraction_at_detection : kNaN).c_str(),
                pct(z.detected ? z.mean_leak_fraction_at_detection : kNaN).c_str());
  o << b;
  std::snprintf(b, sizeof b, "| detected / degraded histories | - | %d / %d | - | %d / %d |\n", a.detected, a.degraded,
                z.detected, z.degraded);
  o << b;
  std::snprintf(b, sizeof b,
                "| prognostic horizon (h; Saxena, constant band +/- %.2g t_EoL, beta %.2g, first entry; mean over "
                "histories where found) | 150 h | %.1f h (%d of %d) | 122 h | %.1f h (%d of %d) |\n",
                c.metrics.horizon_alpha, c.metrics.beta, a.mean_prognostic_horizon_h, a.horizons_found, a.degraded,
                z.mean_prognostic_horizon_h, z.horizons_found, z.degraded);
  o << b;
  std::snprintf(b, sizeof b,
                "| RA at lambda %.2g (median RUL; mean over histories) | 78.5 %% | %.1f %% | 75.2 %% | %.1f %% |\n",
                c.metrics.lambda, 100.0 * a.mean_ra_at_lambda, 100.0 * z.mean_ra_at_lambda);
  o << b;
  std::snprintf(b, sizeof b, "| alpha-lambda (%.2g, %.2g), beta %.2g: passed / evaluated | - | %d / %d | - | %d / %d |\n",
                c.metrics.alpha_lambda_alpha, c.metrics.lambda, c.metrics.beta, a.alpha_lambda_passed,
                a.alpha_lambda_evaluated, z.alpha_lambda_passed, z.alpha_lambda_evaluated);
  o << b;
  {
    std::string cells[kHeliSolutions];
    for (std::size_t s = 0; s < kHeliSolutions; ++s) {
      for (std::size_t q = 0; q < kPumpWearPoints; ++q) {
        char e[64];
        std::snprintf(e, sizeof e, "%s%+.1f %%", q ? " / " : "", 100.0 * r.pump_wear_error_mean[s][q]);
        cells[s] += std::isfinite(r.pump_wear_error_mean[s][q]) ? e : (q ? " / -" : "-");
      }
    }
    std::snprintf(b, sizeof b,
                  "| IVHM pump worn volume (eq. 23), mean error at 50 / 75 / 95 %% of life | - | %s | - | %s |\n",
                  cells[0].c_str(), cells[1].c_str());
    o << b;
  }
  std::snprintf(b, sizeof b,
                "| healthy: histories with a false alarm; flights raising one / monitored flights | - | %d of %d; %d / %d "
                "| - | %d of %d; %d / %d |\n",
                a.false_alarms_healthy, a.healthy, r.healthy_flights_with_new_alarm[0], r.healthy_monitored_flights,
                z.false_alarms_healthy, z.healthy, r.healthy_flights_with_new_alarm[1], r.healthy_monitored_flights);
  o << b;
  return o.str();
}

std::vector<std::string> write_heli_campaign(const HeliCampaignResult& r, const HeliCampaignConfig& c,
                                             const std::string& out_dir, double wall_s) {
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> written;
  const auto open = [&](const std::string& name, std::ofstream& f) {
    const std::string path = out_dir + "/" + name;
    f.open(path, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot open '" + path + "'");
    written.push_back(path);
  };
  {
    std::ofstream f;
    open("heli_histories.csv", f);
    f << "population,id,acceleration,eol_h,usage_h,true_rul_h,clogging,pump_worn_m3,ambient_temp_k";
    for (int s = 1; s <= kHeliSolutions; ++s)
      for (const char* col : {"feature", "alarm", "indicator_mean", "rul_median_h", "rul_lower_h", "rul_upper_h",
                              "clog_mean", "clog_sd", "pump_worn_estimate_m3"})
        f << ",s0" << s << '_' << col;
    f << '\n';
    for (const auto& h : r.histories) {
      for (const auto& row : h.flights) {
        f << (h.degraded ? "degraded" : "healthy") << ',' << h.id << ',' << h.acceleration << ',' << num(h.eol_h) << ','
          << num(row.usage_h) << ',' << num(h.eol_h - row.usage_h) << ',' << num(row.clogging) << ','
          << num(row.pump_worn_m3) << ',' << num(row.ambient_temp_k);
        for (std::size_t s = 0; s < kHeliSolutions; ++s)
          f << ',' << num(row.feature[s]) << ',' << (row.alarm[s] ? 1 : 0) << ',' << num(row.indicator_mean[s]) << ','
            << num(row.rul_median_h[s]) << ',' << num(row.rul_lower_h[s]) << ',' << num(row.rul_upper_h[s]) << ','
            << num(row.clog_mean[s]) << ',' << num(row.clog_sd[s]) << ',' << num(row.pump_worn_estimate_m3[s]);
        f << '\n';
      }
    }
    if (!f) throw std::runtime_error("write failed: heli_histories.csv");
  }
  {
    Json doc;
    doc["system"] = "heli";
    Json cfg;
    cfg["degraded_histories"] = c.degraded_histories;
    cfg["healthy_histories"] = c.healthy_histories;
    cfg["seed"] = c.seed;
    cfg["accelerated_every"] = c.accelerated_every;
    cfg["acceleration"] = c.acceleration;
    cfg["c_eol"] = c.c_eol;
    cfg["hazard_c"] = {c.hazard_c_lower, c.hazard_c_upper};
    cfg["window_s"] = c.window_s;
    cfg["baseline_windows"] = c.baseline_windows;
    cfg["broadband_scale"] = c.broadband_scale;
    cfg["particles"] = c.particles;
    cfg["growth_form"] = c.growth_form == prognosis::GrowthForm::kClogging ? "clogging" : "indicator growth model";
    cfg["metrics"] = {{"alpha", c.metrics.alpha_lambda_alpha}, {"lambda", c.metrics.lambda},
                      {"beta", c.metrics.beta}, {"horizon_alpha", c.metrics.horizon_alpha}};
    doc["config"] = cfg;
    Json cal;
    cal["tare_flow_m3_s"] = r.calibration.tare_flow_m3_s;
    cal["tare_viscosity_exponent"] = r.calibration.tare_viscosity_exponent;
    cal["turbulent_coef_pa_s2_m6"] = r.calibration.turbulent_coef;
    cal["turbulent_coef_measured_01_pa_s2_m6"] = real(r.calibration.turbulent_coef_measured);
    cal["clogging"] = r.calibration.clogging;
    for (int s = 0; s < kHeliSolutions; ++s) {
      const auto k = static_cast<std::size_t>(s);
      cal[heli_solution_name(s)] = {{"feature", r.calibration.feature[k]},
                                    {"kappa", r.calibration.kappa[k]},
                                    {"exponent", r.calibration.exponent[k]},
                                    {"threshold", r.calibration.threshold[k]},
                                    {"threshold_lower", r.calibration.threshold_lower[k]},
                                    {"threshold_upper", r.calibration.threshold_upper[k]}};
    }
    doc["calibration"] = cal;
    for (int s = 0; s < kHeliSolutions; ++s) {
      const auto k = static_cast<std::size_t>(s);
      Json a = aggregate_json(r.aggregate[k], r.healthy_flights_with_new_alarm[k], r.healthy_monitored_flights);
      Json pw = Json::array();
      for (std::size_t q = 0; q < kPumpWearPoints; ++q)
        pw.push_back({{"life_fraction", kPumpWearLifeFractions[q]},
                      {"mean_error", real(r.pump_wear_error_mean[k][q])},
                      {"mean_abs_error", real(r.pump_wear_error_abs[k][q])},
                      {"histories", r.pump_wear_histories[k][q]}});
      a["pump_wear_estimate"] = pw;
      doc[heli_solution_name(s)] = a;
    }
    Json hs = Json::array();
    for (const auto& h : r.histories) {
      Json j;
      j["population"] = h.degraded ? "degraded" : "healthy";
      j["id"] = h.id;
      j["acceleration"] = h.acceleration;
      j["eol_h"] = real(h.eol_h);
      j["flights"] = h.flights.size();
      j["relief_windows"] = h.relief_windows;
      j["failed"] = h.failed;
      if (h.failed) j["failure"] = h.failure_message;
      for (int s = 0; s < kHeliSolutions; ++s) {
        const HistoryMetrics& m = h.metrics[static_cast<std::size_t>(s)];
        j[heli_solution_name(s)] = {{"detected", m.detected},
                                    {"detection_h", real(m.detected ? m.detection_h : kNaN)},
                                    {"clogging_at_detection", real(m.detected ? m.leak_fraction_at_detection : kNaN)},
                                    {"false_alarm", m.false_alarm},
                                    {"predictions", m.predictions},
                                    {"prognostic_horizon_h", real(m.horizon_found ? m.prognostic_horizon_h : kNaN)},
                                    {"alpha_lambda_pass", m.alpha_lambda_pass},
                                    {"ra_at_lambda", real(m.alpha_lambda_evaluated ? m.ra_at_lambda : kNaN)},
                                    {"rul_error_at_lambda_h", real(m.alpha_lambda_evaluated ? m.rul_error_at_lambda_h : kNaN)}};
      }
      hs.push_back(j);
    }
    doc["histories"] = hs;
    doc["wall_s"] = wall_s;
    std::ofstream f;
    open("summary.json", f);
    f << doc.dump(1) << '\n';
    if (!f) throw std::runtime_error("write failed: summary.json");
  }
  {
    std::ofstream f;
    open("results.md", f);
    f << heli_results_markdown(r, c);
    if (!f) throw std::runtime_error("write failed: results.md");
  }
  return written;
}

}  // namespace ehsa::campaign
