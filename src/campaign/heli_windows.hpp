#pragma once
#include <algorithm>
// Internal to the helicopter campaign and its feature selection: HS01's extractor settings of
// each solution and the plant parameters of the campaign's windows (one definition, so the
// ranking scores the chains' own features).
#include "ehsa/campaign/heli_campaign.hpp"
#include "ehsa/core/heli_channels.hpp"
#include "ehsa/features/filter_resistance.hpp"
#include "ehsa/plant/components/fluid.hpp"
#include "ehsa/plant/heli/life.hpp"
#include "ehsa/plant/heli/mission.hpp"
#include "ehsa/plant/heli/params.hpp"

namespace ehsa::campaign::detail {

namespace hcw = core::heli;

// A window with more than this through HS01's relief valve on average is counted by the plant
// check (its cracking is above the compensator's dead-head: normal operation passes nothing).
inline constexpr double kReliefWindowLimitM3S = 0.5 / 60000.0;  // 0.5 l/min

// HS01's extractor of one solution (the engine's chain uses the same configuration).
inline features::FilterResistanceConfig extractor_config(const HeliCampaignConfig& c, double tare_m3_s, double tare_exponent,
                                                  double turbulent, const plant::HeliParams& p, int solution) {
  features::FilterResistanceConfig f;
  f.tare_viscosity_exponent = solution == 0 ? 0.0 : tare_exponent;
  f.turbulent_coef_pa_s2_m6 = turbulent;
  f.dp_channel = hcw::system_channel(0, hcw::kFilterDp);
  f.temp_channel = hcw::system_channel(0, hcw::kOilTemp);
  f.settle_s = c.settle_s;
  f.min_flow_m3_s = c.min_flow_m3_s;
  if (solution == 0) {
    f.flow_source = features::FlowSource::kFlowChannel;
    f.flow_channel = hcw::system_channel(0, hcw::kFlow);
  } else {
    f.flow_source = features::FlowSource::kRodSpeeds;
    f.rod_count = plant::kHeliActuators;
    for (int j = 0; j < plant::kHeliActuators; ++j) {
      f.rod_channel[j] = hcw::actuator_channel(j, hcw::kRod);
      f.rod_area_m2[j] = j < 3 ? p.mra.area_m2 : p.tra.area_m2;
    }
    f.tare_flow_m3_s = tare_m3_s;
  }
  // The plant's fluid (HELICOPTER.md 7: 83282 by default): its Vogel fit, and with fluid_laws its
  // data sheet's own laws (Walther for 83282; 5606's is the Vogel fit) and thermal expansion.
  const bool mil83282 = p.fluid.type == plant::kFluidMil83282;
  f.viscosity = mil83282 ? features::kVogelMil83282 : features::VogelFit{};
  if (c.fluid_laws) {
    if (mil83282) {
      f.walther_a = plant::kWalther83282A;
      f.walther_b = plant::kWalther83282B;
    }
    f.thermal_expansion_1_k = p.fluid.thermal_expansion_1_k;
  }
  return f;
}

// The plant's parameters for the campaign's windows: the broadband frame motion scaled.
inline plant::HeliParams window_params(const plant::HeliParams& p, const HeliCampaignConfig& c) {
  plant::HeliParams q = p;
  q.rotor.broadband_sd_m *= c.broadband_scale;
  // As the life (plant/heli/life.cpp): the cap bounds a sample's cost, not its result.
  q.integrator.max_steps_per_sample = std::max(q.integrator.max_steps_per_sample, 20000);
  return q;
}

// The reference runs' flight (calibration, feature selection): from the plant's rest state at
// the pool's hover trim into `segment` over a 0.5 s raised cosine, the segment held after (a
// step of the trim at t = 0 once left HS01 at full delivery with its relief valve open for the
// whole run), with kReferenceSettleS of flight before any window (the ramp and the loops'
// start-up).
inline constexpr double kReferenceSettleS = 1.5;
inline plant::HeliMission ramped_into(const plant::MissionSegment& segment) {
  return plant::segment_transition(plant::reference_segment_pool().front().segment, segment, 0.5);
}

}  // namespace ehsa::campaign::detail
