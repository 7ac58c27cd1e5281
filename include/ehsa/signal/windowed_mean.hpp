#pragma once
// Mean of the last M samples (M <= N chosen at configure time), stored in a fixed-capacity
// ehsa::core::RingBuffer. The running sum adds the new sample and subtracts the leaving one with
// Neumaier's compensated summation, so the rounding error stays at a few ulps of the window's
// magnitude instead of growing with the number of updates.
#include <cmath>
#include <cstddef>

#include "ehsa/core/ring_buffer.hpp"
#include "ehsa/core/status.hpp"

namespace ehsa::signal {

template <std::size_t N>
class WindowedMean {
 public:
  static constexpr std::size_t kCapacity = N;

  // kInvalidArgument for window 0, kCapacityExceeded for window > N (state unchanged).
  // A successful configure clears the window.
  core::Status configure(std::size_t window) noexcept {
    if (window == 0) return core::Status::kInvalidArgument;
    if (window > N) return core::Status::kCapacityExceeded;
    window_ = window;
    reset();
    return core::Status::kOk;
  }

  // kNotInitialized before configure(), kNotFinite for NaN/Inf (refused, state unchanged).
  core::Status update(double x) noexcept {
    if (window_ == 0) return core::Status::kNotInitialized;
    if (!std::isfinite(x)) return core::Status::kNotFinite;
    // The buffer keeps up to N samples; the window is its newest window_ entries, so the sample
    // leaving the window is the one window_ places before the newest, read before the push.
    if (buffer_.size() >= window_) add(-buffer_[buffer_.size() - window_]);
    buffer_.push(x);
    add(x);
    return core::Status::kOk;
  }

  void reset() noexcept {
    buffer_.clear();
    sum_ = 0.0;
    comp_ = 0.0;
  }

  // Number of samples in the window (< window() while filling).
  std::size_t size() const noexcept { return buffer_.size() < window_ ? buffer_.size() : window_; }
  std::size_t window() const noexcept { return window_; }
  bool full() const noexcept { return window_ > 0 && buffer_.size() >= window_; }
  // Mean of the samples in the window; 0 when empty.
  double mean() const noexcept {
    const std::size_t n = size();
    return n == 0 ? 0.0 : (sum_ + comp_) / static_cast<double>(n);
  }

 private:
  void add(double v) noexcept {
    // Neumaier: keep the low-order bits lost by sum_ + v in comp_.
    const double t = sum_ + v;
    if (std::fabs(sum_) >= std::fabs(v)) {
      comp_ += (sum_ - t) + v;
    } else {
      comp_ += (v - t) + sum_;
    }
    sum_ = t;
  }

  core::RingBuffer<double, N> buffer_{};
  std::size_t window_ = 0;
  double sum_ = 0.0;
  double comp_ = 0.0;
};

}  // namespace ehsa::signal
