#pragma once
// The pre/post-flight built-in test (BIT) stimulus that makes internal leakage observable with
// the legacy sensors only (seed 000 sec. 1 and 2.1; PHM.md "Features"). A run of the plant like
// a scenario, so it lives in ehsa::sim; the campaign and the HIL life both run it.
//
// Why this stimulus. In closed-loop position control the loop hides a leak: it opens the valve
// a little further and the rod still tracks. A leak only shows where the piston carries a
// pressure difference. On the ground there is no aerodynamic load, so the BIT makes one: it
// drives the rod, closed loop, to just short of the extend end stop, then switches the servo
// valve to pressure control (the dP transducer already serves pressure-equalisation logic,
// seed 000 sec. 2.1) and pushes the piston against the stop at a few differential-pressure
// levels, up and down. With the rod blocked the valve flow only feeds the leak paths, so at each
// settled level
//     K_q x_s = (K_c + k_leak) dP      (Merritt's linearised valve at a blocked load)
// and the slope dP / x_s, the blocked-load pressure gain K_p = K_q / (K_c + k_leak), falls as
// the internal leakage k_leak grows. The spool LVDT gives x_s, the dP sensor gives dP. Levels
// are swept up and down so the spool's hysteresis averages out, and the fit has an intercept so
// the valve's null bias and null shift (PHYSICS.md) do not read as leakage.
//
// The pressure controller (PI on the measured dP, output the valve current) keeps the levels
// independent of the valve's null bias, temperature and supply pressure. Below a minimum oil
// temperature the BIT is not run (cold lockout, like the filter dP indicators of seed 001):
// the servo valve and the pressure loop are too slow in thick oil for the holds to settle.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ehsa/core/sensor_frame.hpp"
#include "ehsa/plant/ehsa/ehsa_plant.hpp"
#include "ehsa/sim/scenario.hpp"

namespace ehsa::sim {

// The stimulus's settings. No defaults here: the values are config/bit.yaml's (loaded with
// ehsa/sim/bit_config.hpp; load_builtin_bit_config() gives the embedded copy), so each number
// lives in one place.
struct BitConfig {
  double approach_s = 0.0;             ///< closed-loop move from the current position (s)
  double hold_position_m = 0.0;        ///< command near the extend stop (m)
  double dwell_s = 0.0;                ///< closed-loop dwell before pressure control (s)
  std::vector<double> dp_levels_pa;    ///< pressure levels, in order (Pa)
  double level_s = 0.0;                ///< time per pressure level (s)
  double settle_fraction = 0.0;        ///< share of each level discarded as transient
  double pi_ki_a_per_pa_s = 0.0;       ///< pressure loop integral gain (A/(Pa s))
  double pi_kp_a_per_pa = 0.0;         ///< pressure loop proportional gain (A/Pa)
  double return_s = 0.0;               ///< closed-loop return to null at the end (s)
  double min_oil_temp_k = 0.0;         ///< cold lockout: no BIT below this oil temperature (K)
};

// Mean sensor values over the settled part of one pressure level.
struct BitHold {
  double target_dp_pa = 0.0;
  double dp_pa = 0.0;
  double spool_m = 0.0;
  double current_a = 0.0;
  double pos_m = 0.0;
  long samples = 0;
};

struct BitResult {
  bool ran = false;
  std::string skipped;             ///< why not, when !ran (e.g. cold lockout)
  std::vector<BitHold> holds;
  double oil_temp_k = 0.0;
  double supply_pa = 0.0;
  double approach_flow_gain_m_s_per_m = 0.0;  ///< mean rod speed / spool in free motion (1/s)
  long samples = 0;
};

using FrameCallback =
    std::function<void(const core::SensorFrame& frame, const plant::PlantTruth& truth)>;

// Total BIT length at the plant's sample rate (s).
double bit_duration_s(const BitConfig& config);

// Runs one BIT on `plant` in environment `env` (on ground). Every frame is marked
// phase = kBit, bit_id, usage_h and handed to on_frame (may be empty). Throws
// std::invalid_argument for a bad config (naming the field), plant errors as the plant does.
BitResult run_bit(plant::EhsaPlant& plant, const sim::Environment& env, const BitConfig& config,
                  std::uint16_t bit_id, double usage_h, const FrameCallback& on_frame);

}  // namespace ehsa::sim
