// Bad sensor frames into PhmEngine::step (issue 5, "bad input"): NaN, Inf, out-of-range, jumps
// (spikes and steps), stuck-at, missing samples and time gaps, time going backwards, a bad
// usage clock and a bad oil temperature. For each case: the bit is set on the offending frames;
// features, detector and filter are unaffected (dropped frames give a bit-identical outcome, a
// tainted BIT gives no feature and moves no counter of the detector or the filter); and the
// next clean BIT gives exactly what an engine that never saw the fault gives.
//
// The engine is primed with the synthetic feature history (test_engine.cpp's reference run)
// until the detector has latched and the particle filter runs, so a BIT feature reaches the
// detector, the indicator (baseline-relative) and the filter: "unaffected" then covers all
// three. BIT frames are fitted as dP on spool (feature = the gain, the history's unit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "engine_fixtures.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/engine/frame_monitor.hpp"

using ehsa::core::Phase;
using ehsa::core::SensorFrame;
using ehsa::core::Status;
using ehsa::engine::EngineConfig;
using ehsa::engine::HealthReport;
using ehsa::engine::PhmEngine;
namespace core = ehsa::core;
namespace eng = ehsa::engine;

namespace {

constexpr int kBitFrames = 2000;  // 2 s at 1 kHz, then one idle frame ends the run

// One BIT run as test_engine.cpp's append_bit: rod held at 10 mm, spool swept in a triangle
// through null (+/-40 um), dP = gain * spool + 20 kPa noise, oil at 332.5 K (a value whose
// multiples are exact in binary64, so its mean over any subset of samples is exactly 332.5).
// Frame k of the run is out[first + k]; out.back() is the idle frame.
void append_bit(std::vector<SensorFrame>& out, std::uint64_t& time_us, std::uint16_t id,
                double usage_h, double gain_pa_m, core::Rng& rng) {
  for (int i = 0; i < kBitFrames; ++i) {
    const double phase = static_cast<double>(i) / kBitFrames;
    const double tri = phase < 0.5 ? 4 * phase - 1 : 3 - 4 * phase;
    SensorFrame f = ehsa::test::ehsa_frame();
    f.time_us = (time_us += 1000);
    f.phase = Phase::kBit;
    f.window_id = id;
    f.usage_h = usage_h;
    f.value[ehsa::core::kChPos] = 0.01;
    f.value[ehsa::core::kChSpool] = 40e-6 * tri;
    f.value[ehsa::core::kChDp] = gain_pa_m * f.value[ehsa::core::kChSpool] + 2e4 * rng.normal();
    f.value[ehsa::core::kChOilTemp] = 332.5;
    out.push_back(f);
  }
  SensorFrame idle = ehsa::test::ehsa_frame();
  idle.time_us = (time_us += 1000);
  idle.usage_h = usage_h;
  idle.value[ehsa::core::kChPos] = 0.01;
  idle.value[ehsa::core::kChOilTemp] = 332.5;
  out.push_back(idle);
}

// Everything but the counters of dropped frames and tainted runs (which must differ).
bool same_outcome(const HealthReport& a, HealthReport b) {
  b.frames_rejected = a.frames_rejected;
  b.rejected_invalid = a.rejected_invalid;
  b.rejected_non_finite = a.rejected_non_finite;
  b.rejected_time = a.rejected_time;
  b.rejected_usage = a.rejected_usage;
  b.rejected_range = a.rejected_range;
  b.rejected_jump = a.rejected_jump;
  b.rejected_stuck = a.rejected_stuck;
  b.bits_tainted = a.bits_tainted;
  return ehsa::test::reports_bit_identical(a, b);
}

constexpr std::uint32_t kDropBits = eng::kHealthFrameNonFinite | eng::kHealthFrameInvalid |
                                    eng::kHealthFrameTimeBackwards | eng::kHealthFrameOutOfRange |
                                    eng::kHealthFrameJump | eng::kHealthFrameStuck |
                                    eng::kHealthFrameUsageInvalid;
constexpr std::uint32_t kInputBits = kDropBits | eng::kHealthFrameTimeGap |
                                     eng::kHealthFrameReanchored | eng::kHealthOilTempRejected |
                                     eng::kHealthBitTainted;

struct Step {
  Status status;
  HealthReport report;
};

class PhmEngineBadInputTest : public ::testing::Test {
 protected:
  static EngineConfig config() {
    EngineConfig c = ehsa::test::synthetic_engine_config();
    c.chains[0].pressure_gain.gain.regression = ehsa::features::GainRegression::kPressureOnSpool;
    return c;
  }

