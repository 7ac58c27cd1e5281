#include "ehsa/campaign/engine_setup.hpp"

#include <algorithm>

namespace ehsa::campaign {

engine::EngineConfig bit_engine_config(const BitConfig& bit) {
  engine::EngineConfig c = engine::default_engine_config();
  const auto [lo, hi] = std::minmax_element(bit.dp_levels_pa.begin(), bit.dp_levels_pa.end());
  // Half a level step of margin around the extreme levels: their settled samples are inside,
  // the start-up from 0 Pa and the release at the end are outside.
  const double margin = 0.375 * (*lo);
  c.feature.dp_min_pa = *lo - margin;
  c.feature.dp_max_pa = *hi + margin;
  c.feature.max_dp_rate_pa_s = 1.0e6;
  c.feature.spool_band_m = 1.0e-3;      // the pressure levels set the spool; no window on it
  c.feature.max_rod_speed_m_s = 2.0e-3; // rod on the stop
  c.feature.min_samples = 200;
  c.feature.min_spool_spread_m = 1.0e-7;
  c.bit_settle_s = bit.approach_s + bit.dwell_s;  // nothing before pressure control counts
  c.detector.direction = detect::Direction::kFalling;
  return c;
}

}  // namespace ehsa::campaign
