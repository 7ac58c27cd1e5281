// The engine's window extractors alone (features/window_extractors.hpp): what each computes from a
// window's frames, and each reason for no feature.
#include <gtest/gtest.h>

#include <cmath>

#include "ehsa/core/ehsa_channels.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/features/window_extractors.hpp"

namespace core = ehsa::core;
namespace ft = ehsa::features;
using core::Status;

namespace {
core::SensorFrame frame_with(double spool_m, double dp_pa, double pos_m = 0.01) {
  core::SensorFrame f = core::pack(core::EhsaSample{});
  f.value[core::kChSpool] = spool_m;
  f.value[core::kChDp] = dp_pa;
  f.value[core::kChPos] = pos_m;
  return f;
}
}  // namespace

TEST(PressureGainExtractorTest, FitsTheSpoolPerPressureOfATriangleSweepAfterSettling) {
  ft::PressureGainExtractorConfig c;  // defaults: 5 Hz conditioning, 0.2 s settle
  ft::PressureGainExtractor x;
  ASSERT_EQ(x.configure(c, 1000.0), Status::kOk);
  constexpr double kGain = 1.8e11;  // Pa/m
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double ph = static_cast<double>(i) / n;
    const double tri = ph < 0.5 ? 4 * ph - 1 : 3 - 4 * ph;
    const core::SensorFrame f = frame_with(40e-6 * tri, kGain * 40e-6 * tri);
    if (i == 0) x.begin(f);
    x.add(f);
  }
  const ft::FeatureResult r = x.finish();
  ASSERT_EQ(r.status, Status::kOk);
  EXPECT_EQ(r.reason, ft::NoFeature::kNone);
  // The low-pass delays spool and dP alike: the fitted slope is the true 1/K_p to 1e-6.
  EXPECT_NEAR(r.value * kGain, 1.0, 1e-6);
  EXPECT_EQ(x.gain().accepted() + x.gain().skipped(), static_cast<std::uint32_t>(n - 200));
}

TEST(PressureGainExtractorTest, SaysWhyAWindowGaveNoFeature) {
  ft::PressureGainExtractorConfig c;
  ft::PressureGainExtractor x;
  EXPECT_EQ(x.finish().reason, ft::NoFeature::kNotConfigured);
  ASSERT_EQ(x.configure(c, 1000.0), Status::kOk);
  // Too short: 300 frames, 200 of them settling.
  x.begin(frame_with(0.0, 0.0));
  for (int i = 0; i < 300; ++i) x.add(frame_with(1e-6 * (i % 7), 1e5 * (i % 7)));
  EXPECT_EQ(x.finish().reason, ft::NoFeature::kTooFewSamples);
  // Long enough, but dP never moves: no slope.
  x.begin(frame_with(0.0, 0.0));
  for (int i = 0; i < 2000; ++i) x.add(frame_with(1e-6 * std::sin(0.01 * i), 0.0));
  const ft::FeatureResult r = x.finish();
  EXPECT_EQ(r.status, Status::kNotReady);
  EXPECT_EQ(r.reason, ft::NoFeature::kTooLittleSpread);
}

TEST(PressureGainExtractorTest, ConfigureRefusesBadChannelsSettleAndCutoff) {
  ft::PressureGainExtractor x;
  ft::PressureGainExtractorConfig c;
  c.dp_channel = core::kMaxChannels;
  EXPECT_EQ(x.configure(c, 1000.0), Status::kInvalidArgument);
  c = ft::PressureGainExtractorConfig{};
  c.settle_s = -1.0;
  EXPECT_EQ(x.configure(c, 1000.0), Status::kInvalidArgument);
  c = ft::PressureGainExtractorConfig{};
  c.cutoff_hz = 600.0;  // above Nyquist at 1 kHz
  EXPECT_NE(x.configure(c, 1000.0), Status::kOk);
  c = ft::PressureGainExtractorConfig{};
  EXPECT_EQ(x.configure(c, 0.0), Status::kInvalidArgument);
  c.gain.min_samples = 2;
  EXPECT_EQ(x.configure(c, 1000.0), Status::kInvalidArgument);
}

TEST(ChannelMeanExtractorTest, AveragesTheChannelAfterSettlingAndNeedsItsMinimum) {
  ft::ChannelMeanConfig c;
  c.channel = 12;
  c.settle_s = 0.010;  // 10 frames at 1 kHz
  c.min_samples = 5;
  ft::ChannelMeanExtractor x;
  ASSERT_EQ(x.configure(c, 1000.0), Status::kOk);
  core::SensorFrame f;
  f.channel_count = 13;
  x.begin(f);
  for (int i = 0; i < 14; ++i) {  // 10 settling (value 100), then 4 used: too few
    f.value[12] = i < 10 ? 100.0 : 1.0 + i;
    x.add(f);
  }
  EXPECT_EQ(x.finish().reason, ft::NoFeature::kTooFewSamples);
  f.value[12] = 15.0;
  x.add(f);  // the fifth
  const ft::FeatureResult r = x.finish();
  ASSERT_EQ(r.status, Status::kOk);
  EXPECT_DOUBLE_EQ(r.value, (11.0 + 12.0 + 13.0 + 14.0 + 15.0) / 5.0);
  x.begin(f);  // a new window forgets the last one
  EXPECT_EQ(x.finish().reason, ft::NoFeature::kTooFewSamples);
}

TEST(ChannelMeanExtractorTest, ConfigureRefusesBadChannelSettleRateAndMinimum) {
  ft::ChannelMeanExtractor x;
  ft::ChannelMeanConfig c;
  c.channel = core::kMaxChannels;
  EXPECT_EQ(x.configure(c, 1000.0), Status::kInvalidArgument);
  c = ft::ChannelMeanConfig{};
  c.min_samples = 0;
  EXPECT_EQ(x.configure(c, 1000.0), Status::kInvalidArgument);
  c = ft::ChannelMeanConfig{};
  c.settle_s = std::nan("");
  EXPECT_EQ(x.configure(c, 1000.0), Status::kInvalidArgument);
  c = ft::ChannelMeanConfig{};
  EXPECT_EQ(x.configure(c, -1.0), Status::kInvalidArgument);
}
