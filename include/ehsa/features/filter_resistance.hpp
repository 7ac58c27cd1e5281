#pragma once
// The helicopter's filter-clogging features (seed 001 eq. 19 and 21; HELICOPTER.md 4.1): the HP
// filter's hydraulic resistance over a window, referred to 40 C,
//
//   F_fo = mean over gated samples of |dP_f / Q| nu_40 / nu(T)      (Pa s/m^3)
//
// dP_f the filter's differential transducer, T the tank temperature, and Q the flow through the
// filter from one of three sources:
//   kFlowChannel       F_fo1: the virtual flow sensor (calibrated orifice, its offline map);
//   kRodSpeeds         F_fo2 as HELICOPTER.md fixes it: sum_i A_i |x_dot_i| + Q_tare, the rod
//                      speeds from filtered derivatives of the rod LVDTs (a double-acting
//                      actuator draws from the supply whichever way it moves), Q_tare the
//                      valves' null flows and leaks;
//   kRodSpeedsSigned   the printed eq. 21: |sum_i A_i x_dot_i| + Q_tare, beside it for the
//                      ranking (opposite motions cancel).
// dP_f and Q are low-passed (2nd order, cutoff_hz: the seed's 0.5 Hz) before the ratio; the
// samples of the first settle_s are the filters' settling; a sample counts only with the
// conditioned Q at or above min_flow_m3_s (at low flow the orifice's dP is in the noise) and T
// at or above min_temp_k (the cold-oil lockout of the filter indicator). With the rod-speed
// sources the rod derivatives start at rest at the window's first sample; after their start-up
// (5 time constants of speed_bandwidth_hz) both low-passes restart from the current dP_f and
// flow estimate, so their ratio carries no start-up transient (started from the tare, the flow's
// low-pass lagged a moving rod's flow and a 2 s window's ratio came out about a third too
// high). Frames more than 1.5 sample periods apart (time_us) follow dropped frames: the rod
// speeds are held across the gap, not differenced over it. The viscosity law is
// the fluid's own (kVogelMil83282 for the helicopter's oil). Allocation-free, no exceptions.
#include <cstdint>
#include <limits>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/core/status.hpp"
#include "ehsa/features/extractor.hpp"
#include "ehsa/features/viscosity.hpp"
#include "ehsa/signal/derivative.hpp"
#include "ehsa/signal/low_pass.hpp"

