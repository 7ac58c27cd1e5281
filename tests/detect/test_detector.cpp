#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "alloc_counter.hpp"
#include "ehsa/core/rng.hpp"
#include "ehsa/detect/detector.hpp"

using ehsa::core::Rng;
using ehsa::core::Status;
using ehsa::detect::DetectionResult;
using ehsa::detect::Detector;
using ehsa::detect::DetectorConfig;
using ehsa::detect::DetectorState;
using ehsa::detect::Direction;
using ehsa::detect::ThresholdMethod;

namespace {

// Independent binomial cdf P(K <= k) by a direct lgamma sum (see test_statistics.cpp).
double reference_cdf(long k, long n, double p) {
  if (k < 0) return 0.0;
  if (k >= n) return 1.0;
  double sum = 0.0;
  for (long i = 0; i <= k; ++i) {
    const double di = static_cast<double>(i);
    sum += std::exp(std::lgamma(static_cast<double>(n) + 1.0) - std::lgamma(di + 1.0) -
                    std::lgamma(static_cast<double>(n - i) + 1.0) + di * std::log(p) +
                    static_cast<double>(n - i) * std::log1p(-p));
  }
  return sum;
}
// Smallest exceedance count whose confidence P(K < k) reaches the level.
long reference_k_star(long m, double p0, double level) {
  for (long k = 1; k <= m; ++k) {
    if (reference_cdf(k - 1, m, p0) >= level) return k;
  }
  return m + 1;
}
double phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Type-6 quantile from a sorted copy, written independently of the library.
double sorted_quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) + 1.0) * q;
  const auto j = static_cast<std::size_t>(std::floor(h));
  return v[j - 1] + (h - std::floor(h)) * (v[j] - v[j - 1]);
}

class DetectorTest : public ::testing::Test {
 protected:
  // Feeds a N(mean, sd) baseline; returns the values.
  std::vector<double> feed_baseline(Detector& d, Rng& rng, double mean = 0.0, double sd = 1.0) {
    std::vector<double> v;
    for (std::size_t i = 0; i < d.config().baseline_count; ++i) {
      v.push_back(rng.normal(mean, sd));
      const DetectionResult r = d.update(v.back());
      EXPECT_EQ(r.status, Status::kOk);
    }
    EXPECT_EQ(d.state(), DetectorState::kMonitoring);
    return v;
  }
  // Flushes the window with values that cannot exceed (between the thresholds). If the seeded
  // window (newest baseline values) happened to hold k* exceedances, the alarm may have latched
  // during the flush: clear it and flush again, so the test starts monitoring from a clean
  // window and an unlatched detector.
  void flush_window(Detector& d) {
    double lo = 0.0;
    double hi = 0.0;
    ASSERT_EQ(d.threshold(lo, hi), Status::kOk);
    const double mid = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi)
                       : std::isfinite(hi)                    ? hi - 1.0
                                                              : lo + 1.0;
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t i = 0; i < d.config().window; ++i) (void)d.update(mid);
      if (d.state() != DetectorState::kAlarm) break;
      d.reset_alarm();
    }
    const DetectionResult r = d.update(mid);
    ASSERT_EQ(r.exceedances, 0u);
    ASSERT_EQ(r.window_fill, d.config().window);
    ASSERT_EQ(r.state, DetectorState::kMonitoring);
  }
};

}  // namespace

TEST_F(DetectorTest, RejectsConfigurationsOutsideCapacityOrRangeAndKeepsThePrevious) {
  Detector d;
  EXPECT_EQ(d.update(1.0).status, Status::kNotInitialized);
  double lo = 0.0;
  double hi = 0.0;
  EXPECT_EQ(d.threshold(lo, hi), Status::kNotInitialized);
  DetectorConfig c;
  ASSERT_EQ(d.configure(c), Status::kOk);
  auto with = [](auto mutate) {
    DetectorConfig x;
    mutate(x);
    return x;
  };
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) { x.baseline_count = 513; })),
            Status::kCapacityExceeded);
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) { x.window = 257; })),
            Status::kCapacityExceeded);
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) { x.persistence_n = 65; })),
            Status::kCapacityExceeded);
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) { x.window = 0; })), Status::kInvalidArgument);
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) { x.baseline_count = 1; })),
            Status::kInvalidArgument);
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) { x.threshold_quantile = 0.0; })),
            Status::kInvalidArgument);
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) { x.threshold_quantile = 1.0; })),
            Status::kInvalidArgument);
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) {
              x.threshold_quantile = std::numeric_limits<double>::quiet_NaN();
            })),
            Status::kInvalidArgument);
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) { x.confidence_level = 1.0; })),
            Status::kInvalidArgument);
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) { x.persistence_k = 0; })),
            Status::kInvalidArgument);
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) {
              x.persistence_k = 3;
              x.persistence_n = 2;
            })),
            Status::kInvalidArgument);
  // (100 + 1) * 0.999 = 100.9 > 100: the empirical threshold would be the baseline maximum.
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) { x.threshold_quantile = 0.999; })),
            Status::kInvalidArgument);
  // ...which the normal fit can represent.
  Detector other;
  EXPECT_EQ(other.configure(with([](DetectorConfig& x) {
              x.threshold_quantile = 0.999;
              x.threshold_method = ThresholdMethod::kNormalFit;
            })),
            Status::kOk);
  // One value, p0 = 0.05: the best confidence is P(K < 1 | 1) = 0.95 < 0.99: never alarms.
  EXPECT_EQ(d.configure(with([](DetectorConfig& x) {
              x.window = 1;
              x.confidence_level = 0.99;
            })),
            Status::kInvalidArgument);
  EXPECT_EQ(d.config().window, 20u);
  EXPECT_EQ(d.config().baseline_count, 100u);
  EXPECT_EQ(d.state(), DetectorState::kCollectingBaseline);
}

