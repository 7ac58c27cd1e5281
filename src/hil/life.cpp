#include "ehsa/hil/life.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace ehsa::hil {

namespace {
constexpr double kTwoPi = 6.283185307179586;

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("life.") + field + ": " + rule);
}

// k1 of flight i: constant over the healthy flights, then geometric up to k1_end at the last.
double k1_at(const LifeConfig& c, double i) {
  const double h = static_cast<double>(c.healthy_flights);
  const double last = static_cast<double>(c.flights) - 1.0;
  if (i <= h || last <= h) return c.k1_healthy_m3_s_pa;
  const double f = (i - h) / (last - h);
  return c.k1_healthy_m3_s_pa * std::pow(c.k1_end_m3_s_pa / c.k1_healthy_m3_s_pa, f);
}

std::uint64_t frames_for(double s, double dt_s) {
  return static_cast<std::uint64_t>(std::llround(s / dt_s));
}
}  // namespace

void validate(const LifeConfig& c) {
  require(c.flights >= 2 && c.flights <= 100000, "flights", "must be in [2, 100000]");
  require(c.healthy_flights < c.flights, "healthy_flights", "must be below flights");
  require(std::isfinite(c.flight_h) && c.flight_h > 0.0, "flight_h", "must be > 0");
  require(c.k1_healthy_m3_s_pa > 0.0 && std::isfinite(c.k1_healthy_m3_s_pa),
          "k1_healthy_m3_s_pa", "must be > 0");
  require(c.k1_end_m3_s_pa >= c.k1_healthy_m3_s_pa && std::isfinite(c.k1_end_m3_s_pa),
          "k1_end_m3_s_pa", "must be >= k1_healthy_m3_s_pa");
  require(c.k1_failure_m3_s_pa > c.k1_healthy_m3_s_pa && std::isfinite(c.k1_failure_m3_s_pa),
          "k1_failure_m3_s_pa", "must be > k1_healthy_m3_s_pa");
  require(std::isfinite(c.bit_s) && c.bit_s > 0.0 && c.bit_s <= 600.0, "bit_s",
          "must be in (0, 600]");
  require(std::isfinite(c.idle_s) && c.idle_s > 0.0 && c.idle_s <= 600.0, "idle_s",
          "must be in (0, 600]");
  require(std::isfinite(c.load_amplitude_n) && c.load_amplitude_n >= 0.0, "load_amplitude_n",
          "must be >= 0");
  require(std::isfinite(c.load_frequency_hz) && c.load_frequency_hz > 0.0, "load_frequency_hz",
          "must be > 0");
}

double failure_usage_h(const LifeConfig& c) {
  const double h = static_cast<double>(c.healthy_flights);
  const double last = static_cast<double>(c.flights) - 1.0;
  const double growth = std::log(c.k1_end_m3_s_pa / c.k1_healthy_m3_s_pa);
  if (!(growth > 0.0) || last <= h) return INFINITY;
  const double i = h + (last - h) * std::log(c.k1_failure_m3_s_pa / c.k1_healthy_m3_s_pa) / growth;
  return i * c.flight_h;
}

std::vector<FlightPlan> make_life(const LifeConfig& c) {
  validate(c);
  const double fail_h = failure_usage_h(c);
  std::vector<FlightPlan> plan(c.flights);
  for (std::uint32_t i = 0; i < c.flights; ++i) {
    FlightPlan& f = plan[i];
    f.index = i;
    // Usage counts from the first BIT at flight_h: flight i has flown i + 1 flights' worth
    // when its (post-flight) BIT runs, so usage is never 0 and always increases.
    f.usage_h = static_cast<double>(i + 1) * c.flight_h;
    f.k1_m3_s_pa = k1_at(c, static_cast<double>(i));
    f.oil_temp_k = c.oil_temp_k;
    f.true_rul_h = fail_h + c.flight_h - f.usage_h;
  }
  return plan;
}

LifeSource::LifeSource(const plant::EhsaParams& base, const LifeConfig& config)
    : config_(config),
      params_(base),
      plan_(make_life(config)),
      plant_(base, config.seed),
      dt_s_(plant_.sample_period_s()),
      bit_frames_(frames_for(config.bit_s, dt_s_)),
      idle_frames_(frames_for(config.idle_s, dt_s_)) {
  if (bit_frames_ == 0) bit_frames_ = 1;
  if (idle_frames_ == 0) idle_frames_ = 1;
}

const FlightPlan& LifeSource::flight_at(double usage_h) const {
  const double i = std::round(usage_h / config_.flight_h) - 1.0;
  if (!(i >= 0.0)) return plan_.front();
  if (i >= static_cast<double>(plan_.size())) return plan_.back();
  return plan_[static_cast<std::size_t>(i)];
}

