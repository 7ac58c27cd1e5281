// Pacer behaviour on a fake clock (no real time in tests): absolute deadlines, late wakes,
// overruns with skipped periods, and the as-fast-as-possible mode.
#include "ehsa/hil/pacer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

using ehsa::hil::Pacer;
using ehsa::hil::PacerConfig;

// A clock that only moves when told: sleep_until jumps to the deadline plus a scripted wake-up
// latency; work() advances time as the loop body would.
class FakeClock final : public ehsa::hil::Clock {
 public:
  std::uint64_t now_ns() override { return t_; }
  void sleep_until_ns(std::uint64_t t_ns) override {
    sleeps.push_back(t_ns);
    const std::uint64_t latency = next_latency_ns;
    next_latency_ns = 0;
    if (t_ns > t_) t_ = t_ns;
    t_ += latency;
  }
  void work(std::uint64_t ns) { t_ += ns; }
  std::vector<std::uint64_t> sleeps;
  std::uint64_t next_latency_ns = 0;

 private:
  std::uint64_t t_ = 1'000'000'000;  // arbitrary non-zero origin
};

PacerConfig realtime_1ms() {
  PacerConfig c;
  c.period_ns = 1'000'000;
  c.realtime = true;
  c.tolerance_ns = 100'000;
  return c;
}

TEST(PacerTest, SleepsToAbsoluteDeadlinesSoWorkTimeDoesNotDrift) {
  FakeClock clock;
  Pacer p(realtime_1ms(), clock);
  p.start();
  const std::uint64_t t0 = clock.now_ns();
  (void)p.wait();  // first tick: no sleep
  for (int k = 1; k <= 5; ++k) {
    clock.work(300'000);  // 0.3 ms of work per iteration
    const auto tick = p.wait();
    EXPECT_EQ(tick.now_ns, t0 + static_cast<std::uint64_t>(k) * 1'000'000u);
    EXPECT_EQ(tick.period_ns, 1'000'000u);
  }
  ASSERT_EQ(clock.sleeps.size(), 5u);
  for (std::size_t k = 0; k < clock.sleeps.size(); ++k) {
    EXPECT_EQ(clock.sleeps[k], t0 + (k + 1) * 1'000'000u);  // the grid, not now + period
  }
  EXPECT_EQ(p.counters().deadline_misses(), 0u);
}

TEST(PacerTest, CountsAWakeLaterThanTheToleranceAsALateWake) {
  FakeClock clock;
  Pacer p(realtime_1ms(), clock);
  p.start();
  (void)p.wait();
  clock.next_latency_ns = 50'000;  // within tolerance
  (void)p.wait();
  clock.next_latency_ns = 250'000;  // beyond
  const auto late = p.wait();
  EXPECT_EQ(late.lateness_ns, 250'000);
  EXPECT_EQ(p.counters().late_wakes, 1u);
  EXPECT_EQ(p.counters().overruns, 0u);
  // The late wake does not shift the grid: the next deadline is still start + 3 ms.
  (void)p.wait();
  EXPECT_EQ(clock.sleeps.back(), clock.sleeps.front() + 2'000'000u);
}

TEST(PacerTest, CountsAnOverrunAndSkipsTheWholePeriodsItLost) {
  FakeClock clock;
  Pacer p(realtime_1ms(), clock);
  p.start();
  const std::uint64_t t0 = clock.now_ns();
  (void)p.wait();
  clock.work(3'500'000);  // deadline at 1 ms; now 3.5 ms: the periods ending at 2 and 3 ms lost
  const auto t = p.wait();
  EXPECT_EQ(t.lateness_ns, 2'500'000);
  EXPECT_EQ(p.counters().overruns, 1u);
  EXPECT_EQ(p.counters().skipped_periods, 2u);
  EXPECT_EQ(clock.sleeps.size(), 0u);  // no sleep when already late
  (void)p.wait();
  ASSERT_EQ(clock.sleeps.size(), 1u);
  EXPECT_EQ(clock.sleeps[0], t0 + 4'000'000u);  // back on the grid
  EXPECT_EQ(p.counters().deadline_misses(), 1u);
}

TEST(PacerTest, AnOverrunWithinTheToleranceIsNotAMiss) {
  FakeClock clock;
  Pacer p(realtime_1ms(), clock);
  p.start();
  (void)p.wait();
  clock.work(1'050'000);  // 50 us past the deadline, tolerance 100 us
  (void)p.wait();
  EXPECT_EQ(p.counters().deadline_misses(), 0u);
  EXPECT_EQ(p.counters().skipped_periods, 0u);
}

TEST(PacerTest, AsFastAsPossibleNeverSleepsAndMeasuresThePeriod) {
  FakeClock clock;
  PacerConfig c = realtime_1ms();
  c.realtime = false;
  Pacer p(c, clock);
  p.start();
  EXPECT_EQ(p.wait().period_ns, 0u);  // the first tick has no period
  clock.work(123);
  EXPECT_EQ(p.wait().period_ns, 123u);
  clock.work(5'000'000);
  EXPECT_EQ(p.wait().period_ns, 5'000'000u);
  EXPECT_TRUE(clock.sleeps.empty());
  EXPECT_EQ(p.counters().deadline_misses(), 0u);
  EXPECT_EQ(p.counters().ticks, 3u);
}

}  // namespace