  // Feeds the synthetic history (seed 3) until the filter has run a few updates; returns the
  // usage time reached and the last feature, the level the BIT gains continue from.
  static void prime(PhmEngine& e, double& usage_h, double& gain) {
    ehsa::eval::SyntheticHistoryConfig hc;
    hc.seed = 3;
    HealthReport r;
    int updates = 0;  // (the filter's own count survives a re-init of the engine)
    for (const auto& p : ehsa::eval::make_synthetic_history(hc)) {
      ASSERT_EQ(e.step_feature(p.usage_h, p.feature, r), Status::kOk);
      ehsa::test::finish_prediction(e, r);
      usage_h = p.usage_h;
      gain = p.feature;
      if (r.chains[0].prognosis_active && ++updates > 3) return;
    }
    FAIL() << "the history never reached prognosis";
  }

  void SetUp() override {
    clean_ = std::make_unique<PhmEngine>();
    dirty_ = std::make_unique<PhmEngine>();
    ASSERT_EQ(clean_->init(config()), Status::kOk);
    ASSERT_EQ(dirty_->init(config()), Status::kOk);
    double usage_h = 0.0, gain = 0.0;
    prime(*clean_, usage_h, gain);
    prime(*dirty_, usage_h, gain);
    ASSERT_TRUE(clean_->last_report().chains[0].alarm && clean_->last_report().chains[0].prognosis_active);
    core::Rng rng(21);
    std::uint64_t t = 0;
    for (std::uint16_t b = 0; b < 3; ++b) {
      first_[b] = frames_.size();
      append_bit(frames_, t, static_cast<std::uint16_t>(b + 1), usage_h + 2.0 * (b + 1),
                 gain * (1.0 - 0.002 * b), rng);
    }
  }

  // Index in frames_ of frame k of BIT b (0-based).
  std::size_t at(int b, int k) const { return first_[b] + static_cast<std::size_t>(k); }

  static std::vector<Step> run(PhmEngine& e, const std::vector<SensorFrame>& frames) {
    std::vector<Step> out;
    HealthReport r;
    for (const auto& f : frames) {
      const Status s = e.step(f, r);
      out.push_back({s, r});
    }
    return out;
  }

  // The clean frames with `bad` inserted after frame index i (bad.first == i).
  std::vector<SensorFrame> with_inserted(
      const std::vector<std::pair<std::size_t, SensorFrame>>& bad) const {
    std::vector<SensorFrame> out;
    std::size_t j = 0;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      out.push_back(frames_[i]);
      while (j < bad.size() && bad[j].first == i) out.push_back(bad[j++].second);
    }
    return out;
  }

  // A copy of frame i, 1 us later (still before frame i + 1), for insertion after it.
  SensorFrame copy_after(std::size_t i) const {
    SensorFrame f = frames_[i];
    f.time_us += 1;
    return f;
  }

  // Runs the clean frames and `dirty`; the bad frames must all be dropped with `bit` set,
  // everything else must match bit for bit.
  void expect_dropped_without_effect(const std::vector<SensorFrame>& dirty, std::uint32_t bit,
                                     Status expected, std::size_t bad_count) {
    const auto a = run(*clean_, frames_);
    const auto b = run(*dirty_, dirty);
    ASSERT_EQ(b.size(), a.size() + bad_count);
    std::size_t flagged = 0;
    for (const auto& s : b) {
      if (s.report.status & bit) {
        ++flagged;
        EXPECT_EQ(s.status, expected);
      }
    }
    EXPECT_EQ(flagged, bad_count);
    EXPECT_EQ(b.back().report.frames_rejected, a.back().report.frames_rejected + bad_count);
    EXPECT_EQ(b.back().report.bits_tainted, 0u);
    EXPECT_TRUE(same_outcome(a.back().report, b.back().report));
    EXPECT_EQ(dirty_->filter().update_count(), clean_->filter().update_count());
    EXPECT_EQ(dirty_->detector().accepted(), clean_->detector().accepted());
  }