bool LifeSource::next(core::SensorFrame& out) {
  if (flight_ >= plan_.size()) return false;
  const FlightPlan& f = plan_[flight_];
  if (in_flight_ == 0) {
    params_.leakage.k1_m3_s_pa = f.k1_m3_s_pa;
    plant_.set_params(params_);
  }
  const bool bit = in_flight_ < bit_frames_;
  plant::PlantInputs in;
  in.pos_cmd_m = 0.0;
  in.oil_temp_k = f.oil_temp_k;
  in.on_ground = true;
  if (bit) {
    const double t_s = static_cast<double>(in_flight_) * dt_s_;
    in.ext_force_n = config_.load_amplitude_n * std::sin(kTwoPi * config_.load_frequency_hz * t_s);
  }
  out = plant_.step(in);
  out.phase = bit ? core::Phase::kBit : core::Phase::kIdle;
  out.bit_id = static_cast<std::uint16_t>(f.index + 1);
  out.usage_h = f.usage_h;
  ++produced_;
  if (++in_flight_ >= frames_per_flight()) {
    in_flight_ = 0;
    ++flight_;
  }
  return true;
}

double calibrate_feature(const plant::EhsaParams& base, const LifeConfig& config,
                         double k1_m3_s_pa) {
  LifeConfig one = config;
  one.flights = 2;
  one.healthy_flights = 1;
  one.k1_healthy_m3_s_pa = k1_m3_s_pa;
  one.k1_end_m3_s_pa = k1_m3_s_pa;
  one.k1_failure_m3_s_pa = 2.0 * k1_m3_s_pa;
  LifeSource source(base, one);
  // Any valid threshold will do: only the feature of the first BIT is read.
  auto engine = std::make_unique<engine::PhmEngine>();
  engine::EngineConfig ec = hil_engine_config(config, 1.0, config.seed);
  const core::Status st = engine->init(ec);
  if (st != core::Status::kOk) {
    throw std::invalid_argument(std::string("calibrate_feature: engine configuration refused: ") +
                                core::to_string(st));
  }
  core::SensorFrame frame;
  engine::HealthReport report;
  for (std::uint64_t i = 0; i < source.frames_per_flight() + 1 && source.next(frame); ++i) {
    (void)engine->step(frame, report);
    if (report.feature_new) return report.feature;
  }
  char k1_text[32];
  std::snprintf(k1_text, sizeof k1_text, "%g", k1_m3_s_pa);
  // A configuration problem (BIT too short for the settle time and one load cycle, load too
  // small to move the spool), not a fault of the run: invalid_argument, exit code 2.
  throw std::invalid_argument(std::string("calibration BIT at k1 = ") + k1_text +
                              " m^3/(s Pa) produced no pressure-gain feature (BIT too short or "
                              "load too small? bit_s = " + std::to_string(config.bit_s) + " s)");
}

engine::EngineConfig hil_engine_config(const LifeConfig& life, double failure_feature,
                                       std::uint64_t seed) {
  engine::EngineConfig c = engine::default_engine_config();
  c.detector.baseline_count = life.healthy_flights < 2 ? 2 : life.healthy_flights;
  // The load-sweep BIT moves the spool by only a few um (healthy: about 3 um at 10 MPa, seed
  // 000 blocked-load gain): the reference 5 um spread floor would refuse every healthy BIT.
  // 1 um is still 2x the spool LVDT noise (0.5 um rms), filtered by the 5 Hz conditioning.
  c.feature.min_spool_spread_m = 1e-6;
  c.detector.window = 10;
  // The empirical 5 % quantile needs (N + 1) 0.05 >= 1, i.e. N >= 19 baseline values; a
  // shorter baseline (short test lives) uses the normal fit instead.
  if (c.detector.baseline_count < 19) c.detector.threshold_method = detect::ThresholdMethod::kNormalFit;
  c.failure.units = engine::ThresholdUnits::kFeature;
  c.failure.mean = c.failure.lower = c.failure.upper = failure_feature;
  c.failure.sd = 0.0;
  c.growth_rate_prior_mean = 0.0;
  c.growth_rate_prior_sd = 0.05;
  c.indicator_noise_sd_per_sqrt_h = 1e-3;
  c.growth_noise_sd_per_sqrt_h = 1e-3;
  c.filter.seed = seed;
  c.prediction_dt_h = life.flight_h;
  c.horizon_steps = 400;
  c.prediction_budget = 20000;
  c.rul_summary.histogram_bin_width_s = 4.0 * life.flight_h;
  c.rul_summary.histogram_bins = 50;  // <= RulSummary::kMaxHistogramBins
  return c;
}

}  // namespace ehsa::hil
