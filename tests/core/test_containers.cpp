#include <gtest/gtest.h>

#include "ehsa/core/ring_buffer.hpp"

using ehsa::core::RingBuffer;

TEST(RingBufferTest, OverwritesOldestWhenFull) {
  RingBuffer<int, 3> r;
  for (int i = 1; i <= 5; ++i) r.push(i);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r.oldest(), 3);
  EXPECT_EQ(r[1], 4);
  EXPECT_EQ(r.newest(), 5);
}

TEST(RingBufferTest, IndexesFromOldestBeforeWrap) {
  RingBuffer<int, 4> r;
  r.push(7);
  r.push(8);
  EXPECT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0], 7);
  EXPECT_EQ(r.newest(), 8);
  r.clear();
  EXPECT_TRUE(r.empty());
}