  // BIT 1 (index 1) of `dirty` must end tainted with `cause`, and BIT 2 must give what an
  // engine given only BITs 0 and 2 gives (BIT 2 shifted by shift_us, as in `dirty`).
  void expect_tainted_then_recovered(const std::vector<SensorFrame>& dirty, std::uint32_t cause,
                                     std::uint64_t shift_us = 0) {
    std::vector<SensorFrame> without;  // BITs 0 and 2 only
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      if (i < first_[1]) without.push_back(frames_[i]);
      if (i >= first_[2]) {
        without.push_back(frames_[i]);
        without.back().time_us += shift_us;
      }
    }
    const auto a = run(*clean_, without);
    HealthReport r;
    std::uint64_t detector_before = 0, filter_before = 0;
    bool tainted_seen = false;
    for (std::size_t i = 0; i < dirty.size(); ++i) {
      if (dirty[i].phase == Phase::kBit && dirty[i].window_id == 2 && detector_before == 0) {
        detector_before = dirty_->detector().accepted();
        filter_before = dirty_->filter().update_count();
      }
      (void)dirty_->step(dirty[i], r);
      if (r.status & eng::kHealthBitTainted) {
        ASSERT_FALSE(tainted_seen) << "only BIT 2 is tainted";
        tainted_seen = true;
        EXPECT_FALSE(r.chains[0].feature_new);
        EXPECT_EQ(r.bit_taint, cause);
        EXPECT_EQ(r.bits_tainted, 1u);
        EXPECT_EQ(dirty_->detector().accepted(), detector_before);
        EXPECT_EQ(dirty_->filter().update_count(), filter_before);
      }
    }
    EXPECT_TRUE(tainted_seen);
    EXPECT_EQ(r.bit_taint, 0u);  // BIT 3 was clean
    EXPECT_TRUE(r.chains[0].feature_new);
    EXPECT_TRUE(same_outcome(a.back().report, r));
    EXPECT_EQ(dirty_->filter().update_count(), clean_->filter().update_count());
  }

  std::unique_ptr<PhmEngine> clean_, dirty_;
  std::vector<SensorFrame> frames_;
  std::size_t first_[3] = {0, 0, 0};
};

}  // namespace

TEST_F(PhmEngineBadInputTest, CleanBitsTripNoInputCheckAndEachYieldsAFeature) {
  const auto a = run(*clean_, frames_);
  std::uint32_t seen = 0;
  int features = 0;
  for (const auto& s : a) {
    seen |= s.report.status;
    features += s.report.chains[0].feature_new ? 1 : 0;
    EXPECT_EQ(s.status, Status::kOk);
  }
  EXPECT_EQ(seen & kInputBits, 0u);
  EXPECT_EQ(features, 3);
}

TEST_F(PhmEngineBadInputTest, NaNAndInfAreDroppedAndChangeNothing) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<std::size_t, SensorFrame>> bad;
  SensorFrame f = copy_after(at(1, 100));
  f.value[ehsa::core::kChSpool] = std::numeric_limits<double>::quiet_NaN();
  bad.push_back({at(1, 100), f});
  f = copy_after(at(1, 700));
  f.value[ehsa::core::kChPos] = inf;
  bad.push_back({at(1, 700), f});
  f = copy_after(at(1, 1300));
  f.value[ehsa::core::kChDp] = -inf;
  bad.push_back({at(1, 1300), f});
  f = copy_after(at(1, 1900));
  f.usage_h = inf;
  bad.push_back({at(1, 1900), f});
  expect_dropped_without_effect(with_inserted(bad), eng::kHealthFrameNonFinite,
                                Status::kNotFinite, bad.size());
  EXPECT_EQ(dirty_->last_report().rejected_non_finite, bad.size());
}

TEST_F(PhmEngineBadInputTest, OutOfRangeValuesAreDroppedWithTheirChannelNamed) {
  const eng::FrameChecks& k = config().checks;
  std::vector<std::pair<std::size_t, SensorFrame>> bad;
  SensorFrame f = copy_after(at(1, 200));
  f.value[ehsa::core::kChPos] = ehsa::test::limits(k, ehsa::core::kChPos).max + 0.02;  // 20 mm beyond the stroke margin
  bad.push_back({at(1, 200), f});
  f = copy_after(at(1, 900));
  f.value[ehsa::core::kChSpool] = ehsa::test::limits(k, ehsa::core::kChSpool).min * 2.0;
  bad.push_back({at(1, 900), f});
  f = copy_after(at(1, 2000));  // an idle frame: the check is not only for BIT frames
  f.value[ehsa::core::kChDp] = -40e6;              // beyond any supply pressure
  bad.push_back({at(1, 2000), f});
  f = copy_after(at(2, 1500));
  f.value[ehsa::core::kChDp] = 40e6;
  bad.push_back({at(2, 1500), f});
  const auto dirty = with_inserted(bad);
  HealthReport r;
  std::vector<ehsa::core::ChannelMask> channels;
  for (const auto& fr : dirty) {
    const Status s = dirty_->step(fr, r);
    if (fr.time_us % 1000 == 1) {  // an inserted one (the clean ones are on a 1 ms grid)
      EXPECT_EQ(s, Status::kOutOfRange);
      EXPECT_TRUE(r.status & eng::kHealthFrameOutOfRange);
      channels.push_back(r.channels);
    }
  }
  const std::vector<ehsa::core::ChannelMask> want = {
      core::channel_bit(ehsa::core::kChPos), core::channel_bit(ehsa::core::kChSpool),
      core::channel_bit(ehsa::core::kChDp), core::channel_bit(ehsa::core::kChDp)};
  EXPECT_EQ(channels, want);
  ASSERT_EQ(dirty_->init(config()), Status::kOk);
  double usage_h = 0.0, gain = 0.0;
  prime(*dirty_, usage_h, gain);
  expect_dropped_without_effect(dirty, eng::kHealthFrameOutOfRange, Status::kOutOfRange,
                                bad.size());
  EXPECT_EQ(dirty_->last_report().rejected_range, bad.size());
}

