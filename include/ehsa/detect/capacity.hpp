#pragma once
// Compile-time capacities of ehsa::detect (F Prime style: sizes live in one small header).
// configure() refuses larger run-time values with Status::kCapacityExceeded.
#include <cstddef>

namespace ehsa::detect {

// Baseline feature values kept for the threshold (seed 001 section 6.1 uses 100).
constexpr std::size_t kMaxBaseline = 512;
// Recent values in the exceedance window (default 20).
constexpr std::size_t kMaxWindow = 256;
// n of the k-of-n persistence filter before the alarm latches.
constexpr std::size_t kMaxPersistence = 64;

}  // namespace ehsa::detect
