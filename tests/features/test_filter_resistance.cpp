// The filter-clogging features F_fo1 / F_fo2 (features/filter_resistance.hpp) on synthetic
// frames with closed-form answers: the resistance at 40 C and its referral from other
// temperatures by the fluid's viscosity law, the gates, the 0.5 Hz conditioning against flow
// ripple, the rod-speed flow estimate (rectified and signed), and the refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "ehsa/features/filter_resistance.hpp"

namespace {

using ehsa::core::SensorFrame;
using ehsa::core::Status;
using ehsa::features::FilterResistanceConfig;
using ehsa::features::FilterResistanceExtractor;
using ehsa::features::FlowSource;
using ehsa::features::NoFeature;

constexpr double kHz = 1000.0;
constexpr std::uint8_t kDp = 0, kTemp = 1, kFlow = 2, kRod0 = 3;

FilterResistanceConfig flow_config() {
  FilterResistanceConfig c;
  c.dp_channel = kDp;
  c.temp_channel = kTemp;
  c.flow_source = FlowSource::kFlowChannel;
  c.flow_channel = kFlow;
  return c;
}

// F_fo2 on one rod of 20 cm^2 with a 4 l/min tare.
FilterResistanceConfig one_rod_config() {
  FilterResistanceConfig c;
  c.dp_channel = kDp;
  c.temp_channel = kTemp;
  c.flow_source = FlowSource::kRodSpeeds;
  c.rod_count = 1;
  c.rod_channel[0] = kRod0;
  c.rod_area_m2[0] = 20e-4;
  c.tare_flow_m3_s = 4.0 / 6.0e4;
  return c;
}

// Runs n samples; fill(k, frame) sets the channels of sample k.
template <class Fill>
ehsa::features::FeatureResult run(FilterResistanceExtractor& x, int n, Fill fill) {
  SensorFrame f;
  f.channel_count = 8;
  fill(0, f);
  x.begin(f);
  for (int k = 0; k < n; ++k) {
    fill(k, f);
    x.add(f);
  }
  return x.finish();
}

TEST(FilterResistance, SteadyDropOverFlowAtFortyDegreesIsTheResistance) {
  FilterResistanceExtractor x;
  ASSERT_EQ(x.configure(flow_config(), kHz), Status::kOk);
  const double q = 40.0 / 6.0e4, dp = 0.6e5;  // 40 l/min, 0.6 bar
  const auto r = run(x, 10000, [&](int, SensorFrame& f) {
    f.value[kDp] = dp;
    f.value[kFlow] = q;
    f.value[kTemp] = 313.15;
  });
  ASSERT_EQ(r.status, Status::kOk);
  EXPECT_NEAR(r.value / (dp / q), 1.0, 1e-12);
  EXPECT_EQ(x.gated_samples(), 7000u);  // 10 s less the 3 s of settling
}

// At T the laminar resistance is R40 nu(T)/nu40; the feature refers it back with the fluid's own
// Vogel law, so a purely viscous filter reads R40 at every temperature (1e-12: same formula).
TEST(FilterResistance, ALaminarResistanceIsReferredToFortyDegrees) {
  const FilterResistanceConfig c = flow_config();
  const double r40 = 1.0e9, q = 30.0 / 6.0e4;
  for (double t : {263.15, 293.15, 353.15}) {
    FilterResistanceExtractor x;
    ASSERT_EQ(x.configure(c, kHz), Status::kOk);
    const double nu_ratio = ehsa::features::vogel_viscosity_m2_s(t, c.viscosity) /
                            ehsa::features::vogel_viscosity_m2_s(313.15, c.viscosity);
    const auto r = run(x, 5000, [&](int, SensorFrame& f) {
      f.value[kDp] = r40 * nu_ratio * q;
      f.value[kFlow] = q;
      f.value[kTemp] = t;
    });
    ASSERT_EQ(r.status, Status::kOk);
    EXPECT_NEAR(r.value / r40, 1.0, 1e-12) << "T = " << t;
  }
}

TEST(FilterResistance, LowFlowAndColdOilAreGatedOut) {
  FilterResistanceConfig c = flow_config();
  c.min_samples = 1;
  for (int which = 0; which < 2; ++which) {
    FilterResistanceExtractor x;
    ASSERT_EQ(x.configure(c, kHz), Status::kOk);
    const auto r = run(x, 5000, [&](int, SensorFrame& f) {
      f.value[kDp] = 1e4;
      f.value[kFlow] = which == 0 ? 0.9 * c.min_flow_m3_s : 1e-3;
      f.value[kTemp] = which == 0 ? 313.15 : c.min_temp_k - 1.0;
    });
    EXPECT_EQ(r.status, Status::kNotReady);
    EXPECT_EQ(r.reason, NoFeature::kTooFewSamples);
    EXPECT_EQ(x.gated_samples(), 0u);
  }
}

// A 10 Hz ripple of +/-20 % on dP and none on Q (pump and load pulsation): the 0.5 Hz second-
// order low-pass leaves (0.5/10)^2 of it, +/-0.05 %, and the window mean removes most of that:
// within 0.1 % of the steady resistance.
TEST(FilterResistance, TheHalfHertzConditioningRemovesFlowRipple) {
  FilterResistanceExtractor x;
  ASSERT_EQ(x.configure(flow_config(), kHz), Status::kOk);
  const double q = 20.0 / 6.0e4, res = 2.0e9;
  const auto r = run(x, 20000, [&](int k, SensorFrame& f) {
    f.value[kDp] = res * q * (1.0 + 0.2 * std::sin(2.0 * M_PI * 10.0 * k / kHz));
    f.value[kFlow] = q;
    f.value[kTemp] = 313.15;
  });
  ASSERT_EQ(r.status, Status::kOk);
  EXPECT_NEAR(r.value / res, 1.0, 1e-3);
}

// F_fo2: two rods moving at constant speeds in opposite directions. The rectified estimate is
// A1 v1 + A2 v2 + Q_tare (a ramp is the derivative's exact fixed point once settled); the
// printed signed form |A1 v1 - A2 v2| + Q_tare is what opposite motions leave of it.
TEST(FilterResistance, RodSpeedFlowIsRectifiedOrSignedAsConfigured) {
  FilterResistanceConfig c = flow_config();
  c.rod_count = 2;
  c.rod_channel[0] = kRod0;
  c.rod_channel[1] = kRod0 + 1;
  c.rod_area_m2[0] = 20e-4;
  c.rod_area_m2[1] = 12e-4;
  c.tare_flow_m3_s = 1.6 / 6.0e4;
  c.min_flow_m3_s = 0.0;
  c.settle_s = 4.0;
  const double v1 = 0.02, v2 = 0.01, dp = 1.0e5;
  for (FlowSource src : {FlowSource::kRodSpeeds, FlowSource::kRodSpeedsSigned}) {
    c.flow_source = src;
    FilterResistanceExtractor x;
    ASSERT_EQ(x.configure(c, kHz), Status::kOk);
    const auto r = run(x, 8000, [&](int k, SensorFrame& f) {
      f.value[kDp] = dp;
      f.value[kTemp] = 313.15;
      f.value[kRod0] = -0.05 + v1 * k / kHz;
      f.value[kRod0 + 1] = 0.05 - v2 * k / kHz;
    });
    ASSERT_EQ(r.status, Status::kOk);
    const double q = src == FlowSource::kRodSpeeds ? c.rod_area_m2[0] * v1 + c.rod_area_m2[1] * v2
                                                   : std::fabs(c.rod_area_m2[0] * v1 - c.rod_area_m2[1] * v2);
    // 1e-4: the flow's low-pass starts at the tare flow and its step response (0.5 Hz, decay
    // rate zeta omega = 2.2 1/s) is 1.5e-4 from its end after the 4 s of settling, less on
    // average over the 4 s that count.
    EXPECT_NEAR(r.value / (dp / (q + c.tare_flow_m3_s)), 1.0, 1e-4) << static_cast<int>(src);
  }
}

// A moving rod from the window's first sample: its speed's derivative starts at rest, and both
// low-passes restart once it has settled (5 tau of the 5 Hz derivative, 160 ms), so a short
// settle already gives the ratio without a start-up transient. Before, the flow's low-pass
// started at the tare and lagged the rod's flow through the window: the ratio came out about a
// third too high. 1e-3: the derivative's residual at its restart (e^-5 of the speed) decays
// with tau 32 ms, and the 0.5 Hz low-pass spreads it over the window: 4.9e-4 measured with 5 tau
// (2.8e-3 with 3 tau).
TEST(FilterResistance, ARodMovingFromTheFirstSampleGivesNoStartUpTransient) {
  FilterResistanceConfig c = one_rod_config();
  c.min_flow_m3_s = 0.0;
  c.settle_s = 0.5;
  const double v = 0.05, dp = 1.0e5;  // 6 l/min through the rod plus the 4 l/min tare
  FilterResistanceExtractor x;
  ASSERT_EQ(x.configure(c, kHz), Status::kOk);
  const auto r = run(x, 2000, [&](int k, SensorFrame& f) {
    f.value[kDp] = dp;
    f.value[kTemp] = 313.15;
    f.value[kRod0] = -0.05 + v * k / kHz;
  });
  ASSERT_EQ(r.status, Status::kOk);
  EXPECT_NEAR(r.value / (dp / (c.rod_area_m2[0] * v + c.tare_flow_m3_s)), 1.0, 1e-3);
}

// Frames dropped inside the window (the engine's screen refuses a frame whose filter dP is out
// of its range): the rod speeds are held across the gap. Differenced over a 50-sample gap, one
// sample's speed would read 50 times the rod's, and through the 0.5 Hz low-pass this one gap
// takes the window's feature 1.9 % low (many gaps, as in cold oil at c = 0.9 on the plant: 43 %);
// held, the feature is the gap-free one within 1e-3.
TEST(FilterResistance, DroppedFramesDoNotReadAsARodSpeedStep) {
  FilterResistanceConfig c = one_rod_config();
  c.min_flow_m3_s = 0.0;
  c.settle_s = 0.5;
  const double v = 0.05, dp = 1.0e5;
  const auto fill = [&](int k, SensorFrame& f) {
    f.time_us = static_cast<std::uint64_t>(k) * 1000u;
    f.value[kDp] = dp;
    f.value[kTemp] = 313.15;
    f.value[kRod0] = -0.05 + v * k / kHz;
  };
  const auto feature = [&](int gap_from, int gap_to) {
    FilterResistanceExtractor x;
    EXPECT_EQ(x.configure(c, kHz), Status::kOk);
    SensorFrame f;
    f.channel_count = 8;
    fill(0, f);
    x.begin(f);
    for (int k = 0; k < 2000; ++k) {
      if (k >= gap_from && k < gap_to) continue;  // dropped before the extractor
      fill(k, f);
      x.add(f);
    }
    return x.finish();
  };
  const auto whole = feature(0, 0), gapped = feature(1000, 1050);
  ASSERT_EQ(whole.status, Status::kOk);
  ASSERT_EQ(gapped.status, Status::kOk);
  EXPECT_NEAR(gapped.value / whole.value, 1.0, 1e-3);
  EXPECT_NEAR(whole.value / (dp / (c.rod_area_m2[0] * v + c.tare_flow_m3_s)), 1.0, 1e-3);
}

// dP = a mu Q + b rho Q^2 (eq. 8): with the turbulent coefficient the feature is a mu_40 at any
// flow (1e-12: the same arithmetic); without it, it rises with Q by b rho Q.
TEST(FilterResistance, TheTurbulentCorrectionLeavesTheLaminarResistanceAtAnyFlow) {
  const double a = 6.4e7, b = 4.0e10;  // the helicopter element: 80/20 at 30 l/min
  for (double lpm : {8.0, 15.0, 30.0}) {
    const double q = lpm / 6.0e4;
    FilterResistanceConfig c = flow_config();
    c.turbulent_coef_pa_s2_m6 = b;
    FilterResistanceExtractor x, raw;
    ASSERT_EQ(x.configure(c, kHz), Status::kOk);
    ASSERT_EQ(raw.configure(flow_config(), kHz), Status::kOk);
    const auto fill = [&](int, SensorFrame& f) {
      f.value[kDp] = a * q + b * q * q;
      f.value[kFlow] = q;
      f.value[kTemp] = 313.15;
    };
    const auto r = run(x, 5000, fill);
    const auto u = run(raw, 5000, fill);
    ASSERT_EQ(r.status, Status::kOk);
    EXPECT_NEAR(r.value / a, 1.0, 1e-12) << lpm;
    EXPECT_NEAR(u.value / (a + b * q), 1.0, 1e-12) << lpm;
  }
}

// The fluid's own laws: Walther's kinematic law equals the plant's 83282 fit (the same formula:
// 1e-12), and the density's ratio turns it into mu_40 / mu(T) for rho = rho_0 (1 - alpha
// (T - 15 C)) (exact). A purely viscous element whose drop follows mu(T) then reads its 40 C
// resistance at every temperature.
TEST(FilterResistance, TheFluidsWaltherLawAndDensityReferTheDynamicViscosity) {
  const double wa = 8.9675, wb = 3.5662, alpha = 8.0e-4;
  const auto nu = [&](double t) { return std::pow(10.0, std::pow(10.0, wa - wb * std::log10(t))) - 0.7; };
  const auto rho = [&](double t) { return 845.0 * (1.0 - alpha * (t - 288.15)); };
  FilterResistanceConfig c = flow_config();
  c.walther_a = wa;
  c.walther_b = wb;
  c.thermal_expansion_1_k = alpha;
  const double r40 = 1.0e9, q = 30.0 / 6.0e4;
  for (double t : {253.15, 273.15, 293.15, 353.15}) {
    EXPECT_NEAR(ehsa::features::walther_viscosity_ratio_to_40c(t, wa, wb) / (nu(313.15) / nu(t)), 1.0, 1e-12);
    const double mu_ratio = nu(t) * rho(t) / (nu(313.15) * rho(313.15));
    EXPECT_NEAR(ehsa::features::filter_viscosity_ratio(c, t) * mu_ratio, 1.0, 1e-12) << t;
    FilterResistanceExtractor x;
    ASSERT_EQ(x.configure(c, kHz), Status::kOk);
    const auto r = run(x, 5000, [&](int, SensorFrame& f) {
      f.value[kDp] = r40 * mu_ratio * q;
      f.value[kFlow] = q;
      f.value[kTemp] = t;
    });
    ASSERT_EQ(r.status, Status::kOk);
    EXPECT_NEAR(r.value / r40, 1.0, 1e-12) << t;
  }
  // The kinematic Vogel default differs by the density alone where it fits: 2.8 % at 0 C.
  EXPECT_NEAR(ehsa::features::density_ratio_to_40c(273.15, alpha), (1.0 - alpha * 25.0) / (1.0 + alpha * 15.0), 1e-15);
}

// The tare follows the oil as (mu_40 / mu(T))^e: with the rods at rest the estimated flow is the
// tare at the sample's temperature (1e-9: the low-pass of a constant).
TEST(FilterResistance, TheTareFollowsTheOilByItsExponent) {
  FilterResistanceConfig c = one_rod_config();
  c.tare_viscosity_exponent = 0.3;
  c.min_flow_m3_s = 0.0;
  const double t = 273.15, dp = 5.0e4;
  FilterResistanceExtractor x;
  ASSERT_EQ(x.configure(c, kHz), Status::kOk);
  const auto r = run(x, 5000, [&](int, SensorFrame& f) {
    f.value[kDp] = dp;
    f.value[kTemp] = t;
    f.value[kRod0] = 0.01;
  });
  ASSERT_EQ(r.status, Status::kOk);
  const double ratio = ehsa::features::filter_viscosity_ratio(c, t);
  const double tare = c.tare_flow_m3_s * std::pow(ratio, 0.3);
  EXPECT_NEAR(r.value / (dp / tare * ratio), 1.0, 1e-9);
  c.tare_viscosity_exponent = 3.5;  // beyond the accepted range
  EXPECT_EQ(x.configure(c, kHz), Status::kInvalidArgument);
}

TEST(FilterResistance, RefusesWhatItCannotComputeAndKeepsItsConfiguration) {
  FilterResistanceExtractor x;
  ASSERT_EQ(x.configure(flow_config(), kHz), Status::kOk);
  FilterResistanceConfig c = flow_config();
  c.dp_channel = 64;
  EXPECT_EQ(x.configure(c, kHz), Status::kInvalidArgument);
  c = flow_config();
  c.flow_source = FlowSource::kRodSpeeds;  // no rods named
  EXPECT_EQ(x.configure(c, kHz), Status::kInvalidArgument);
  c.rod_count = 1;
  c.rod_area_m2[0] = 0.0;
  EXPECT_EQ(x.configure(c, kHz), Status::kInvalidArgument);
  c = flow_config();
  c.min_temp_k = c.viscosity.c_k;  // the Vogel law is undefined there
  EXPECT_EQ(x.configure(c, kHz), Status::kInvalidArgument);
  c = flow_config();
  c.cutoff_hz = 600.0;  // above Nyquist
  EXPECT_NE(x.configure(c, kHz), Status::kOk);
  c = flow_config();
  c.min_samples = 0;
  EXPECT_EQ(x.configure(c, kHz), Status::kInvalidArgument);
  c = flow_config();
  c.turbulent_coef_pa_s2_m6 = -1.0;
  EXPECT_EQ(x.configure(c, kHz), Status::kInvalidArgument);
  c = flow_config();
  c.thermal_expansion_1_k = 0.01;
  EXPECT_EQ(x.configure(c, kHz), Status::kInvalidArgument);
  c = flow_config();
  c.walther_b = std::nan("");
  EXPECT_EQ(x.configure(c, kHz), Status::kInvalidArgument);
  // Still the first configuration: the flow channel is read.
  const auto r = run(x, 5000, [&](int, SensorFrame& f) {
    f.value[kDp] = 5e4;
    f.value[kFlow] = 1e-3;
    f.value[kTemp] = 313.15;
  });
  ASSERT_EQ(r.status, Status::kOk);
  EXPECT_NEAR(r.value, 5e7, 1e-4);
}

}  // namespace