TEST_F(DetectorTest, CollectsTheBaselineWithZeroConfidenceThenMonitors) {
  Detector d;
  ASSERT_EQ(d.configure(DetectorConfig{}), Status::kOk);
  double lo = 0.0;
  double hi = 0.0;
  EXPECT_EQ(d.threshold(lo, hi), Status::kNotReady);  // empty baseline
  Rng rng(41);
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) {
    v.push_back(rng.normal(5.0, 0.5));
    const DetectionResult r = d.update(v.back());
    ASSERT_EQ(r.status, Status::kOk);
    EXPECT_EQ(r.confidence, 0.0);
    EXPECT_EQ(r.sample_index, static_cast<std::uint64_t>(i));
    EXPECT_FALSE(r.alarm_condition);
    if (i < 99) {
      EXPECT_EQ(r.state, DetectorState::kCollectingBaseline);
      EXPECT_EQ(d.threshold(lo, hi), Status::kNotReady);
    }
  }
  EXPECT_EQ(d.state(), DetectorState::kMonitoring);
  // Baseline statistics against a two-pass computation (1e-12: 100 values of order 5).
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= 100.0;
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const DetectionResult r = d.update(5.0);
  EXPECT_NEAR(r.baseline_mean, mean, 1e-12);
  EXPECT_NEAR(r.baseline_sd, std::sqrt(ss / 99.0), 1e-12);
  EXPECT_EQ(r.state, DetectorState::kMonitoring);
  EXPECT_EQ(r.window_fill, 20u);  // seeded by the last 20 baseline values, plus this one
}

TEST_F(DetectorTest, ThresholdEqualsTheEmpiricalQuantileOfTheSortedBaseline) {
  for (Direction dir : {Direction::kRising, Direction::kFalling, Direction::kTwoSided}) {
    Detector d;
    DetectorConfig c;
    c.direction = dir;
    ASSERT_EQ(d.configure(c), Status::kOk);
    Rng rng(42);
    const std::vector<double> v = feed_baseline(d, rng, 2.0, 3.0);
    double lo = 0.0;
    double hi = 0.0;
    ASSERT_EQ(d.threshold(lo, hi), Status::kOk);
    // Interpolation between two neighbours of magnitude ~10: a few ulps.
    if (dir == Direction::kRising) {
      EXPECT_NEAR(hi, sorted_quantile(v, 0.95), 1e-13);
      EXPECT_EQ(lo, -std::numeric_limits<double>::infinity());
    } else if (dir == Direction::kFalling) {
      EXPECT_NEAR(lo, sorted_quantile(v, 0.05), 1e-13);
      EXPECT_EQ(hi, std::numeric_limits<double>::infinity());
    } else {
      EXPECT_NEAR(lo, sorted_quantile(v, 0.025), 1e-13);
      EXPECT_NEAR(hi, sorted_quantile(v, 0.975), 1e-13);
    }
    // About 5 % of the baseline lies beyond: type 6 puts the rank at (N+1) q, so exactly
    // floor((N + 1) p0) = 5 of 100 values are strictly beyond (2 + 2 for the two-sided split).
    long beyond = 0;
    for (double x : v) beyond += (x > hi || x < lo) ? 1 : 0;
    EXPECT_EQ(beyond, dir == Direction::kTwoSided ? 4 : 5);
  }
}

TEST_F(DetectorTest, NormalFitThresholdIsMeanPlusZTimesSd) {
  Detector d;
  DetectorConfig c;
  c.threshold_method = ThresholdMethod::kNormalFit;
  c.direction = Direction::kTwoSided;
  ASSERT_EQ(d.configure(c), Status::kOk);
  Rng rng(43);
  const std::vector<double> v = feed_baseline(d, rng, -1.0, 0.2);
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  double lo = 0.0;
  double hi = 0.0;
  ASSERT_EQ(d.threshold(lo, hi), Status::kOk);
  // z_0.975 = 1.959963984540054 (tables); Welford vs two-pass differ by ~1e-15 here.
  EXPECT_NEAR(hi, mean + 1.959963984540054 * sd, 1e-12);
  EXPECT_NEAR(lo, mean - 1.959963984540054 * sd, 1e-12);
}