TEST_F(PhmEngineBadInputTest, RangeLimitsAreInclusive) {
  const eng::FrameChecks& k = config().checks;
  SensorFrame f = ehsa::test::ehsa_frame();  // idle: no jump check, only the range
  f.time_us = 1000;
  f.value[ehsa::core::kChPos] = ehsa::test::limits(k, ehsa::core::kChPos).min;
  f.value[ehsa::core::kChSpool] = ehsa::test::limits(k, ehsa::core::kChSpool).max;
  f.value[ehsa::core::kChDp] = ehsa::test::limits(k, ehsa::core::kChDp).max;
  HealthReport r;
  EXPECT_EQ(dirty_->step(f, r), Status::kOk);
  EXPECT_EQ(r.status & kInputBits, 0u);
  f.time_us += 1000;
  f.value[ehsa::core::kChDp] = std::nextafter(ehsa::test::limits(k, ehsa::core::kChDp).max, 1e300);  // one ulp beyond
  EXPECT_EQ(dirty_->step(f, r), Status::kOutOfRange);
  EXPECT_EQ(r.channels, core::channel_bit(ehsa::core::kChDp));
}

TEST_F(PhmEngineBadInputTest, SpikesAreDroppedAsJumpsAndDoNotTaintTheRun) {
  std::vector<std::pair<std::size_t, SensorFrame>> bad;
  SensorFrame f = copy_after(at(1, 300));
  f.value[ehsa::core::kChDp] += 8e6;  // above the 5.5 MPa per sample allowance, inside the range
  bad.push_back({at(1, 300), f});
  f = copy_after(at(1, 301));
  f.value[ehsa::core::kChPos] += 2e-3;
  bad.push_back({at(1, 301), f});
  f = copy_after(at(1, 1200));
  f.value[ehsa::core::kChSpool] -= 3e-4;
  bad.push_back({at(1, 1200), f});
  expect_dropped_without_effect(with_inserted(bad), eng::kHealthFrameJump, Status::kOutOfRange,
                                bad.size());
  EXPECT_EQ(dirty_->last_report().rejected_jump, bad.size());
}

TEST_F(PhmEngineBadInputTest, AStepIsReanchoredAfterItsJumpLimitAndTaintsOnlyItsRun) {
  const std::uint32_t k_after = config().checks.reanchor_after;
  std::vector<SensorFrame> dirty = frames_;
  const int k0 = 1000;
  for (int k = k0; k < kBitFrames; ++k) dirty[at(1, k)].value[ehsa::core::kChDp] += 10e6;  // a lasting offset
  // The run of frames around the step, checked one by one.
  HealthReport r;
  for (std::size_t i = 0; i < dirty.size(); ++i) {
    const Status s = dirty_->step(dirty[i], r);
    if (i < at(1, k0) || i > at(1, k0 + 20)) continue;
    const std::size_t n = i - at(1, k0);
    if (n < k_after) {
      EXPECT_TRUE(r.status & eng::kHealthFrameJump) << n;
      EXPECT_EQ(s, Status::kOutOfRange);
      EXPECT_EQ(r.channels, core::channel_bit(ehsa::core::kChDp));
    } else if (n == k_after) {
      EXPECT_TRUE(r.status & eng::kHealthFrameReanchored) << n;
      EXPECT_FALSE(r.status & eng::kHealthFrameJump);
      EXPECT_EQ(s, Status::kOk);
    } else {
      EXPECT_EQ(r.status & kInputBits, 0u) << n;  // the new level is the reference
    }
  }
  ASSERT_EQ(dirty_->init(config()), Status::kOk);
  double usage_h = 0.0, gain = 0.0;
  prime(*dirty_, usage_h, gain);
  expect_tainted_then_recovered(dirty, eng::kTaintReanchored);
}

