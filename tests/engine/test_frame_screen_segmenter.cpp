// The engine's first two stages alone: FrameScreen on a channel list that is not the EHSA's, and
// the Segmenter's windows and their quality.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ehsa/engine/frame_screen.hpp"
#include "ehsa/engine/health_report.hpp"
#include "ehsa/engine/segmenter.hpp"

namespace core = ehsa::core;
namespace eng = ehsa::engine;
using core::Status;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Channel 30 required (range +-1, jump 0.1), channel 31 auxiliary (range 0..10).
eng::FrameChecks two_channel_checks() {
  eng::FrameChecks k;
  k.channel_count = 2;
  k.channels[0] = {30, eng::ChannelRole::kRequired, eng::ChannelLimits{-1.0, 1.0, 0.1, 0.0, 5}};
  k.channels[1] = {31, eng::ChannelRole::kAuxiliary, eng::ChannelLimits{0.0, 10.0, 1.0, 0.0, 0}};
  return k;
}

core::SensorFrame frame(std::uint64_t t_us, double a, double b = 5.0) {
  core::SensorFrame f;
  f.time_us = t_us;
  f.channel_count = 32;
  f.valid = core::channel_bit(30) | core::channel_bit(31);
  f.value[30] = a;
  f.value[31] = b;
  f.phase = core::Phase::kBit;
  f.window_id = 1;
  return f;
}
}  // namespace

TEST(FrameScreenTest, ChecksTheListedChannelsOnlyAndNamesTheOneThatFailed) {
  eng::FrameScreen s;
  ASSERT_EQ(s.configure(two_channel_checks(), 1000.0, 3.0), Status::kOk);
  // Channels 0..29 are not listed: garbage there does not matter.
  core::SensorFrame f = frame(1000, 0.5);
  f.value[0] = std::nan("");
  EXPECT_EQ(s.screen(f, false).status, Status::kOk);
  // Required channel invalid, non-finite, out of range: dropped, its bit named.
  f = frame(2000, 0.5);
  f.valid &= ~core::channel_bit(30);
  eng::ScreenVerdict v = s.screen(f, false);
  EXPECT_EQ(v.status, Status::kInvalidArgument);
  EXPECT_EQ(v.bits, eng::kHealthFrameInvalid);
  EXPECT_EQ(v.channels, core::channel_bit(30));
  v = s.screen(frame(3000, kInf), false);
  EXPECT_EQ(v.status, Status::kNotFinite);
  v = s.screen(frame(4000, 1.5), false);
  EXPECT_EQ(v.status, Status::kOutOfRange);
  EXPECT_EQ(v.channels, core::channel_bit(30));
  // The auxiliary channel out of range does not drop the frame; judge_auxiliary flags it.
  f = frame(5000, 0.5, 20.0);
  v = s.screen(f, false);
  EXPECT_EQ(v.status, Status::kOk);
  // The dropped frames were delivered: no gap (5000 - 4000 us = one period).
  EXPECT_DOUBLE_EQ(v.dt_s, 1e-3);
  std::uint32_t bits = 0;
  core::ChannelMask ch = 0;
  EXPECT_FALSE(s.judge_auxiliary(1, f, bits, ch));
  EXPECT_EQ(bits, eng::kHealthOilTempRejected);
  EXPECT_EQ(ch, core::channel_bit(31));
  EXPECT_EQ(s.index_of(31), 1);
  EXPECT_EQ(s.index_of(4), -1);
}

TEST(FrameScreenTest, JumpAndStuckChecksRunOnlyForFramesContinuingTheWindow) {
  eng::FrameScreen s;
  ASSERT_EQ(s.configure(two_channel_checks(), 1000.0, 3.0), Status::kOk);
  core::SensorFrame f = frame(1000, 0.0);
  ASSERT_EQ(s.screen(f, false).status, Status::kOk);
  s.start_window(f);
  EXPECT_EQ(s.screen(frame(2000, 0.5), true).status, Status::kOutOfRange);  // jump of 0.5
  EXPECT_EQ(s.screen(frame(3000, 0.5), false).status, Status::kOk);         // not in a window
  s.start_window(frame(3000, 0.5));
  Status last = Status::kOk;
  for (std::uint64_t t = 4000; t <= 10000; t += 1000) last = s.screen(frame(t, 0.5), true).status;
  EXPECT_EQ(last, Status::kInvalidArgument);  // bit-identical for more than 5 frames: stuck
}