// The repeatability floor: a baseline tighter than the floor gets the floor's thresholds,
// mean +/- z_q min_relative_sd |mean| (1e-12: the same arithmetic); a wider one keeps its own
// (the floor only widens); out-of-range floors are refused.
TEST_F(DetectorTest, RepeatabilityFloorWidensATightBaselinesThresholdsOnly) {
  DetectorConfig c;
  c.direction = Direction::kTwoSided;
  c.min_relative_sd = 0.01;
  Detector tight;
  ASSERT_EQ(tight.configure(c), Status::kOk);
  Rng rng(44);
  const std::vector<double> v = feed_baseline(tight, rng, 100.0, 0.05);  // sd 0.05 % of the mean
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double lo = 0.0, hi = 0.0;
  ASSERT_EQ(tight.threshold(lo, hi), Status::kOk);
  EXPECT_NEAR(hi, mean + 1.959963984540054 * 0.01 * mean, 1e-9);
  EXPECT_NEAR(lo, mean - 1.959963984540054 * 0.01 * mean, 1e-9);
  // A value 1.5 % above the mean no longer exceeds; without the floor it does.
  DetectorConfig off = c;
  off.min_relative_sd = 0.0;
  Detector plain;
  ASSERT_EQ(plain.configure(off), Status::kOk);
  Rng same(44);
  (void)feed_baseline(plain, same, 100.0, 0.05);
  double plo = 0.0, phi = 0.0;
  ASSERT_EQ(plain.threshold(plo, phi), Status::kOk);
  EXPECT_LT(phi, 1.015 * mean);
  EXPECT_GT(hi, 1.015 * mean);
  // A wide baseline (sd 5 %) keeps its empirical thresholds.
  Detector wide, wide_plain;
  ASSERT_EQ(wide.configure(c), Status::kOk);
  ASSERT_EQ(wide_plain.configure(off), Status::kOk);
  Rng r1(45), r2(45);
  (void)feed_baseline(wide, r1, 100.0, 5.0);
  (void)feed_baseline(wide_plain, r2, 100.0, 5.0);
  double wlo = 0.0, whi = 0.0, wplo = 0.0, wphi = 0.0;
  ASSERT_EQ(wide.threshold(wlo, whi), Status::kOk);
  ASSERT_EQ(wide_plain.threshold(wplo, wphi), Status::kOk);
  EXPECT_EQ(whi, wphi);
  EXPECT_EQ(wlo, wplo);
  for (double bad : {-0.1, 1.0, std::nan("")}) {
    c.min_relative_sd = bad;
    Detector d;
    EXPECT_EQ(d.configure(c), Status::kInvalidArgument) << bad;
  }
}