TEST_F(PhmEngineBadInputTest, AStuckChannelIsDroppedWhileStuckAndTaintsTheRun) {
  const std::uint32_t m = ehsa::test::limits(config().checks, ehsa::core::kChDp).stuck_frames;
  ASSERT_GT(m, 0u);
  std::vector<SensorFrame> dirty = frames_;
  const int k0 = 800, k1 = 900;  // dP frozen at frame k0's value up to frame k1 (excluded)
  for (int k = k0 + 1; k < k1; ++k) dirty[at(1, k)].value[ehsa::core::kChDp] = dirty[at(1, k0)].value[ehsa::core::kChDp];
  HealthReport r;
  std::size_t first_stuck = 0, stuck = 0;
  for (std::size_t i = 0; i < dirty.size(); ++i) {
    const Status s = dirty_->step(dirty[i], r);
    if (r.status & eng::kHealthFrameStuck) {
      if (stuck++ == 0) first_stuck = i;
      EXPECT_EQ(s, Status::kInvalidArgument);
      EXPECT_EQ(r.channels, core::channel_bit(ehsa::core::kChDp));
      EXPECT_TRUE(r.bit_taint & eng::kTaintStuck);
    }
  }
  // m + 1 identical values make the first stuck frame (the value was the same "for more than
  // m frames"); dropped until the value moves at k1.
  EXPECT_EQ(first_stuck, at(1, k0) + m);
  EXPECT_EQ(stuck, static_cast<std::size_t>(k1 - k0) - m);
  EXPECT_EQ(r.rejected_stuck, stuck);
  ASSERT_EQ(dirty_->init(config()), Status::kOk);
  double usage_h = 0.0, gain = 0.0;
  prime(*dirty_, usage_h, gain);
  expect_tainted_then_recovered(dirty, eng::kTaintStuck);
}

// Found by fuzz_engine_step: a tainted run ended by the first frame of the next run (no idle
// frame between) must still say why on that step, though the new run has begun.
TEST_F(PhmEngineBadInputTest, ARunEndedByTheNextRunsFirstFrameStillReportsItsTaint) {
  std::vector<SensorFrame> dirty;
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (i != at(1, kBitFrames)) dirty.push_back(frames_[i]);  // BIT 2's idle frame removed
  for (std::size_t i = at(1, 801); i < at(1, 900); ++i) dirty[i].value[ehsa::core::kChDp] = dirty[at(1, 800)].value[ehsa::core::kChDp];
  expect_tainted_then_recovered(dirty, eng::kTaintStuck);
}

TEST_F(PhmEngineBadInputTest, ATimeGapInsideABitTaintsTheRun) {
  std::vector<SensorFrame> dirty = frames_;
  // 20 ms without samples after frame 1000 (limit 10 ms): the later frames are shifted.
  for (std::size_t i = at(1, 1001); i < dirty.size(); ++i) dirty[i].time_us += 20000;
  HealthReport r;
  std::size_t gaps = 0;
  for (std::size_t i = 0; i <= at(1, 1001); ++i) {
    EXPECT_EQ(dirty_->step(dirty[i], r), Status::kOk);
    gaps += (r.status & eng::kHealthFrameTimeGap) ? 1 : 0;
  }
  EXPECT_EQ(gaps, 1u);
  EXPECT_TRUE(r.status & eng::kHealthFrameTimeGap);  // on the frame after the gap, accepted
  EXPECT_EQ(r.bit_taint, eng::kTaintTimeGap);
  ASSERT_EQ(dirty_->init(config()), Status::kOk);
  double usage_h = 0.0, gain = 0.0;
  prime(*dirty_, usage_h, gain);
  expect_tainted_then_recovered(dirty, eng::kTaintTimeGap, 20000);
}