namespace ehsa::features {

inline constexpr std::uint32_t kMaxFlowRods = 4;

enum class FlowSource : std::uint8_t { kFlowChannel = 0, kRodSpeeds = 1, kRodSpeedsSigned = 2 };

struct FilterResistanceConfig {
  std::uint8_t dp_channel = 0;     ///< filter differential pressure (Pa)
  std::uint8_t temp_channel = 0;   ///< oil temperature (K)
  FlowSource flow_source = FlowSource::kFlowChannel;
  std::uint8_t flow_channel = 0;   ///< kFlowChannel: the flow (m^3/s)
  std::uint32_t rod_count = 0;     ///< kRodSpeeds*: rod LVDT channels used (1 .. kMaxFlowRods)
  std::uint8_t rod_channel[kMaxFlowRods] = {};  ///< rod positions (m)
  double rod_area_m2[kMaxFlowRods] = {};        ///< piston area each rod's supply side feeds (m^2, > 0)
  double tare_flow_m3_s = 0.0;     ///< kRodSpeeds*: flow drawn at rest at 40 C, added to the estimate (>= 0)
  // kRodSpeeds*: the tare's change with the oil, tare (mu_40 / mu(T))^e (e in [-3, 3]; 0: a
  // constant tare). The valves' null flows and the seals' leaks are partly laminar: measured
  // at rest at two temperatures, e is about 0.3 on the helicopter (a constant tare left F_fo2
  // 0.2 %/K low in cold oil).
  double tare_viscosity_exponent = 0.0;
  double cutoff_hz = 0.5;          ///< low-pass of dP_f and Q (Hz) [S sec. 6.3]
  double speed_bandwidth_hz = 5.0; ///< rod-speed derivative bandwidth (Hz)
  double settle_s = 3.0;           ///< samples ignored at the start of the window (s): a flow
                                   ///< step through the 0.5 Hz low-pass is within 0.2 % by then
  double min_flow_m3_s = 5.0e-5;   ///< gate: conditioned Q >= 3 l/min [E]
  double min_temp_k = 253.15;      ///< gate: T >= this (K)
  std::uint32_t min_samples = 100; ///< fewer gated samples: no feature
  VogelFit viscosity = kVogelMil83282;
  // The clean element's turbulent coefficient b of dP = a mu Q + b rho Q|Q| (eq. 8), as
  // b rho at the reference density (Pa s^2/m^6, >= 0; 0: off). When set, each sample's ratio is
  // (|dP| - b rho Q^2) / Q before the viscosity reference: the feature is then the element's
  // laminar resistance alone (clean element plus cake, eq. 15 is laminar), independent of the
  // flow; without it the turbulent share (20 % of the clean drop at 30 l/min) makes F rise with
  // Q and fall with temperature where the viscosity ratio over-corrects it (HELICOPTER.md 4.1).
  double turbulent_coef_pa_s2_m6 = 0.0;
  // The fluid's own laws for the reference to 40 C, when given. Eq. 19 refers the feature with
  // the dynamic viscosity, mu_40 / mu(T); the Vogel fit above is kinematic and 1.8 % off the
  // 83282 Walther curve near -5 C, and the density's 2.8 % between 0 and 40 C is left out: the
  // clean element's F then read 4 % high in cold flights and raised false alarms.
  //   walther_b > 0: nu from Walther's law (walther_a, walther_b; viscosity.hpp) instead;
  //   thermal_expansion_1_k > 0: times rho_40 / rho(T), rho = rho_0 (1 - alpha (T - 15 C)).
  double walther_a = 0.0;
  double walther_b = 0.0;
  double thermal_expansion_1_k = 0.0;  ///< alpha (1/K), [0, 0.01)
};

// mu_40 / mu(T) by the configuration's laws (Vogel or Walther, with or without the density).
double filter_viscosity_ratio(const FilterResistanceConfig& config, double temperature_k) noexcept;

class FilterResistanceExtractor {
 public:
  core::Status configure(const FilterResistanceConfig& config, double sample_hz) noexcept;
  void begin(const core::SensorFrame& first) noexcept;
  // Precondition: configured, and the channels it reads finite and bounded (the engine's
  // screen checks them).
  void add(const core::SensorFrame& frame) noexcept;
  FeatureResult finish() const noexcept;

  std::uint32_t gated_samples() const noexcept { return used_; }

 private:
  double raw_flow(const core::SensorFrame& frame) noexcept;
  double tare_at(const core::SensorFrame& frame) const noexcept;
  double viscosity_ratio(double temperature_k) const noexcept;  ///< mu_40 / mu(T) by the config's laws

  FilterResistanceConfig config_{};
  std::uint32_t settle_samples_ = 0;
  std::uint32_t samples_ = 0;
  std::uint32_t used_ = 0;
  double sum_ = 0.0;
  signal::LowPass2 lp_dp_{};
  signal::LowPass2 lp_q_{};
  signal::Derivative speed_[kMaxFlowRods]{};
  std::uint32_t warmup_samples_ = 0;  ///< rod sources: the derivatives' start-up (5 tau)
  double sample_period_s_ = 0.0;
  std::uint64_t gap_limit_us_ = 0;    ///< frames further apart follow dropped frames
  std::uint64_t last_time_us_ = 0;
  double nu40_cst_ = 0.0;             ///< Walther's nu(40 C), computed at configure()
  mutable double memo_temp_k_ = std::numeric_limits<double>::quiet_NaN();  ///< the last temperature's mu_40 / mu(T)
  mutable double memo_ratio_ = 0.0;
};

}  // namespace ehsa::features