TEST_F(DetectorTest, RefusesNonFiniteValuesCountsThemAndKeepsState) {
  Detector d;
  ASSERT_EQ(d.configure(DetectorConfig{}), Status::kOk);
  Rng rng(44);
  for (int i = 0; i < 50; ++i) ASSERT_EQ(d.update(rng.normal()).status, Status::kOk);
  const DetectionResult r = d.update(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(r.status, Status::kNotFinite);
  EXPECT_EQ(r.rejected, 1u);
  EXPECT_EQ(r.sample_index, 50u);  // the index it would have taken
  EXPECT_EQ(d.accepted(), 50u);
  EXPECT_EQ(d.update(std::numeric_limits<double>::infinity()).rejected, 2u);
  EXPECT_EQ(d.state(), DetectorState::kCollectingBaseline);
  for (int i = 0; i < 50; ++i) ASSERT_EQ(d.update(rng.normal()).status, Status::kOk);
  EXPECT_EQ(d.state(), DetectorState::kMonitoring);  // exactly 100 accepted values
  for (int i = 0; i < 30; ++i) (void)d.update(rng.normal());
  const DetectionResult before = d.update(0.0);
  const DetectionResult after = d.update(-std::numeric_limits<double>::infinity());
  EXPECT_EQ(after.status, Status::kNotFinite);
  EXPECT_EQ(after.exceedances, before.exceedances);
  EXPECT_EQ(after.confidence, before.confidence);
  EXPECT_EQ(after.state, before.state);
  EXPECT_EQ(after.rejected, 3u);
}

TEST_F(DetectorTest, ConfidenceIsTheBinomialTailOfTheExceedancesInTheWindow) {
  Detector d;
  DetectorConfig c;
  c.window = 30;
  ASSERT_EQ(d.configure(c), Status::kOk);
  Rng rng(45);
  std::vector<double> all = feed_baseline(d, rng);
  double lo = 0.0;
  double hi = 0.0;
  ASSERT_EQ(d.threshold(lo, hi), Status::kOk);
  // A slowly rising mean so the counts sweep from healthy to alarm.
  for (int i = 0; i < 400; ++i) {
    all.push_back(rng.normal(0.004 * i, 1.0));
    const DetectionResult r = d.update(all.back());
    long k = 0;
    for (std::size_t j = all.size() - 30; j < all.size(); ++j) k += all[j] > hi ? 1 : 0;
    ASSERT_EQ(r.exceedances, static_cast<std::size_t>(k));
    ASSERT_EQ(r.window_fill, 30u);
    // Independent lgamma sum vs the library's log recurrence: 1e-12 absolute on a probability.
    ASSERT_NEAR(r.confidence, reference_cdf(k - 1, 30, 0.05), 1e-12) << "i " << i;
    ASSERT_EQ(r.alarm_condition, r.confidence >= 0.95);
  }
}

TEST_F(DetectorTest, WindowLongerThanBaselineReportsPartialConfidenceButAlarmsOnlyWhenFull) {
  // N = 20 < M = 60: the window starts with the 20 baseline values and fills during monitoring.
  // The confidence is the binomial tail over the values present; the alarm condition waits
  // for a full window, so even all-exceeding values cannot latch before update 40.
  Detector d;
  DetectorConfig c;
  c.baseline_count = 20;
  c.window = 60;
  c.threshold_quantile = 0.9;  // (20 + 1) 0.9 = 18.9 lies inside the 20 order statistics
  ASSERT_EQ(d.configure(c), Status::kOk);
  Rng rng(55);
  const std::vector<double> base = feed_baseline(d, rng);
  double lo = 0.0;
  double hi = 0.0;
  ASSERT_EQ(d.threshold(lo, hi), Status::kOk);
  long k = 0;
  for (double x : base) k += x > hi ? 1 : 0;
  ASSERT_EQ(k, 2);  // type 6: the values above x_(18.9) are x_(19), x_(20)
  for (std::size_t i = 1; i <= 40; ++i) {
    const DetectionResult r = d.update(hi + 5.0);
    ++k;
    ASSERT_EQ(r.window_fill, 20 + i);
    ASSERT_EQ(r.exceedances, static_cast<std::size_t>(k));
    ASSERT_NEAR(r.confidence, reference_cdf(k - 1, static_cast<long>(20 + i), 0.1), 1e-12);
    ASSERT_EQ(r.alarm_condition, i == 40) << "i " << i;
    ASSERT_EQ(r.latched_now, i == 40) << "i " << i;
  }
}

TEST_F(DetectorTest, FalseAlarmRateOnHealthyDataStaysWithinTheConfidenceLevel) {
  // 200 healthy histories, each with its own baseline, 3000 monitoring updates of the same
  // N(0, 1). Per history the threshold t_h is random, so the per-sample exceedance probability
  // is p_h = 1 - Phi(t_h) (not exactly p0), and the probability that a given update raises the
  // alarm condition is a_h = P(Binom(M, p_h) >= k*). The expected rate is mean_h a_h.
  const long m = 20;
  const long k_star = reference_k_star(m, 0.05, 0.95);
  ASSERT_EQ(k_star, 4);  // the figure quoted for the default window
  const int histories = 200;
  const int updates = 3000;
  double expected = 0.0;
  long alarms = 0;
  for (int h = 0; h < histories; ++h) {
    Detector d;
    ASSERT_EQ(d.configure(DetectorConfig{}), Status::kOk);
    ASSERT_EQ(d.alarm_exceedances(), static_cast<std::size_t>(k_star));
    Rng rng(46, static_cast<std::uint64_t>(h));
    (void)feed_baseline(d, rng);
    double lo = 0.0;
    double hi = 0.0;
    ASSERT_EQ(d.threshold(lo, hi), Status::kOk);
    const double p_h = 1.0 - phi(hi);
    expected += (1.0 - reference_cdf(k_star - 1, m, p_h)) / histories;
    // Skip the first M updates: their windows still hold baseline values, which are not
    // independent of the threshold.
    for (int i = 0; i < updates + m; ++i) {
      const DetectionResult r = d.update(rng.normal());
      if (i >= m && r.alarm_condition) ++alarms;
    }
  }
  const double rate = static_cast<double>(alarms) / (static_cast<double>(histories) * updates);
  // The alarm condition at the nominal p0 has probability 1 - P(K < k*) = 0.0159 <= 1 - level.
  EXPECT_LE(1.0 - reference_cdf(k_star - 1, m, 0.05), 0.05);
  // The claim: the measured per-update false-alarm rate is at most what the level allows.
  EXPECT_LE(rate, 0.05);
  EXPECT_LE(expected, 0.05);
  // And it agrees with the expectation. Overlapping windows correlate ~2M consecutive updates,
  // so the effective count is N_eff = histories * updates / (2M) = 15000; 5 sd of a Bernoulli
  // mean with N_eff trials bounds the sampling error (a false failure chance below 1e-6).
  const double n_eff = static_cast<double>(histories) * updates / (2.0 * m);
  EXPECT_NEAR(rate, expected, 5.0 * std::sqrt(expected * (1.0 - expected) / n_eff));
}

TEST_F(DetectorTest, LargeStepLatchesAfterExactlyKStarValuesFromACleanWindow) {
  Detector d;
  ASSERT_EQ(d.configure(DetectorConfig{}), Status::kOk);
  Rng rng(47);
  (void)feed_baseline(d, rng);
  flush_window(d);
  // Every post-step value exceeds (10 sd), none leaves the window before k* of them arrive
  // (k* = 4 < M = 20), so the count reaches k* on the k*-th value and not before.
  const std::size_t k_star = d.alarm_exceedances();
  for (std::size_t i = 1; i <= k_star; ++i) {
    const DetectionResult r = d.update(rng.normal(10.0, 1.0));
    EXPECT_EQ(r.exceedances, i);
    EXPECT_EQ(r.latched_now, i == k_star) << "i " << i;
    EXPECT_EQ(r.state, i == k_star ? DetectorState::kAlarm : DetectorState::kMonitoring);
  }
}

TEST_F(DetectorTest, ThreeSigmaStepIsDetectedWithinOneWindow) {
  // After a shift of 3 sd every value exceeds the threshold t with p1 = 1 - Phi(t - 3) (0.91 at
  // t = 1.645). Once the window holds only post-step values (M updates), the chance of still
  // being below k* is P(Binom(M, p1) < k*), computed per history: their sum bounds the chance
  // that any history misses the M-update deadline by luck. The delay is at least k* (the count
  // must grow from 0 in a clean window) and at most M.
  const long m = 20;
  double miss_bound = 0.0;
  for (int h = 0; h < 50; ++h) {
    Detector d;
    ASSERT_EQ(d.configure(DetectorConfig{}), Status::kOk);
    Rng rng(48, static_cast<std::uint64_t>(h));
    (void)feed_baseline(d, rng);
    flush_window(d);
    double lo = 0.0;
    double hi = 0.0;
    ASSERT_EQ(d.threshold(lo, hi), Status::kOk);
    const double p1 = 1.0 - phi(hi - 3.0);
    miss_bound += reference_cdf(static_cast<long>(d.alarm_exceedances()) - 1, m, p1);
    long delay = -1;
    for (long i = 1; i <= m && delay < 0; ++i) {
      if (d.update(rng.normal(3.0, 1.0)).state == DetectorState::kAlarm) delay = i;
    }
    EXPECT_GE(delay, static_cast<long>(d.alarm_exceedances())) << "history " << h;
    EXPECT_GT(delay, 0) << "history " << h << " not detected within M";
  }
  EXPECT_LT(miss_bound, 1e-6);  // the seeds' histories make a chance failure negligible
}

TEST_F(DetectorTest, SlowRampIsDetectedBeforeTheDerivedBound) {
  // Mean rises by r = 0.005 sd per update. Once the oldest value in the window is 2.5 sd above
  // the threshold, every value exceeds with probability >= Phi(2.5) = 0.9938, and
  // P(Binom(20, 0.9938) < 4) < 1e-30: detection must have happened by
  // t_bound = (t + 2.5) / r + M updates after the ramp starts.
  for (int h = 0; h < 20; ++h) {
    Detector d;
    ASSERT_EQ(d.configure(DetectorConfig{}), Status::kOk);
    Rng rng(49, static_cast<std::uint64_t>(h));
    (void)feed_baseline(d, rng);
    flush_window(d);
    d.reset_alarm();  // the flush cannot alarm, but start from a clean latch explicitly
    double lo = 0.0;
    double hi = 0.0;
    ASSERT_EQ(d.threshold(lo, hi), Status::kOk);
    const double r = 0.005;
    const long bound = static_cast<long>(std::ceil((hi + 2.5) / r)) + 20;
    long detected = -1;
    for (long i = 0; i <= bound && detected < 0; ++i) {
      if (d.update(rng.normal(r * static_cast<double>(i), 1.0)).latched_now) detected = i;
    }
    EXPECT_GE(detected, 0) << "history " << h;
  }
}

TEST_F(DetectorTest, PersistenceDelaysTheLatchByKMinusOneUpdates) {
  // From a clean window and a 10 sd step the alarm condition holds from the k*-th post-step
  // value on, on every update; k-of-n persistence then latches on the (k* + k - 1)-th.
  for (auto kn : {std::pair<std::size_t, std::size_t>{1, 1}, {3, 3}, {2, 5}, {6, 10}}) {
    Detector d;
    DetectorConfig c;
    c.persistence_k = kn.first;
    c.persistence_n = kn.second;
    ASSERT_EQ(d.configure(c), Status::kOk);
    Rng rng(50);
    (void)feed_baseline(d, rng);
    flush_window(d);
    const std::size_t expected = d.alarm_exceedances() + kn.first - 1;
    std::size_t latched_at = 0;
    for (std::size_t i = 1; i <= 40 && latched_at == 0; ++i) {
      if (d.update(rng.normal(10.0, 1.0)).latched_now) latched_at = i;
    }
    EXPECT_EQ(latched_at, expected) << kn.first << " of " << kn.second;
  }
}

TEST_F(DetectorTest, FallingDirectionDetectsADropAndIgnoresARise) {
  Detector d;
  DetectorConfig c;
  c.direction = Direction::kFalling;
  ASSERT_EQ(d.configure(c), Status::kOk);
  Rng rng(51);
  (void)feed_baseline(d, rng, 100.0, 1.0);
  flush_window(d);
  for (int i = 0; i < 200; ++i) {
    const DetectionResult r = d.update(rng.normal(110.0, 1.0));  // a rise: never beyond low
    ASSERT_EQ(r.exceedances, 0u);
    ASSERT_EQ(r.state, DetectorState::kMonitoring);
  }
  std::size_t latched_at = 0;
  for (std::size_t i = 1; i <= 20 && latched_at == 0; ++i) {
    if (d.update(rng.normal(90.0, 1.0)).latched_now) latched_at = i;
  }
  EXPECT_EQ(latched_at, d.alarm_exceedances());
}

TEST_F(DetectorTest, TwoSidedDetectsBothDirections) {
  for (double shift : {-10.0, 10.0}) {
    Detector d;
    DetectorConfig c;
    c.direction = Direction::kTwoSided;
    ASSERT_EQ(d.configure(c), Status::kOk);
    Rng rng(52);
    (void)feed_baseline(d, rng);
    flush_window(d);
    std::size_t latched_at = 0;
    for (std::size_t i = 1; i <= 20 && latched_at == 0; ++i) {
      if (d.update(rng.normal(shift, 1.0)).latched_now) latched_at = i;
    }
    EXPECT_EQ(latched_at, d.alarm_exceedances()) << "shift " << shift;
  }
}

TEST_F(DetectorTest, AlarmStaysLatchedUntilResetAndResetRecollectsTheBaseline) {
  Detector d;
  ASSERT_EQ(d.configure(DetectorConfig{}), Status::kOk);
  Rng rng(53);
  (void)feed_baseline(d, rng);
  for (int i = 0; i < 20; ++i) (void)d.update(10.0);
  ASSERT_EQ(d.state(), DetectorState::kAlarm);
  // Healthy values flush the window: the condition clears, the latch does not.
  for (int i = 0; i < 100; ++i) {
    const DetectionResult r = d.update(rng.normal(-1.0, 0.1));
    EXPECT_EQ(r.state, DetectorState::kAlarm);
    EXPECT_FALSE(r.latched_now);
  }
  EXPECT_LT(d.update(-1.0).confidence, 0.95);
  d.reset_alarm();
  EXPECT_EQ(d.state(), DetectorState::kMonitoring);
  double lo = 0.0;
  double hi = 0.0;
  EXPECT_EQ(d.threshold(lo, hi), Status::kOk);  // baseline kept
  d.reset();
  EXPECT_EQ(d.state(), DetectorState::kCollectingBaseline);
  EXPECT_EQ(d.threshold(lo, hi), Status::kNotReady);
  EXPECT_EQ(d.update(1.0).confidence, 0.0);
}

TEST_F(DetectorTest, MakesNoHeapAllocationAcrossBaselineAndMonitoring) {
  Detector d;
  DetectorConfig c;
  c.baseline_count = 512;  // the sort at baseline completion runs inside the scope
  c.window = 256;
  c.persistence_k = 3;
  c.persistence_n = 64;
  ASSERT_EQ(d.configure(c), Status::kOk);
  Rng rng(54);
  ehsa::test::AllocScope scope;
  long ok_count = 0;
  for (int i = 0; i < 20000; ++i) {
    ok_count += d.update(rng.normal(0.0001 * i, 1.0)).status == Status::kOk ? 1 : 0;
  }
  EXPECT_EQ(scope.stop().allocations, 0u);
  EXPECT_EQ(ok_count, 20000);
  EXPECT_EQ(d.state(), DetectorState::kAlarm);  // the ramp (2 sd by the end) was found
}

// ---- CUSUM beside the exceedance test -------------------------------------------------------

namespace {
// Page's recursion written independently: S = max(0, S + z - k) on z = (x - mean) / sd.
double page_step(double s, double z, double k) { return std::max(0.0, s + z - k); }
double sample_mean(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  return m / static_cast<double>(v.size());
}
double sample_sd(const std::vector<double>& v) {
  const double m = sample_mean(v);
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}
}  // namespace

TEST_F(DetectorTest, CusumIsOffByDefaultAndThenChangesNothing) {
  // Default off: the result of every update equals that of a detector whose (disabled) CUSUM
  // parameters differ, and the CUSUM fields stay zero, through a 3 sd step that latches.
  DetectorConfig other;
  other.cusum_drift = 0.1;
  other.cusum_threshold = 1.0;
  ASSERT_FALSE(DetectorConfig{}.cusum_enabled);
  Detector a;
  Detector b;
  ASSERT_EQ(a.configure(DetectorConfig{}), Status::kOk);
  ASSERT_EQ(b.configure(other), Status::kOk);
  Rng rng(70);
  for (int i = 0; i < 400; ++i) {
    const double x = rng.normal(i < 250 ? 0.0 : 3.0, 1.0);
    const DetectionResult ra = a.update(x);
    const DetectionResult rb = b.update(x);
    EXPECT_EQ(ra.state, rb.state);
    EXPECT_EQ(ra.confidence, rb.confidence);
    EXPECT_EQ(ra.alarm_condition, rb.alarm_condition);
    EXPECT_EQ(ra.alarm_condition, ra.exceedance_condition);
    EXPECT_EQ(ra.latched_now, rb.latched_now);
    EXPECT_EQ(ra.cusum, 0.0);
    EXPECT_FALSE(ra.cusum_condition);
  }
  EXPECT_EQ(a.state(), DetectorState::kAlarm);
}

TEST_F(DetectorTest, CusumRefusesANegativeDriftAndAThresholdOutsideItsRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double k : {-0.1, nan, std::numeric_limits<double>::infinity()}) {
    DetectorConfig c;
    c.cusum_drift = k;
    EXPECT_EQ(Detector::validate(c), Status::kInvalidArgument) << k;
  }
  for (double h : {0.0, -1.0, nan, 1.01 * ehsa::detect::kMaxCusumThreshold}) {
    DetectorConfig c;
    c.cusum_threshold = h;
    EXPECT_EQ(Detector::validate(c), Status::kInvalidArgument) << h;
  }
  DetectorConfig c;
  c.cusum_enabled = true;
  c.cusum_drift = 0.0;
  c.cusum_threshold = ehsa::detect::kMaxCusumThreshold;
  EXPECT_EQ(Detector::validate(c), Status::kOk);
}

