#pragma once
// The prediction budget derived from a cycle budget per engine call (issue: "a worst-case step
// that fits the target"). An engine call does at most: its fixed work (screen, window end,
// detectors, report), one particle-filter update per chain whose window ended, and a slice of
// RUL prediction of at most `prediction_budget` particle-steps. With a cost model of the target
// (processor cycles of each part, measured on the target's image), the largest slice that keeps
// the whole call within `call_cycles` is
//
//   budget = floor((call_cycles - fixed - update_per_particle * sum_chains N) / per_step)
//
// and a full prediction (N particles over the K-step horizon: steps k = 0 .. K, K + 1 per
// particle) then takes at most ceil(N (K + 1) / budget) calls. The cost model's reference values are the Cortex-M7 image's (apps/ehsa-baremetal,
// counted under qemu-system-arm -icount shift=0: 1 instruction = 1 cycle at 1 IPC), each the
// measured maximum rounded up; .ci/embedded re-measures them on every CI run and fails when a
// measured figure exceeds the value here, or when the longest call exceeds its cycle budget.
#include <cstdint>

namespace ehsa::engine {

// Target cycles of the engine's bounded work (at 1 instruction per cycle).
struct CallCostModel {
  std::uint32_t fixed_cycles = 12000;                ///< per call, outside filter updates and prediction
  std::uint32_t update_cycles_per_particle = 400;    ///< one filter update (propagate, weight, resample)
  std::uint32_t prediction_cycles_per_step = 320;    ///< one live particle-step of RUL prediction
};

// Half a 1 kHz frame of a 600 MHz Cortex-M7 at 1 IPC: the reference per-call budget.
inline constexpr std::uint32_t kReferenceCallCycles = 300000;

// The largest prediction slice (particle-steps) that keeps a call within `call_cycles`, for
// chains totalling `particles` particles that may all update in one call; 0 when not even one
// particle-step fits (the configuration is refused).
constexpr std::uint32_t derive_prediction_budget(std::uint32_t call_cycles, const CallCostModel& m,
                                                 std::uint64_t particles) noexcept {
  const std::uint64_t committed =
      static_cast<std::uint64_t>(m.fixed_cycles) +
      static_cast<std::uint64_t>(m.update_cycles_per_particle) * particles;
  if (m.prediction_cycles_per_step == 0 || committed >= call_cycles) return 0;
  const std::uint64_t steps = (call_cycles - committed) / m.prediction_cycles_per_step;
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
