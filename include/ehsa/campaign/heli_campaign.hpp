#pragma once
// The helicopter campaign (seed 001 sec. 6, issue 11; HELICOPTER.md 3.7 and 4): life histories
// of the helicopter plant through flight windows (plant/heli/life.hpp), HS01's sensed channels
// into two engines, one per solution of the seed:
//   solution 01 (local):      F_fo1, the HP filter's dP over the virtual flow sensor's flow;
//   solution 02 (integrated): F_fo2, the same dP over sum A_i |x_dot_i| + Q_tare from the four
//                             rod LVDTs (no sensor added to the PCM).
// Each engine: the detector on a baseline of the first windows after the element's
// installation (the seed's 100), then the particle filter from detection and the RUL to the
// failure threshold (the HP element's end of life, the 70 psid condition at reference flow and
// 40 C, mapped into feature units by a calibration on the plant; see HeliCalibration).
//
// Histories (3.7 steps 1-2, 6): per history its own generator (stream kHeliCampaignStream +
// index, so results do not depend on the number of jobs) draws the pump's wear coefficient
// (log-normal), the HP element's dirt capacity (uniform +/- capacity_spread) and the seals' wear
// coefficients (normal); every accelerated_every-th degraded history multiplies the wear by
// `acceleration`. A degraded history runs from a new element to the truth end of life (the
// first flight whose end clogging reaches c_eol; t_EoL interpolated in flight hours). Healthy
// histories keep every wear at 0 (no debris: the element stays clean) for healthy_fh.
//
// Not yet here (issue 11): the F_Aw1 seal chains, the IVHM pump-wear fusion,
// element replacements inside a history, and more than one window per flight.
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "ehsa/campaign/scoring.hpp"
#include "ehsa/engine/phm_engine.hpp"
#include "ehsa/plant/heli/params.hpp"