TEST_F(DetectorTest, CusumFollowsPagesRecursionOnTheStandardisedValueInEachDirection) {
  // Reference: the baseline's sample mean and sd computed here, Page's recursion per side.
  // Tolerance 1e-9 absolute: the library's running mean/sd (Welford) and the two-pass values
  // here differ by rounding (~1e-15 relative), amplified by at most ~300 accumulated steps.
  for (Direction dir : {Direction::kRising, Direction::kFalling, Direction::kTwoSided}) {
    DetectorConfig c;
    c.direction = dir;
    c.cusum_enabled = true;
    c.cusum_drift = 0.5;
    c.cusum_threshold = 6.0;
    Detector d;
    ASSERT_EQ(d.configure(c), Status::kOk);
    Rng rng(71);
    const std::vector<double> base = feed_baseline(d, rng, 2.0, 0.5);
    const double mean = sample_mean(base);
    const double sd = sample_sd(base);
    double hi = 0.0;
    double lo = 0.0;
    bool crossed = false;
    for (int i = 0; i < 300; ++i) {
      const double shift = i < 100 ? 0.0 : (i < 200 ? 0.6 : -0.6);  // +1.2 sd, then -1.2 sd
      const double x = rng.normal(2.0 + shift, 0.5);
      const DetectionResult r = d.update(x);
      const double z = (x - mean) / sd;
      if (dir != Direction::kFalling) hi = std::min(4.0 * 6.0, page_step(hi, z, 0.5));
      if (dir != Direction::kRising) lo = std::min(4.0 * 6.0, page_step(lo, -z, 0.5));
      const double s = std::max(hi, lo);
      ASSERT_NEAR(r.cusum, s, 1e-9) << "dir " << static_cast<int>(dir) << " i " << i;
      EXPECT_EQ(r.cusum_condition, s >= 6.0);
      EXPECT_EQ(r.alarm_condition, r.cusum_condition || r.exceedance_condition);
      crossed = crossed || r.cusum_condition;
    }
    EXPECT_TRUE(crossed);  // a 1.2 sd shift for 100 values reaches h = 6 on every side used
    // reset_alarm() restarts the sum.
    d.reset_alarm();
    const DetectionResult r = d.update(mean);
    EXPECT_EQ(r.cusum, 0.0);
  }
}

