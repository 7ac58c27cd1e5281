#include <gtest/gtest.h>

#include "ehsa/core/ring_buffer.hpp"
#include "ehsa/core/static_vector.hpp"

using ehsa::core::RingBuffer;
using ehsa::core::StaticVector;
using ehsa::core::Status;

TEST(StaticVectorTest, RefusesPushBeyondCapacityAndKeepsContents) {
  StaticVector<int, 3> v;
  EXPECT_EQ(v.push_back(1), Status::kOk);
  EXPECT_EQ(v.push_back(2), Status::kOk);
  EXPECT_EQ(v.push_back(3), Status::kOk);
  EXPECT_EQ(v.push_back(4), Status::kCapacityExceeded);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 1);
  EXPECT_EQ(v[2], 3);
  EXPECT_EQ(v.back(), 3);
}

TEST(StaticVectorTest, ResizeAboveCapacityLeavesSizeUnchanged) {
  StaticVector<double, 4> v;
  ASSERT_EQ(v.resize(2), Status::kOk);
  EXPECT_EQ(v.resize(5), Status::kCapacityExceeded);
  EXPECT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1], 0.0);
}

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

TEST(StaticVectorTest, IteratesPopsAndClearsWithinItsStorage) {
  StaticVector<int, 4> v;
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(v.capacity(), 4u);
  for (int i = 0; i < 4; ++i) ASSERT_EQ(v.push_back(10 * i), Status::kOk);
  EXPECT_TRUE(v.full());
  int sum = 0;
  for (int x : v) sum += x;
  EXPECT_EQ(sum, 60);
  const StaticVector<int, 4>& cv = v;
  int csum = 0;
  for (const int* p = cv.begin(); p != cv.end(); ++p) csum += *p;
  EXPECT_EQ(csum, 60);
  EXPECT_EQ(cv.data()[3], 30);
  EXPECT_EQ(cv[1], 10);
  EXPECT_EQ(cv.back(), 30);
  v.back() = 31;
  v.data()[0] = 1;
  EXPECT_EQ(v[3], 31);
  EXPECT_EQ(v[0], 1);
  v.pop_back();
  EXPECT_EQ(v.size(), 3u);
  v.clear();
  EXPECT_TRUE(v.empty());
  v.pop_back();  // on empty: stays empty, no underflow
  EXPECT_EQ(v.size(), 0u);
}
