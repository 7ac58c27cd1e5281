// Receive-side sequencer (include/ehsa/link/sequencer.hpp): every class of arrival, counters,
// wrap-around of the 32-bit sequence number, and the late-delivery (age) test.
#include "ehsa/link/sequencer.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

using ehsa::link::SequenceClass;
using ehsa::link::Sequencer;
using ehsa::link::SequencerConfig;

std::uint64_t n_of(const Sequencer& s, SequenceClass c) {
  return s.counters().per_class[static_cast<std::size_t>(c)];
}

// Frames 1 ms apart: time_us = 1000 * seq keeps time consistent with the sequence.
SequenceClass feed(Sequencer& s, std::uint32_t seq) { return s.classify(seq, 1000ull * seq + 1); }

TEST(SequencerTest, AcceptsTheFirstFrameAndConsecutiveOnesAsNew) {
  Sequencer s;
  for (std::uint32_t i = 5; i < 15; ++i) EXPECT_EQ(feed(s, i), SequenceClass::kNew);
  EXPECT_EQ(n_of(s, SequenceClass::kNew), 10u);
  EXPECT_EQ(s.counters().accepted(), 10u);
  EXPECT_EQ(s.counters().dropped(), 0u);
  EXPECT_EQ(s.newest_sequence(), 14u);
}

TEST(SequencerTest, AcceptsAJumpAsGapAndCountsTheLostFrames) {
  Sequencer s;
  EXPECT_EQ(feed(s, 0), SequenceClass::kNew);
  EXPECT_EQ(feed(s, 4), SequenceClass::kGap);
  EXPECT_EQ(s.counters().lost_frames, 3u);
  EXPECT_EQ(feed(s, 5), SequenceClass::kNew);
  EXPECT_EQ(feed(s, 105), SequenceClass::kGap);
  EXPECT_EQ(s.counters().lost_frames, 102u);
  EXPECT_EQ(s.counters().accepted(), 4u);
}

TEST(SequencerTest, DropsRepeatsOfTheNewestAndOfRecentFramesAsDuplicates) {
  Sequencer s;
  for (std::uint32_t i = 0; i < 10; ++i) (void)feed(s, i);
  EXPECT_EQ(feed(s, 9), SequenceClass::kDuplicate);
  EXPECT_EQ(feed(s, 3), SequenceClass::kDuplicate);
  EXPECT_EQ(n_of(s, SequenceClass::kDuplicate), 2u);
  EXPECT_EQ(s.newest_sequence(), 9u);  // state unchanged by dropped frames
}

TEST(SequencerTest, DropsALateArrivalOfASkippedFrameAsOutOfOrder) {
  Sequencer s;
  (void)feed(s, 0);
  (void)feed(s, 3);  // 1 and 2 skipped
  EXPECT_EQ(feed(s, 2), SequenceClass::kOutOfOrder);
  EXPECT_EQ(feed(s, 1), SequenceClass::kOutOfOrder);
  EXPECT_EQ(feed(s, 4), SequenceClass::kNew);
  EXPECT_EQ(n_of(s, SequenceClass::kOutOfOrder), 2u);
}

TEST(SequencerTest, TreatsFramesBeyondTheDuplicateHistoryAsOutOfOrder) {
  Sequencer s;
  for (std::uint32_t i = 0; i < 100; ++i) (void)feed(s, i);
  // 64-frame history: 99 - 36 = 63 back is still known, 99 - 35 = 64 back is not.
  EXPECT_EQ(feed(s, 36), SequenceClass::kDuplicate);
  EXPECT_EQ(feed(s, 35), SequenceClass::kOutOfOrder);
}

TEST(SequencerTest, ForgetsHistoryAcrossALargeGap) {
  Sequencer s;
  (void)feed(s, 0);
  (void)feed(s, 1);
  EXPECT_EQ(feed(s, 200), SequenceClass::kGap);
  // 1 was accepted but lies 199 back: beyond the history, so it can only be out of order.
  EXPECT_EQ(feed(s, 1), SequenceClass::kOutOfOrder);
  EXPECT_EQ(feed(s, 200), SequenceClass::kDuplicate);
}