TEST_F(DetectorTest, CusumStaysFiniteOnAConstantBaselineAndHugeValues) {
  DetectorConfig c;
  c.direction = Direction::kTwoSided;
  c.cusum_enabled = true;
  Detector d;
  ASSERT_EQ(d.configure(c), Status::kOk);
  for (std::size_t i = 0; i < c.baseline_count; ++i) (void)d.update(1.0);  // sd 0
  DetectionResult r = d.update(1.0);  // z = 0 / tiny = 0: no NaN
  EXPECT_EQ(r.cusum, 0.0);
  r = d.update(1.0 + 1e-12);
  EXPECT_TRUE(std::isfinite(r.cusum));
  EXPECT_TRUE(r.cusum_condition);
  r = d.update(std::numeric_limits<double>::max());
  EXPECT_TRUE(std::isfinite(r.cusum));
  r = d.update(-std::numeric_limits<double>::max());
  EXPECT_TRUE(std::isfinite(r.cusum));
  EXPECT_EQ(r.cusum, ehsa::detect::kCusumCap * c.cusum_threshold);
}

namespace {
// First update (0-based, from the end of the baseline) at which the exceedance condition held,
// and the unclamped CUSUM's path, over `updates` values of N(shift, 1) after a N(0, 1)
// baseline. The detector's own CUSUM runs with h at its maximum, so it never saturates and
// its statistic is the plain recursion, usable for any h chosen afterwards.
struct CusumRun {
  int first_exceedance = -1;
  std::vector<double> cusum;
};
CusumRun run_sequence(std::uint64_t stream, double shift, int updates, double drift) {
  DetectorConfig c;
  c.cusum_enabled = true;
  c.cusum_drift = drift;
  c.cusum_threshold = ehsa::detect::kMaxCusumThreshold;
  Detector d;
  (void)d.configure(c);
  Rng rng(72, stream);
  for (std::size_t i = 0; i < c.baseline_count; ++i) (void)d.update(rng.normal());
  CusumRun run;
  for (int i = 0; i < updates; ++i) {
    const DetectionResult r = d.update(rng.normal(shift, 1.0));
    if (run.first_exceedance < 0 && r.exceedance_condition) run.first_exceedance = i;
    run.cusum.push_back(r.cusum);
  }
  return run;
}
int first_crossing(const std::vector<double>& s, double h) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] >= h) return static_cast<int>(i);
  }
  return -1;
}
}  // namespace

