#pragma once
// Compile-time capacities of the PHM engine (F Prime style). The reference configuration runs
// 1000 particles with a 512-step prediction horizon.
#include <cstddef>

namespace ehsa::engine {

constexpr std::size_t kMaxParticles = 1000;
constexpr std::size_t kMaxHorizonSteps = 512;

}  // namespace ehsa::engine
