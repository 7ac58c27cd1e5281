#pragma once
// Blocked-load pressure-gain feature from one BIT run, fitted by least squares with an
// intercept (so a servo-valve null bias does not read as a gain change). Seed 001 eq. (20)
// F_Aw1 = |dP_a / x_s|; PHM.md: internal leakage lowers the pressure gain, because a leak path
// across the piston drains the pressure the valve builds: K_p = K_q / (K_c + k_leak).
//
// Two regressions are offered. kSpoolOnPressure (the default) fits x_s against dP and returns
// the spool opening per unit pressure, 1/K_p = (K_c + k_leak) / K_q (m/Pa): it rises LINEARLY
// with the leak coefficient, and it regresses the noisy quantity (the spool LVDT, noise of the
// order of the whole spool travel of a healthy valve) on the accurately controlled one (dP),
// which is the unbiased way round. kPressureOnSpool fits dP against x_s and returns K_p
// (Pa/m); with a noisy x_s that slope is attenuated (errors in the regressor), kept for
// comparison and for rigs with a fine spool sensor. kSpoolOnPressureAndSpeed is the in-flight
// form (seed 001's F_Aw1, HELICOPTER.md 4.1): with the rod free the valve also feeds the piston,
// K_q x_s = A v + (K_c + k_leak) dP, and the rod speed v correlates with dP (both follow the
// load), so the one-regressor slope is biased by the flow term. This mode fits x_s on dP and v
// together (with the intercept) and returns the dP coefficient, (K_c + k_leak) / K_q (m/Pa), with
// A / K_q fitted beside it (finish()'s second form). It needs dP and v not collinear: squared
// correlation at most 1 - kMinSpeedIndependence, and a speed spread of min_speed_spread_m_s.
//
// The BIT holds the rod still (against a stop or a known load) and steps the pressure through a
// few levels (ehsa/sim/bit.hpp); only samples with |x_s - x_centre| <= band, |rod speed|
// <= speed limit, dP inside [dp_min, dp_max] and |dP rate| <= rate limit are used, so flow to
// move the piston and the transients between levels do not enter the fit. Accumulation is O(1) per sample in
// compensated sums (centred on the first accepted sample, so the sums do not cancel).
#include <cstdint>

#include "ehsa/core/status.hpp"

namespace ehsa::features {

enum class GainRegression : std::uint8_t {
  kSpoolOnPressure = 0,  ///< slope dx_s/dP (m/Pa): 1/K_p, rises with leakage
  kPressureOnSpool = 1,  ///< slope dP/dx_s (Pa/m): K_p, falls with leakage
  kSpoolOnPressureAndSpeed = 2,  ///< dx_s/dP (m/Pa) with the rod-speed term fitted beside it (in flight)
};

// kSpoolOnPressureAndSpeed: the fraction of dP's variance not explained by the rod speed
// (1 - r^2) below which the two regressors are taken as collinear (kNotReady).
inline constexpr double kMinSpeedIndependence = 1e-3;

struct PressureGainConfig {
  GainRegression regression = GainRegression::kSpoolOnPressure;
  double spool_band_m = 50e-6;       ///< half-width of the spool window around its centre (m)
  double max_rod_speed_m_s = 2e-3;   ///< samples with faster rod motion are skipped (m/s)
  std::uint32_t min_samples = 200;   ///< fewer accepted samples -> no feature (kNotReady)
  double min_spool_spread_m = 5e-6;  ///< kPressureOnSpool: required sd of x_s in the fit (m)
  double min_dp_spread_pa = 1e5;     ///< kSpoolOnPressure(AndSpeed): required sd of dP in the fit (Pa)
  double min_speed_spread_m_s = 1e-5;  ///< kSpoolOnPressureAndSpeed: required sd of the rod speed (m/s)
  double dp_min_pa = -1e12;          ///< samples with dP below this are skipped (Pa)
  double dp_max_pa = 1e12;           ///< samples with dP above this are skipped (Pa)
  double max_dp_rate_pa_s = 1e15;    ///< samples with a faster-moving dP are skipped (Pa/s)
};

class PressureGainFeature {
 public:
  // kInvalidArgument for non-finite, negative or zero band/speed/spread/rate, min_samples < 3,
  // or dp_min >= dp_max.
  core::Status configure(const PressureGainConfig& config) noexcept;
  // Starts a BIT run: forgets the previous run's sums.
  void begin(double spool_centre_m = 0.0) noexcept;
  // One conditioned sample. Non-finite values are refused (kNotFinite) and not counted;
  // samples outside the window return kOk and are only counted as skipped.
  core::Status add(double spool_m, double dp_pa, double rod_speed_m_s,
                   double dp_rate_pa_s = 0.0) noexcept;
  // Ends the run: value = |slope| in the configured regression (m/Pa or Pa/m). kNotReady with
  // too few samples, too little spread of a regressor or (AndSpeed) collinear regressors; value
  // left unchanged then.
  core::Status finish(double& value) const noexcept;
  // The same fit's rod-speed coefficient dx_s/dv (s), A / K_q (kSpoolOnPressureAndSpeed; 0 in
  // the other modes); the same statuses as finish().
  core::Status finish(double& value, double& speed_coefficient_s) const noexcept;

  std::uint32_t accepted() const noexcept { return n_; }
  std::uint32_t skipped() const noexcept { return skipped_; }
  bool configured() const noexcept { return configured_; }

 private:
  PressureGainConfig config_{};
  bool configured_ = false;
  double centre_m_ = 0.0;
  // Sums of deviations from the first accepted sample (x0, y0): shift-invariant LS slope.
  double x0_ = 0.0, y0_ = 0.0, v0_ = 0.0;
  double sx_ = 0.0, sy_ = 0.0, sxx_ = 0.0, sxy_ = 0.0, syy_ = 0.0;
  // kSpoolOnPressureAndSpeed: the rod speed's sums (deviations from v0).
  double sv_ = 0.0, svv_ = 0.0, syv_ = 0.0, sxv_ = 0.0;
  std::uint32_t n_ = 0;
  std::uint32_t skipped_ = 0;
};

}  // namespace ehsa::features