TEST_F(PhmEngineBadInputTest, MissingSamplesAboveTheirShareTaintTheRun) {
  // Every 10th sample of BIT 2 missing (10 % > 5 %): single gaps of 2 ms, below the 3-period
  // gap flag, so only the share says the grid is broken.
  std::vector<SensorFrame> dirty;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const bool in_bit2 = i >= at(1, 1) && i < at(1, kBitFrames);
    if (!(in_bit2 && (i - at(1, 0)) % 10 == 0)) dirty.push_back(frames_[i]);
  }
  HealthReport r;
  for (const auto& f : dirty) {
    (void)dirty_->step(f, r);
    EXPECT_FALSE(r.status & eng::kHealthFrameTimeGap);
  }
  ASSERT_EQ(dirty_->init(config()), Status::kOk);
  double usage_h = 0.0, gain = 0.0;
  prime(*dirty_, usage_h, gain);
  expect_tainted_then_recovered(dirty, eng::kTaintBadShare);
}

TEST_F(PhmEngineBadInputTest, MissingSamplesBelowTheirShareStillGiveAFeature) {
  // Every 50th sample missing (2 %): the run is used. Spool and dP pass through identical
  // filters fed the same (incomplete) sequence, so they stay proportional; the feature moves
  // only by the noise of the samples left out, ~1e-5 relative (fit standard error 1.4e-4
  // times sqrt(2 %)); 1e-3 bounds it without admitting a wrong fit.
  std::vector<SensorFrame> dirty;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const bool in_bit2 = i >= at(1, 1) && i < at(1, kBitFrames);
    if (!(in_bit2 && (i - at(1, 0)) % 50 == 0)) dirty.push_back(frames_[i]);
  }
  const auto a = run(*clean_, frames_);
  const auto b = run(*dirty_, dirty);
  EXPECT_EQ(b.back().report.bits_tainted, 0u);
  EXPECT_EQ(b.back().report.chains[0].feature_count, a.back().report.chains[0].feature_count);
  const auto feature_of_bit2 = [&](const std::vector<Step>& steps) {
    for (const auto& s : steps)
      if (s.report.chains[0].feature_new && s.report.usage_h == frames_[at(1, 0)].usage_h)
        return s.report.chains[0].feature;
    return std::numeric_limits<double>::quiet_NaN();
  };
  const double fa = feature_of_bit2(a), fb = feature_of_bit2(b);
  ASSERT_TRUE(std::isfinite(fa) && std::isfinite(fb));
  EXPECT_NEAR(fb, fa, 1e-3 * fa);
}

TEST_F(PhmEngineBadInputTest, DroppedFramesAboveTheirShareTaintTheRun) {
  std::vector<std::pair<std::size_t, SensorFrame>> bad;
  for (int k = 0; k < kBitFrames; k += 10) {  // one NaN frame per 10 good ones: 9 %
    SensorFrame f = copy_after(at(1, k));
    f.value[ehsa::core::kChDp] = std::numeric_limits<double>::quiet_NaN();
    bad.push_back({at(1, k), f});
  }
  expect_tainted_then_recovered(with_inserted(bad), eng::kTaintBadShare);
}

TEST_F(PhmEngineBadInputTest, TimeGoingBackwardsIsDroppedAndChangesNothing) {
  std::vector<std::pair<std::size_t, SensorFrame>> bad;
  SensorFrame f = frames_[at(1, 400)];  // the same time stamp again
  bad.push_back({at(1, 400), f});
  f = frames_[at(1, 401)];
  f.time_us -= 1500;
  bad.push_back({at(1, 401), f});
  f = frames_[at(2, 50)];
  f.time_us = 0;
  bad.push_back({at(2, 50), f});
  expect_dropped_without_effect(with_inserted(bad), eng::kHealthFrameTimeBackwards,
                                Status::kOutOfRange, bad.size());
  EXPECT_EQ(dirty_->last_report().rejected_time, bad.size());
}

TEST_F(PhmEngineBadInputTest, NegativeOrDecreasingUsageIsDroppedAndChangesNothing) {
  std::vector<std::pair<std::size_t, SensorFrame>> bad;
  SensorFrame f = copy_after(at(1, 500));
  f.usage_h = -1.0;
  bad.push_back({at(1, 500), f});
  f = copy_after(at(2, 500));
  f.usage_h -= 2.0;  // back to BIT 2's usage
  bad.push_back({at(2, 500), f});
  expect_dropped_without_effect(with_inserted(bad), eng::kHealthFrameUsageInvalid,
                                Status::kOutOfRange, bad.size());
  EXPECT_EQ(dirty_->last_report().rejected_usage, bad.size());
}