TEST_F(DetectorTest, CusumDetectsAStepSoonerThanTheExceedanceTestAtTheSameFalseAlarmRate) {
  // Healthy: 400 histories of 50 updates after their own baseline. The false-alarm rate of a
  // test is the fraction of histories in which its condition held at least once. h is the
  // smallest value on a 0.05 grid whose CUSUM rate does not exceed the exceedance test's.
  // Then 400 histories with a step of delta sd at the first monitored value: the mean number
  // of post-step values until each condition first holds (censored at 51 when it never does).
  const int histories = 400;
  const int healthy_updates = 50;
  const double drift = 0.5;  // k = delta / 2 for delta = 1 sd
  std::vector<CusumRun> healthy;
  int exceedance_fa = 0;
  for (int h = 0; h < histories; ++h) {
    healthy.push_back(run_sequence(static_cast<std::uint64_t>(h), 0.0, healthy_updates, drift));
    exceedance_fa += healthy.back().first_exceedance >= 0 ? 1 : 0;
  }
  double h_star = 0.0;
  int cusum_fa = histories + 1;
  for (double h = 0.5; h <= 20.0 && cusum_fa > exceedance_fa; h += 0.05) {
    cusum_fa = 0;
    for (const CusumRun& r : healthy) cusum_fa += first_crossing(r.cusum, h) >= 0 ? 1 : 0;
    h_star = h;
  }
  ASSERT_LE(cusum_fa, exceedance_fa);
  // The exceedance test's rate is not trivially 0 or 1 here, so the matching means something.
  EXPECT_GT(exceedance_fa, histories / 20);
  EXPECT_LT(exceedance_fa, histories * 19 / 20);
  std::printf("healthy false alarms in %d updates: exceedance %d/%d, CUSUM(k %.2f, h %.2f) %d/%d\n",
              healthy_updates, exceedance_fa, histories, drift, h_star, cusum_fa, histories);
  for (double delta : {1.0, 2.0}) {
    double delay_e = 0.0;
    double delay_c = 0.0;
    for (int h = 0; h < histories; ++h) {
      const CusumRun r = run_sequence(static_cast<std::uint64_t>(100000 + h), delta,
                                 healthy_updates, drift);
      const int c = first_crossing(r.cusum, h_star);
      delay_e += (r.first_exceedance < 0 ? healthy_updates : r.first_exceedance) + 1;
      delay_c += (c < 0 ? healthy_updates : c) + 1;
    }
    delay_e /= histories;
    delay_c /= histories;
    std::printf("step %.1f sd: mean delay exceedance %.2f, CUSUM %.2f updates\n", delta,
                delay_e, delay_c);
    // The claim: shorter on average, by a margin well above the sampling error (the delays'
    // sd is ~2-4 updates, so the standard error of a 400-history mean is ~0.2).
    EXPECT_LT(delay_c, delay_e - 1.0) << "delta " << delta;
  }
}
