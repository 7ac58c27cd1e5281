#include "ehsa/sim/bit.hpp"

#include "ehsa/core/ehsa_channels.hpp"

#include <cmath>
#include <stdexcept>

#include "ehsa/sim/plant_inputs.hpp"

namespace ehsa::sim {

namespace {
void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("BitConfig.") + field + ": " + rule);
}
void check(const BitConfig& c) {
  require(std::isfinite(c.approach_s) && c.approach_s > 0.0, "approach_s", "must be > 0 s");
  require(std::isfinite(c.hold_position_m), "hold_position_m", "must be finite");
  require(std::isfinite(c.dwell_s) && c.dwell_s >= 0.0, "dwell_s", "must be >= 0 s");
  require(c.dp_levels_pa.size() >= 2, "dp_levels_pa", "needs at least two levels");
  for (double l : c.dp_levels_pa)
    require(std::isfinite(l) && l > 0.0, "dp_levels_pa", "levels must be > 0 Pa");
  require(std::isfinite(c.level_s) && c.level_s > 0.0, "level_s", "must be > 0 s");
  require(c.settle_fraction >= 0.0 && c.settle_fraction < 1.0, "settle_fraction",
          "must be in [0, 1)");
  require(std::isfinite(c.pi_ki_a_per_pa_s) && c.pi_ki_a_per_pa_s > 0.0, "pi_ki_a_per_pa_s",
          "must be > 0");
  require(std::isfinite(c.pi_kp_a_per_pa) && c.pi_kp_a_per_pa >= 0.0, "pi_kp_a_per_pa",
          "must be >= 0");
  require(std::isfinite(c.return_s) && c.return_s > 0.0, "return_s", "must be > 0 s");
  require(std::isfinite(c.min_oil_temp_k) && c.min_oil_temp_k > 0.0, "min_oil_temp_k",
          "must be > 0 K");
}
long samples_for(double seconds, double dt_s) {
  return static_cast<long>(std::llround(seconds / dt_s));
}
}  // namespace

double bit_duration_s(const BitConfig& c) {
  return c.approach_s + c.dwell_s + c.level_s * static_cast<double>(c.dp_levels_pa.size()) +
         c.return_s;
}

BitResult run_bit(plant::EhsaPlant& plant, const sim::Environment& env, const BitConfig& c,
                  std::uint16_t bit_id, double usage_h, const FrameCallback& on_frame) {
  check(c);
  BitResult result;
  result.oil_temp_k = env.oil_temp_k;
  result.supply_pa = env.supply_pa;
  if (env.oil_temp_k < c.min_oil_temp_k) {
    result.skipped = "cold lockout: oil below the BIT minimum temperature";
    return result;
  }
  result.ran = true;
  const double dt = plant.sample_period_s();
  // The BIT runs on the ground whatever the environment says (no aerodynamic load).
  plant::PlantInputs in = plant_inputs(env);
  in.on_ground = true;

  auto emit = [&](core::SensorFrame f) {
    f.phase = core::Phase::kBit;
    f.window_id = bit_id;
    f.usage_h = usage_h;
    if (on_frame) on_frame(f, plant.truth());
    ++result.samples;
    return f;
  };

  // 1. Closed-loop approach to just short of the stop, then dwell.
  const double start_m = plant.truth().pos_rel_m;
  const long n_approach = samples_for(c.approach_s, dt);
  double flow_gain_sum = 0.0;
  long flow_gain_n = 0;
  for (long k = 0; k < n_approach + samples_for(c.dwell_s, dt); ++k) {
    const double s = std::fmin(1.0, static_cast<double>(k + 1) / static_cast<double>(n_approach));
    // Smooth (cosine) approach: no velocity step for the loop to chase.
    in.pos_cmd_m = start_m + (c.hold_position_m - start_m) * 0.5 * (1.0 - std::cos(M_PI * s));
    in.open_loop = false;
    const core::SensorFrame f = emit(plant.step(in));
    const plant::PlantTruth& t = plant.truth();
    if (k < n_approach && std::fabs(f.value[core::kChSpool]) > 2e-5) {  // well open: flow-gain sample
      flow_gain_sum += t.vel_rel_m_s / f.value[core::kChSpool];
      ++flow_gain_n;
    }
  }
  result.approach_flow_gain_m_s_per_m = flow_gain_n > 0 ? flow_gain_sum / static_cast<double>(flow_gain_n) : 0.0;

  // 2. Pressure control against the stop: PI on measured dP, starting from the loop's current.
  double integral_a = plant.truth().current_cmd_a;
  double dp_meas = 0.0;
  const long n_level = samples_for(c.level_s, dt);
  const long n_skip = static_cast<long>(std::floor(c.settle_fraction * static_cast<double>(n_level)));
  in.open_loop = true;
  for (double target : c.dp_levels_pa) {
    BitHold h;
    h.target_dp_pa = target;
    for (long k = 0; k < n_level; ++k) {
      const double err = target - dp_meas;
      integral_a += c.pi_ki_a_per_pa_s * err * dt;
      in.current_cmd_a = integral_a + c.pi_kp_a_per_pa * err;
      const core::SensorFrame f = emit(plant.step(in));
      dp_meas = f.value[core::kChDp];
      if (k >= n_skip) {
        h.dp_pa += f.value[core::kChDp];
        h.spool_m += f.value[core::kChSpool];
        h.current_a += f.value[core::kChCurrent];
        h.pos_m += f.value[core::kChPos];
        ++h.samples;
      }
    }
    const double n = static_cast<double>(h.samples);
    h.dp_pa /= n;
    h.spool_m /= n;
    h.current_a /= n;
    h.pos_m /= n;
    result.holds.push_back(h);
  }

  // 3. Closed-loop return to null.
  in.open_loop = false;
  const long n_return = samples_for(c.return_s, dt);
  for (long k = 0; k < n_return; ++k) {
    const double s = static_cast<double>(k + 1) / static_cast<double>(n_return);
    in.pos_cmd_m = c.hold_position_m * 0.5 * (1.0 + std::cos(M_PI * s));
    (void)emit(plant.step(in));
  }
  return result;
}

}  // namespace ehsa::sim