TEST_F(PhmEngineBadInputTest, AUsageClockSetBackIsAcceptedAfterItsRejections) {
  // The usage clock restarts lower (a maintenance reset, or a corrupted large value before):
  // reanchor_after frames are refused, then the new value is taken, so the engine is not
  // locked out for ever.
  const std::uint32_t k_after = config().checks.reanchor_after;
  HealthReport r;
  SensorFrame f = ehsa::test::ehsa_frame();
  f.time_us = 1000;
  f.usage_h = 100.0;
  ASSERT_EQ(dirty_->step(f, r), Status::kOk);
  f.usage_h = 40.0;
  for (std::uint32_t n = 0; n < k_after; ++n) {
    f.time_us += 1000;
    EXPECT_EQ(dirty_->step(f, r), Status::kOutOfRange) << n;
    EXPECT_TRUE(r.status & eng::kHealthFrameUsageInvalid);
  }
  f.time_us += 1000;
  EXPECT_EQ(dirty_->step(f, r), Status::kOk);
  EXPECT_TRUE(r.status & eng::kHealthFrameReanchored);
  EXPECT_EQ(r.usage_h, 40.0);
  f.time_us += 1000;
  EXPECT_EQ(dirty_->step(f, r), Status::kOk);
  EXPECT_EQ(r.status & kInputBits, 0u);
}

TEST_F(PhmEngineBadInputTest, BadOilTemperaturesLeaveTheCompensationMeanAndKeepTheFrame) {
  EngineConfig c = config();
  c.chains[0].temperature_exponent = 0.7;  // the indicator depends on the run's mean oil temperature
  ASSERT_EQ(clean_->init(c), Status::kOk);
  ASSERT_EQ(dirty_->init(c), Status::kOk);
  double usage_h = 0.0, gain = 0.0;
  prime(*clean_, usage_h, gain);
  prime(*dirty_, usage_h, gain);
  std::vector<SensorFrame> dirty = frames_;
  dirty[at(1, 300)].value[ehsa::core::kChOilTemp] = 500.0;   // out of range
  dirty[at(1, 301)].value[ehsa::core::kChOilTemp] = 352.5;   // a 20 K spike
  dirty[at(1, 900)].value[ehsa::core::kChOilTemp] = std::numeric_limits<double>::quiet_NaN();
  const auto a = run(*clean_, frames_);
  const auto b = run(*dirty_, dirty);
  ASSERT_EQ(a.size(), b.size());
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b[i].status, a[i].status);  // every frame is used
    if (b[i].report.status & eng::kHealthOilTempRejected) {
      ++flagged;
      EXPECT_EQ(b[i].report.channels, core::channel_bit(ehsa::core::kChOilTemp));
    }
  }
  EXPECT_EQ(flagged, 3u);
  EXPECT_EQ(b.back().report.frames_rejected, a.back().report.frames_rejected);
  // The mean of the remaining samples is exactly 332.5 K (see append_bit), so the compensated
  // indicator is bit-identical.
  EXPECT_TRUE(same_outcome(a.back().report, b.back().report));
}

TEST_F(PhmEngineBadInputTest, CompensationWithoutAnyUsableTemperatureTaintsTheRun) {
  EngineConfig c = config();
  c.chains[0].temperature_exponent = 0.7;
  ASSERT_EQ(clean_->init(c), Status::kOk);
  ASSERT_EQ(dirty_->init(c), Status::kOk);
  double usage_h = 0.0, gain = 0.0;
  prime(*clean_, usage_h, gain);
  prime(*dirty_, usage_h, gain);
  std::vector<SensorFrame> dirty = frames_;
  for (int k = 0; k < kBitFrames; ++k) dirty[at(1, k)].value[ehsa::core::kChOilTemp] = 100.0;  // failed sensor
  expect_tainted_then_recovered(dirty, eng::kTaintNoTemperature);
}

// Too little data is not bad data: a run shorter than the settling time is incomplete
// (kHealthBitIncomplete), not tainted, and the detector sees nothing of it either.
TEST_F(PhmEngineBadInputTest, AShortCleanRunIsIncompleteNotTainted) {
  std::vector<SensorFrame> frames(frames_.begin(), frames_.begin() + 100);  // 0.1 s of BIT 1
  SensorFrame idle = frames_[at(0, kBitFrames)];
  idle.time_us = frames.back().time_us + 1000;
  frames.push_back(idle);
  const std::uint64_t before = dirty_->detector().accepted();
  const auto b = run(*dirty_, frames);
  EXPECT_TRUE(b.back().report.status & eng::kHealthBitIncomplete);
  EXPECT_FALSE(b.back().report.status & eng::kHealthBitTainted);
  EXPECT_EQ(b.back().report.bit_taint, 0u);
  EXPECT_EQ(b.back().report.bits_tainted, 0u);
  EXPECT_EQ(dirty_->detector().accepted(), before);
}