TEST(SequencerTest, HandlesTheSequenceWrapAtTwoToThe32) {
  Sequencer s;
  EXPECT_EQ(s.classify(0xFFFFFFFEu, 10), SequenceClass::kNew);
  EXPECT_EQ(s.classify(0xFFFFFFFFu, 20), SequenceClass::kNew);
  EXPECT_EQ(s.classify(0u, 30), SequenceClass::kNew);
  EXPECT_EQ(s.classify(0xFFFFFFFFu, 20), SequenceClass::kDuplicate);
  EXPECT_EQ(s.classify(2u, 50), SequenceClass::kGap);
  EXPECT_EQ(s.counters().lost_frames, 1u);
}

TEST(SequencerTest, DropsANewerFrameWhoseTimeGoesBackwardsAsStale) {
  Sequencer s;
  EXPECT_EQ(s.classify(0, 5000), SequenceClass::kNew);
  EXPECT_EQ(s.classify(1, 4000), SequenceClass::kStale);  // sender clock backwards
  EXPECT_EQ(s.classify(2, 5000), SequenceClass::kStale);  // time did not advance
  EXPECT_EQ(s.classify(3, 6000), SequenceClass::kGap);    // 1 and 2 never accepted
  EXPECT_EQ(s.counters().lost_frames, 2u);
  EXPECT_EQ(n_of(s, SequenceClass::kStale), 2u);
  EXPECT_EQ(s.newest_time_us(), 6000u);
}

TEST(SequencerTest, DropsFramesDeliveredLaterThanTheMaximumAge) {
  Sequencer s(SequencerConfig{2000});
  // Sender time t, received at rx = t + 100 + delay: the fastest delivery sets the reference.
  EXPECT_EQ(s.classify(0, 0, 100), SequenceClass::kNew);
  EXPECT_EQ(s.classify(1, 1000, 1100 + 1500), SequenceClass::kNew);   // 1.5 ms late: kept
  EXPECT_EQ(s.classify(2, 2000, 2100 + 2500), SequenceClass::kStale);  // 2.5 ms late
  EXPECT_EQ(s.classify(3, 3000, 3100), SequenceClass::kGap);
  // A late duplicate is still a duplicate: the sequence class comes before the age.
  EXPECT_EQ(s.classify(3, 3000, 3100 + 9000), SequenceClass::kDuplicate);
}

TEST(SequencerTest, FollowsALastingLatencyStepAfterAboutMaxAgeOverTheCreep) {
  // max_age 2048 us: the reference creeps 2 us per frame. Latency 100 us, then 10 100 us for
  // good. Stale while 10 100 - reference > 2048, i.e. until the reference has risen from 100
  // to 8052: (8052 - 100) / 2 = 3976 frames, give or take the creep of the first frames.
  Sequencer s(SequencerConfig{2048});
  std::uint32_t seq = 0;
  for (; seq < 10; ++seq) {
    ASSERT_TRUE(ehsa::link::accepted(s.classify(seq, 1000ull * seq, 1000ull * seq + 100)));
  }
  std::uint64_t stale = 0;
  SequenceClass last = SequenceClass::kNew;
  for (int k = 0; k < 6000; ++k, ++seq) {
    last = s.classify(seq, 1000ull * seq, 1000ull * seq + 10100);
    if (last == SequenceClass::kStale) ++stale;
  }
  EXPECT_EQ(last, SequenceClass::kNew);  // accepted again
  // The first accepted frame after the stale run is a gap over exactly the stale ones.
  EXPECT_EQ(s.counters().lost_frames, stale);
  EXPECT_EQ(n_of(s, SequenceClass::kGap), 1u);
  EXPECT_GE(stale, 3960u);
  EXPECT_LE(stale, 3990u);
}

TEST(SequencerTest, IgnoresDeliveryDelayWithoutAMaximumAge) {
  Sequencer s;
  EXPECT_EQ(s.classify(0, 0, 0), SequenceClass::kNew);
  EXPECT_EQ(s.classify(1, 1000, 10'000'000), SequenceClass::kNew);
}

TEST(SequencerTest, ResetForgetsEverything) {
  Sequencer s;
  (void)feed(s, 10);
  (void)feed(s, 10);
  s.reset();
  EXPECT_FALSE(s.started());
  EXPECT_EQ(s.counters().dropped(), 0u);
  EXPECT_EQ(feed(s, 3), SequenceClass::kNew);
}

}  // namespace