TEST(FrameScreenTest, ValidateRefusesBadLists) {
  eng::FrameChecks k = two_channel_checks();
  k.channels[1].channel = 30;  // twice
  EXPECT_EQ(eng::FrameScreen::validate(k), Status::kInvalidArgument);
  k = two_channel_checks();
  k.channels[0].channel = 64;  // beyond the frame
  EXPECT_EQ(eng::FrameScreen::validate(k), Status::kInvalidArgument);
  k = two_channel_checks();
  k.channels[0].role = eng::ChannelRole::kAuxiliary;  // nothing required
  EXPECT_EQ(eng::FrameScreen::validate(k), Status::kInvalidArgument);
  k = two_channel_checks();
  k.channel_count = eng::kMaxScreenedChannels + 1;
  EXPECT_EQ(eng::FrameScreen::validate(k), Status::kCapacityExceeded);
  k.channel_count = 0;
  EXPECT_EQ(eng::FrameScreen::validate(k), Status::kInvalidArgument);
  EXPECT_EQ(eng::FrameScreen::validate(eng::FrameChecks{}), Status::kOk);  // the EHSA's
}

TEST(SegmenterTest, OpensWindowsOnlyForConsumedPhasesAndJudgesTheirQuality) {
  eng::Segmenter g;
  g.configure(eng::phase_bit(core::Phase::kBit), 1000.0, 0.01, 0.05, false);
  core::SensorFrame f = frame(1000, 0.0);
  f.phase = core::Phase::kFlight;
  EXPECT_FALSE(g.opens(f));
  f.phase = core::Phase::kIdle;
  EXPECT_FALSE(g.opens(f));
  f.phase = core::Phase::kBit;
  f.usage_h = 3.0;
  ASSERT_TRUE(g.opens(f));
  g.begin(f);
  g.note_used();
  EXPECT_TRUE(g.continues(f));
  core::SensorFrame other = f;
  other.window_id = 2;
  EXPECT_FALSE(g.continues(other));
  for (int i = 0; i < 99; ++i) {
    g.note_continued(1e-3, false);
    g.note_used();
    g.add_temperature(300.0 + (i % 2));
  }
  eng::WindowSummary w = g.end();
  EXPECT_EQ(w.taint, 0u);
  EXPECT_EQ(w.samples, 100u);
  EXPECT_DOUBLE_EQ(w.usage_h, 3.0);
  EXPECT_NEAR(w.temperature_k, 300.4949, 1e-3);
  EXPECT_FALSE(g.in_window());
  // 6 dropped of 100: above 5 %; a 20 ms gap; a re-anchored channel.
  g.begin(f);
  for (int i = 0; i < 94; ++i) g.note_used();
  for (int i = 0; i < 6; ++i) g.note_dropped(false);
  EXPECT_EQ(g.end().taint, eng::kTaintBadShare);
  g.begin(f);
  g.note_continued(0.02, true);
  g.note_dropped(true);
  EXPECT_EQ(g.end().taint, eng::kTaintTimeGap | eng::kTaintReanchored | eng::kTaintStuck |
                               eng::kTaintBadShare);
  // Missing samples count from the time stamps: 3 periods = 2 missing frames.
  g.begin(f);
  for (int i = 0; i < 50; ++i) g.note_used();
  g.note_continued(3e-3, false);
  EXPECT_EQ(g.end().taint, 0u);  // 2 of 52 missing: under 5 %, clean
}

TEST(SegmenterTest, AWindowWithoutTemperatureIsTaintedWhenAChainNeedsIt) {
  eng::Segmenter g;
  g.configure(eng::phase_bit(core::Phase::kFlight), 1000.0, 0.01, 0.05, true);
  core::SensorFrame f = frame(1000, 0.0);
  f.phase = core::Phase::kFlight;
  ASSERT_TRUE(g.opens(f));
  g.begin(f);
  g.note_used();
  const eng::WindowSummary w = g.end();
  EXPECT_EQ(w.taint, eng::kTaintNoTemperature);
  EXPECT_TRUE(std::isnan(w.temperature_k));
}

// The supply pressure's window mean, and the taint when a chain needs it and none came.
TEST(SegmenterTest, SupplyPressureMeanAndItsTaintWhenAChainNeedsIt) {
  eng::Segmenter g;
  g.configure(eng::phase_bit(core::Phase::kFlight), 1000.0, 0.01, 0.05, false, true);
  core::SensorFrame f = frame(1000, 0.0);
  f.phase = core::Phase::kFlight;
  g.begin(f);
  g.note_used();
  eng::WindowSummary w = g.end();
  EXPECT_EQ(w.taint, eng::kTaintNoSupply);
  EXPECT_TRUE(std::isnan(w.supply_pa));
  g.begin(f);
  g.note_used();
  g.add_supply(20.0e6);
  g.add_supply(21.0e6);
  w = g.end();
  EXPECT_EQ(w.taint, 0u);
  EXPECT_DOUBLE_EQ(w.supply_pa, 20.5e6);
  EXPECT_TRUE(std::isnan(w.temperature_k));  // not needed: no taint without a temperature
}
