#pragma once
// The prediction budget derived from a cycle budget per engine call (issue: "a worst-case step
// that fits the target"). An engine call does at most its fixed work (screen, window end,
// detectors, report) and either the particle-filter updates of the chains whose window ended or,
// under a cycle budget, a slice of RUL prediction of at most `prediction_budget` live
// particle-steps: a call that updated a filter runs no slice (the prediction starts at the next
// call). With a cost model of the target (processor cycles of each part, measured on the
// target's image), a call stays within `call_cycles` when
//
//   fixed + update_per_particle * sum_chains N <= call_cycles        (the updating call)
//   budget = floor((call_cycles - fixed) / per_step)                 (the predicting calls)
//
// and a full prediction (N particles over the K-step horizon: steps k = 0 .. K, K + 1 per
// particle) then takes at most ceil(N (K + 1) / budget) calls. The cost model's reference values are the Cortex-M7 image's (apps/ehsa-baremetal,
// counted under qemu-system-arm -icount shift=0: 1 instruction = 1 cycle at 1 IPC), each the
// measured maximum rounded up; .ci/embedded re-measures them on every CI run and fails when a
// measured figure exceeds the value here, or when the longest call exceeds its cycle budget.
#include <cstdint>

namespace ehsa::engine {

// Target cycles of the engine's bounded work (at 1 instruction per cycle). The defaults are the
// Cortex-M7 image's (reference configuration, N = 1000), measured 2026-12-18 by .ci/embedded as
// the largest over the vector run and a run resampling at every update, rounded up: fixed 8 000
// -> 9 000; the updating call 560 per particle -> 570 (the longest is the prognosis start, which
// draws the prior with the generator's libm-based normal; a plain update costs about 290);
// prediction 373 per live particle-step -> 390 (the first slice of a prediction carries the
// predictor's start, about 50 per particle).
struct CallCostModel {
  std::uint32_t fixed_cycles = 9000;                 ///< per call, outside filter updates and prediction
  std::uint32_t update_cycles_per_particle = 570;    ///< one filter update or prognosis start, per particle
  std::uint32_t prediction_cycles_per_step = 390;    ///< one live particle-step of RUL prediction
};

// Half a 1 kHz frame of a 600 MHz Cortex-M7 at 1 IPC: the goal per call. Not reached at
// N = 1000: the prognosis start alone is 0.57 M cycles (see CallCostModel).
inline constexpr std::uint32_t kHalfFrameCycles = 300000;
// The reference image's budget per call: a whole 1 kHz frame of a 600 MHz Cortex-M7 at 1 IPC.
inline constexpr std::uint32_t kReferenceCallCycles = 600000;

// The largest prediction slice (particle-steps) that keeps a predicting call within
// `call_cycles`; 0 (the configuration is refused) when the filter updates of chains totalling
// `particles` particles, which may all update in one call, do not fit, or not even one
// particle-step does.
constexpr std::uint32_t derive_prediction_budget(std::uint32_t call_cycles, const CallCostModel& m,
                                                 std::uint64_t particles) noexcept {
  const std::uint64_t updating =
      static_cast<std::uint64_t>(m.fixed_cycles) +
      static_cast<std::uint64_t>(m.update_cycles_per_particle) * particles;
  if (m.prediction_cycles_per_step == 0 || updating > call_cycles || m.fixed_cycles >= call_cycles)
    return 0;
  const std::uint64_t steps = (call_cycles - m.fixed_cycles) / m.prediction_cycles_per_step;
  return steps > 0xFFFFFFFFull ? 0xFFFFFFFFu : static_cast<std::uint32_t>(steps);
}

// The most calls a prediction of `particles` over `horizon_steps` (K + 1 particle-steps each:
// the hazard now and at K steps ahead) takes at `budget` particle-steps per call.
constexpr std::uint64_t prediction_calls(std::uint64_t particles, std::uint64_t horizon_steps,
                                         std::uint32_t budget) noexcept {
  const std::uint64_t steps = particles * (horizon_steps + 1);
  return budget == 0 ? 0 : (steps + budget - 1) / budget;
}

}  // namespace ehsa::engine
