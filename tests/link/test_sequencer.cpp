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
