#pragma once
// Compile-time capacities of the PHM engine (F Prime style). The reference configuration runs
// one fault chain of 1000 particles with a 512-step prediction horizon; seed 001's hydraulic
// system needs four chains (two filters, and the actuator halves' pressure gain in pairs).
#include <cstddef>

namespace ehsa::engine {

constexpr std::size_t kMaxParticles = 1000;       ///< particles per fault chain
constexpr std::size_t kMaxHorizonSteps = 512;     ///< prediction steps (shared predictor)
constexpr std::size_t kMaxChains = 4;             ///< fault chains per engine
constexpr std::size_t kMaxScreenedChannels = 16;  ///< channels the frame screen checks

}  // namespace ehsa::engine