namespace ehsa::campaign {

inline constexpr int kHeliSolutions = 2;  ///< 0: solution 01 (F_fo1), 1: solution 02 (F_fo2)
inline constexpr std::uint64_t kHeliCampaignStream = 0x4e11ca3ULL;
const char* heli_solution_name(int solution);  ///< "solution-01", "solution-02"

struct HeliCampaignConfig {
  int degraded_histories = 10;
  int healthy_histories = 10;
  std::uint64_t seed = 1;
  int jobs = 1;                  ///< worker threads (results do not depend on it)
  int accelerated_every = 2;     ///< degraded history i is accelerated when i % this == 0 (0: none)
  double acceleration = 10.0;    ///< wear multiplier of the accelerated histories [E] 3.7: x10-x50
  // End of life and the hazard zone (HELICOPTER.md 3.3, 7: n = 1, c_EoL 0.9; 60-80 psid).
  double c_eol = 0.9;
  double hazard_c_lower = 0.883;
  double hazard_c_upper = 0.913;
  double max_fh = 1500.0;        ///< a degraded history that has not failed by then stops (FH)
  double healthy_fh = 150.0;     ///< length of a healthy history (FH)
  // Windows (3.7 step 3): one per flight; the first flight on a new element flies the
  // baseline's windows.
  double window_s = 2.0;         ///< fast-plant window (s)
  double settle_s = 0.5;         ///< samples ignored at a window's start (s): the rod-speed
                                 ///< derivatives' start-up; the 0.5 Hz low-passes of dP and Q
                                 ///< start together, so their ratio needs none
  int baseline_windows = 100;    ///< the detector's baseline [S sec. 6.1]
  // The windows fly each flight's manoeuvre (the reference pool's turn; plant LifeSettings::
  // window_segment): in hover and cruise HS01 delivers 4-5 l/min, the tare's level, where F_fo2's
  // rod-speed flow is mostly tare and the orifice's dP 3 % noise per sample.
  int window_segment = 2;
  double min_flow_m3_s = 8.0 / 60000.0;  ///< feature gate on the conditioned flow [E] (8 l/min)
  // Broadband airframe motion in the windows, a factor on rotor.broadband_sd_m (the N_b/rev load
  // and the frame's sine stay): it rings the rod-end modes and costs a factor 3 in plant time,
  // with no effect on the filter's dP beyond its noise (see the README's campaign section).
  double broadband_scale = 0.0;
  // Remove the clean element's turbulent drop from the feature (FilterResistanceConfig::
  // turbulent_coef_pa_s2_m6), its coefficient from the element's data sheet.
  bool turbulent_correction = true;
  // Refer the feature to 40 C with the fluid's own Walther law and density (the dynamic
  // viscosity of eq. 19) instead of the kinematic Vogel fit (FilterResistanceConfig).
  bool fluid_laws = true;
  // F_fo2's tare follows the oil (FilterResistanceConfig::tare_viscosity_exponent), measured
  // at rest at 40 C and 0 C.
  bool tare_temperature = true;
  // The detectors' repeatability floor (DetectorConfig::min_relative_sd) per solution: the
  // between-flight scatter of the clean element's feature on healthy histories of tuning
  // seeds (the README's campaign section says which and how much).
  std::array<double, kHeliSolutions> detector_min_relative_sd{0.005, 0.016};
  // Per-history draws (3.7 step 1) [E].
  double pump_wear_log_sd = 0.3;  ///< ln of the pump wear coefficient's factor
  double capacity_spread = 0.1;   ///< HP element dirt capacity factor in [1 - s, 1 + s]
  double seal_wear_rel_sd = 0.2;  ///< seal wear coefficient factor, normal (clipped at 0)
  // Chains. kClogging: the particle filter on the physical clogging ratio and its rate, seen
  // through the calibrated h(c) (PhmClogEngine, HELICOPTER.md 4.4); otherwise the growth model on
  // the indicator F / F_0 - 1 (PhmEngine).
  prognosis::GrowthForm growth_form = prognosis::GrowthForm::kClogging;
  std::size_t particles = 1000;
  double growth_rate_prior_sd = 0.1;         ///< (1/h) the accelerated lives grow at ~0.1/h
  double growth_noise_sd_per_sqrt_h = 2e-3;  ///< (1/h per sqrt(h))
  double measurement_sd_relative = 0.05;     ///< noise growth with the indicator
  double prediction_dt_h = 2.0;              ///< first prediction step (h); then scaled
  std::uint32_t horizon_steps = 300;
  MetricsConfig metrics{0.2, 0.5, 0.5, 0.2};
};

// The failure threshold in feature units and the feature's law in the clogging, measured on the
// plant at reference conditions (forward flight, 40 C, clean pump) for HS01 at each clogging of
// `clogging`, through the same extractors as the engines (with the turbulent correction, its
// coefficient from the element's data sheet, cross-checked on the plant):
//   F / F_0 - 1 = kappa c / (1 - c)^n   (HELICOPTER.md 3.3; n = 1, kappa ~ 0.96 at 30 l/min)
// fitted by least squares on ln(F / F_0 - 1) - ln c = ln kappa - n ln(1 - c). The tare of F_fo2
// is HS01's HP flow with the commands held (a ground calibration at rest).
struct HeliCalibration {
  double tare_flow_m3_s = 0.0;
  double tare_viscosity_exponent = 0.0;                 ///< F_fo2's tare (mu_40 / mu)^e; 0: off
  std::array<double, kHeliSolutions> turbulent_coef{};  ///< b rho (Pa s^2/m^6), the data sheet's; 0: off
  double turbulent_coef_measured = std::numeric_limits<double>::quiet_NaN();  ///< cross-check on the plant (01)
  std::vector<double> clogging;
  std::array<std::vector<double>, kHeliSolutions> feature;  ///< Pa s/m^3 at 40 C
  std::array<double, kHeliSolutions> kappa{}, exponent{};
  std::array<double, kHeliSolutions> threshold{}, threshold_lower{}, threshold_upper{};
};

struct HeliFlightRow {
  double usage_h = 0.0;          ///< FH at the flight's start: the state its windows fly on
  double clogging = 0.0;         ///< HS01 HP clogging during the windows (truth)
  double pump_worn_m3 = 0.0;     ///< pump 1 cumulative worn volume (truth)
  double ambient_temp_k = 0.0;
  std::array<double, kHeliSolutions> feature{};  ///< last window's feature (NaN: none)
  std::array<bool, kHeliSolutions> alarm{};
  std::array<double, kHeliSolutions> indicator_mean{};  ///< filter posterior (NaN before detection)
  // The clogging model's posterior of c (mean, sd; NaN before detection or with the indicator
  // model) and the IVHM pump-wear estimate from it (eq. 23; see HeliCampaignResult).
  std::array<double, kHeliSolutions> clog_mean{}, clog_sd{};
  std::array<double, kHeliSolutions> pump_worn_estimate_m3{};
  std::array<double, kHeliSolutions> rul_median_h{}, rul_lower_h{}, rul_upper_h{};  ///< NaN: none new
};

struct HeliHistoryResult {
  int id = 0;
  bool degraded = false;
  double acceleration = 1.0;
  double eol_h = std::numeric_limits<double>::infinity();
  double pump_wear_factor = 1.0, capacity_factor = 1.0, seal_wear_factor = 1.0;
  std::vector<HeliFlightRow> flights;
  std::array<HistoryMetrics, kHeliSolutions> metrics{};
  int monitored_flights = 0;     ///< flights after the baseline (false alarms per flight)
  std::array<int, kHeliSolutions> alarm_raised{};  ///< 1 if the latched alarm was raised
  int relief_windows = 0;        ///< plant check: windows with HS01's relief valve open (> 0.5 l/min)
  bool failed = false;
  std::string failure_message;
};

// The IVHM pump-wear estimate of seed 001 (eq. 22-23, HELICOPTER.md 4.6), from the filter chain:
//   V_w,HPF = phi_pack V_cap c^ (the element's nominal capacity: the history's own is drawn
//   +/- capacity_spread and unknown to the estimator); V_w,LPF from the model split of 3.2 (the
//   pump debris's LP share over its HP share, times V_w,HPF: there is no LP feature yet);
//   V_w,TMR = 0 (no seal chain yet; the seals supply about 2 % of a filter life, 3.6); o(V_w)
//   the pump debris's fines fraction. Then V_w,p = (V_w,HPF + V_w,LPF) / (1 - f_p).
inline constexpr std::size_t kPumpWearPoints = 3;
inline constexpr double kPumpWearLifeFractions[kPumpWearPoints] = {0.5, 0.75, 0.95};

struct HeliPumpWearEstimate {
  double hp_share = 0.0, lp_share = 0.0, fines_share = 0.0;  ///< of the pump's debris (3.2)
  double packing = 0.0, capacity_m3 = 0.0;                    ///< phi_pack, nominal V_cap
};

struct HeliCampaignResult {
  HeliCalibration calibration;
  HeliPumpWearEstimate pump_wear;
  std::array<engine::EngineConfig, kHeliSolutions> engine_config{};
  std::vector<HeliHistoryResult> histories;  ///< degraded first, then healthy, by id
  std::array<AggregateMetrics, kHeliSolutions> aggregate{};
  std::array<int, kHeliSolutions> healthy_flights_with_new_alarm{};
  // The pump-wear estimate's relative error (estimate / truth - 1) at the last flight before
  // each fraction of a degraded life, over the histories that had an estimate there.
  std::array<std::array<double, kPumpWearPoints>, kHeliSolutions> pump_wear_error_mean{}, pump_wear_error_abs{};
  std::array<std::array<int, kPumpWearPoints>, kHeliSolutions> pump_wear_histories{};
  int healthy_monitored_flights = 0;
};

HeliCalibration calibrate_heli_features(const plant::HeliParams& p, const HeliCampaignConfig& c);
// The engine of one solution (the channels of HS01, its extractor, detector and filter).
engine::EngineConfig heli_engine_config(const HeliCampaignConfig& c, const HeliCalibration& cal,
                                        const plant::HeliParams& p, int solution);
// Throws std::invalid_argument for settings out of range, before anything runs; a history
// stopped by a solver error is recorded as failed and the others go on.
HeliCampaignResult run_heli_campaign(const plant::HeliParams& p, const HeliCampaignConfig& c);
// The same with a calibration already made (calibrate_heli_features with the same plant and
// settings: the histories then give the same results as the call above).
HeliCampaignResult run_heli_campaign(const plant::HeliParams& p, const HeliCampaignConfig& c,
                                     const HeliCalibration& calibration);
// summary.json, heli_histories.csv and results.md in out_dir; returns the paths written.
std::vector<std::string> write_heli_campaign(const HeliCampaignResult& r, const HeliCampaignConfig& c,
                                             const std::string& out_dir, double wall_s);
std::string heli_results_markdown(const HeliCampaignResult& r, const HeliCampaignConfig& c);

}  // namespace ehsa::campaign