TEST_F(PhmEngineBadInputTest, InitRefusesInconsistentChecks) {
  EngineConfig c = config();
  ehsa::test::limits(c.checks, ehsa::core::kChDp).min = ehsa::test::limits(c.checks, ehsa::core::kChDp).max;
  EXPECT_EQ(dirty_->init(c), Status::kInvalidArgument);
  c = config();
  ehsa::test::limits(c.checks, ehsa::core::kChSpool).max_step = 0.0;
  EXPECT_EQ(dirty_->init(c), Status::kInvalidArgument);
  c = config();
  ehsa::test::limits(c.checks, ehsa::core::kChPos).max_rate_per_s = std::numeric_limits<double>::infinity();
  EXPECT_EQ(dirty_->init(c), Status::kInvalidArgument);
  c = config();
  c.checks.reanchor_after = 0;
  EXPECT_EQ(dirty_->init(c), Status::kInvalidArgument);
  c = config();
  c.checks.bit_max_bad_share = 1.5;
  EXPECT_EQ(dirty_->init(c), Status::kInvalidArgument);
  c = config();
  c.checks.bit_max_gap_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(dirty_->init(c), Status::kInvalidArgument);
  c = config();
  c.checks.usage_min_h = std::numeric_limits<double>::infinity();
  EXPECT_EQ(dirty_->init(c), Status::kInvalidArgument);
  // The refused configurations left the primed engine as it was.
  EXPECT_TRUE(dirty_->last_report().chains[0].prognosis_active);
}

// The monitor on its own, against the closed forms of its limits.
TEST(ChannelMonitorTest, JumpAllowanceIsStepPlusRateTimesTheTimeSinceThePreviousSample) {
  eng::ChannelMonitor m;
  m.configure(eng::ChannelLimits{-100.0, 100.0, 1.0, 1000.0, 0}, 3);
  m.start(0.0, 0);
  // 1 ms later the allowance is 1 + 1000 * 0.001 = 2.
  EXPECT_EQ(m.judge(1.999, 1000), eng::ChannelVerdict::kOk);
  m.accept(1.999);
  EXPECT_EQ(m.judge(1.999 + 2.01, 2000), eng::ChannelVerdict::kJump);
  // After a missing sample (2 ms since the previous judged one) the allowance is 3.
  EXPECT_EQ(m.judge(1.999 + 2.99, 4000), eng::ChannelVerdict::kOk);
}

TEST(ChannelMonitorTest, AStepIsReanchoredAfterReanchorAfterJumps) {
  eng::ChannelMonitor m;
  m.configure(eng::ChannelLimits{-100.0, 100.0, 1.0, 0.0, 0}, 3);
  m.start(0.0, 0);
  for (std::uint64_t k = 1; k <= 3; ++k)
    EXPECT_EQ(m.judge(10.0, k * 1000), eng::ChannelVerdict::kJump);
  EXPECT_EQ(m.judge(10.0, 4000), eng::ChannelVerdict::kReanchored);
  m.accept(10.0);
  EXPECT_EQ(m.judge(10.5, 5000), eng::ChannelVerdict::kOk);
  EXPECT_EQ(m.jumps(), 0u);
}

TEST(ChannelMonitorTest, StuckMeansMoreThanStuckFramesIdenticalSamples) {
  eng::ChannelMonitor m;
  m.configure(eng::ChannelLimits{-100.0, 100.0, 1.0, 0.0, 4}, 3);
  m.start(0.5, 0);
  // Samples 2..4 repeat the first: 4 identical values, not stuck; the 5th is.
  for (std::uint64_t k = 1; k <= 3; ++k)
    EXPECT_EQ(m.judge(0.5, k * 1000), eng::ChannelVerdict::kOk);
  EXPECT_EQ(m.judge(0.5, 4000), eng::ChannelVerdict::kStuck);
  EXPECT_EQ(m.judge(0.5, 5000), eng::ChannelVerdict::kStuck);
  EXPECT_EQ(m.judge(0.5000001, 6000), eng::ChannelVerdict::kOk);  // it moved
  // -0.0 and +0.0 compare equal but are different bits: not a repeat.
  m.start(0.0, 0);
  for (std::uint64_t k = 1; k <= 8; ++k)
    EXPECT_EQ(m.judge(k % 2 ? -0.0 : 0.0, k * 1000), eng::ChannelVerdict::kOk);
}
