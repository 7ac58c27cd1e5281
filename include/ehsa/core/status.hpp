#pragma once
// Status codes of the onboard core. The core never throws: every fallible call returns one of
// these, and [[nodiscard]] on the enum makes ignoring it a compiler warning (an error in CI).
#include <cstdint>

namespace ehsa::core {

enum class [[nodiscard]] Status : std::uint8_t {
  kOk = 0,
  kInvalidArgument,   // a parameter outside its documented range (configuration error)
  kNotFinite,         // NaN or Inf where a finite value is required (data error)
  kOutOfRange,        // a finite value outside its physical or configured limits
  kCapacityExceeded,  // a run-time size above the compile-time capacity
  kNotInitialized,    // step()/update() before a successful init()
  kNotReady,          // not enough data yet (e.g. baseline still being collected)
  kDegenerate,        // numerically degenerate state (e.g. every particle weight is zero)
  kBudgetExhausted,   // a split computation stopped at its per-call budget; call again
  kEmpty,             // an operation that needs at least one element got none
};

constexpr bool ok(Status s) noexcept { return s == Status::kOk; }

constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kInvalidArgument: return "invalid argument";
    case Status::kNotFinite: return "not finite";
    case Status::kOutOfRange: return "out of range";
    case Status::kCapacityExceeded: return "capacity exceeded";
    case Status::kNotInitialized: return "not initialized";
    case Status::kNotReady: return "not ready";
    case Status::kDegenerate: return "degenerate";
    case Status::kBudgetExhausted: return "budget exhausted";
    case Status::kEmpty: return "empty";
  }
  return "unknown";
}

}  // namespace ehsa::core
