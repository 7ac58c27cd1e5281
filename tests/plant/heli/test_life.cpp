// Flight windows (heli/life.hpp, HELICOPTER.md 3.7): the window's integrals scaled to the
// flight give the pump the closed-form wear of the flown hours (its rate is constant: exact to
// round-off), the HP deposit and clogging grow flight by flight, and the debris ledger
// balances to round-off over the history.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ehsa/plant/heli/life.hpp"

using namespace ehsa::plant;

TEST(HeliLifeTest, WindowsScaleToTheFlightsAndTheLedgerBalances) {
  const HeliParams p;
  LifeSettings s;
  s.flight_hours = 6.0;
  s.flight_duration_h = 1.5;
  s.window_s = 0.05;
  s.drawn_flights = false;
  const std::vector<FlightRecord> life = run_life(p, s);
  ASSERT_EQ(life.size(), 4u);
  // Pump: (K/H) F R_p omega per second, over 6 FH = 6.1 mm^3 (1.018 mm^3/FH).
  const double rate = p.debris.pump_wear_coef_m3_n_m * p.debris.pump_contact_force_n * p.pump.pitch_radius_m *
                      p.pump.shaft_speed_rad_s;
  EXPECT_NEAR(life.back().pump_worn_m3 / (rate * 6.0 * 3600.0), 1.0, 1e-12);
  for (std::size_t f = 1; f < life.size(); ++f) {
    EXPECT_GT(life[f].hp_deposit_m3, life[f - 1].hp_deposit_m3);
    EXPECT_GT(life[f].hp_clogging, life[f - 1].hp_clogging);
    EXPECT_GT(life[f].seal_worn_m3, life[f - 1].seal_worn_m3);
  }
  const double produced = life.back().pump_worn_m3;
  EXPECT_LT(std::abs(life.back().ledger_balance_m3), 1e-13 * produced);
  // Most pump debris stays in the HP element (beta_5 = 200 with m = 3 on a 6 um median).
  EXPECT_GT(life.back().hp_deposit_m3, 0.5 * produced);
}

namespace {
double pump_rate_m3_s(const HeliParams& p) {
  return p.debris.pump_wear_coef_m3_n_m * p.debris.pump_contact_force_n * p.pump.pitch_radius_m * p.pump.shaft_speed_rad_s;
}
}  // namespace

// Drawn flights (3.7 steps 1-2): every duration in [1, 2.5] FH but the last (the remainder, so
// the history flies exactly its hours), ground temperatures inside the clip, the ambient one the
// ISA lapse below it at the pool segment's altitude, vibration factors in range; the pump wears
// the closed form of the flown hours plus one 0.1 s transition per flight (constant rate: exact
// to round-off, 1e-12) and 10x that
// when accelerated 10x; the same (seed, history) repeats every record to the bit and another
// history draws other flights (per-history streams: nothing depends on what else runs).
TEST(HeliLifeTest, DrawnFlightsFollowTheirDrawsAndStreams) {
  const HeliParams p;
  LifeSettings s;
  s.flight_hours = 6.0;
  s.window_s = 0.05;
  s.seed = 3;
  s.history = 1;
  const std::vector<FlightRecord> a = run_life(p, s);
  ASSERT_GE(a.size(), 3u);
  double fh = 0.0;
  std::vector<PoolSegment> pool = reference_segment_pool();
  for (std::size_t f = 0; f < a.size(); ++f) {
    const FlightRecord& r = a[f];
    if (f + 1 < a.size()) {
      EXPECT_GE(r.duration_h, s.min_flight_h);
      EXPECT_LE(r.duration_h, s.max_flight_h);
    }
    fh += r.duration_h;
    EXPECT_DOUBLE_EQ(r.fh, fh);
    EXPECT_GE(r.ground_temp_k, s.ground_temp_min_k);
    EXPECT_LE(r.ground_temp_k, s.ground_temp_max_k);
    EXPECT_GE(r.vibration_scale, s.vibration_min);
    EXPECT_LE(r.vibration_scale, s.vibration_max);
    bool found = false;
    for (const PoolSegment& seg : pool) {
      if (seg.segment.name != r.segment) continue;
      found = true;
      EXPECT_DOUBLE_EQ(r.ambient_temp_k, r.ground_temp_k - kIsaLapseK_m * seg.altitude_m);
    }
    EXPECT_TRUE(found) << r.segment;
    EXPECT_LT(std::abs(r.ledger_balance_m3), 1e-13 * r.ledger_produced_m3);
  }
  EXPECT_NEAR(fh, 6.0, 1e-12);
  // The flown hours plus each flight's transition and the first flight's start-up, counted once.
  const double flown_s = 6.0 * 3600.0 + static_cast<double>(a.size()) * s.transition_s + s.startup_s;
  EXPECT_NEAR(a.back().pump_worn_m3 / (pump_rate_m3_s(p) * flown_s), 1.0, 1e-12);
  // Same history: the same bits; another history: other draws.
  const std::vector<FlightRecord> b = run_life(p, s);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t f = 0; f < a.size(); ++f) {
    EXPECT_EQ(a[f].duration_h, b[f].duration_h);
    EXPECT_EQ(a[f].hp_deposit_m3, b[f].hp_deposit_m3);
    EXPECT_EQ(a[f].seal_worn_m3, b[f].seal_worn_m3);
  }
  LifeSettings other = s;
  other.history = 2;
  EXPECT_NE(run_life(p, other).front().duration_h, a.front().duration_h);
  LifeSettings fast = s;
  fast.acceleration = 10.0;
  const std::vector<FlightRecord> c = run_life(p, fast);
  EXPECT_NEAR(c.back().pump_worn_m3 / (10.0 * pump_rate_m3_s(p) * flown_s), 1.0, 1e-12);
  EXPECT_GT(c.back().seal_worn_m3, 5.0 * a.back().seal_worn_m3);  // wear scales, up to the hydraulics' response
}

// Filter replacement (3.7 step 5): an accelerated history (x100: the HP element's ~550 FH life
// in a few flights, at most 0.4 of clogging per flight) replaces the element when it reaches c_EoL = 0.9; the flight after starts
// from a clean element (lower clogging), the pump's worn volume keeps growing across it, and the
// ledger still balances with the removed deposit counted.
TEST(HeliLifeTest, FilterReplacementResetsTheDepositAndKeepsPumpWear) {
  const HeliParams p;
  LifeSettings s;
  s.flight_hours = 12.0;
  s.window_s = 0.05;
  s.acceleration = 100.0;
  const std::vector<FlightRecord> life = run_life(p, s);
  bool replaced = false;
  for (std::size_t f = 0; f + 1 < life.size(); ++f) {
    EXPECT_GT(life[f + 1].pump_worn_m3, life[f].pump_worn_m3);
    if (!life[f].hp_replaced) continue;
    replaced = true;
    EXPECT_GE(life[f].hp_clogging, s.replace_hp_clogging);
    EXPECT_LT(life[f + 1].hp_clogging, life[f].hp_clogging);
  }
  EXPECT_TRUE(replaced);
  for (const FlightRecord& r : life) EXPECT_LT(std::abs(r.ledger_balance_m3), 1e-13 * r.ledger_produced_m3);
}
