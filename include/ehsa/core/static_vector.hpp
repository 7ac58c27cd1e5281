#pragma once
// Fixed-capacity vector: storage inline, never allocates. Run-time size <= compile-time N.
#include <array>
#include <cstddef>

#include "ehsa/core/status.hpp"

namespace ehsa::core {

template <typename T, std::size_t N>
class StaticVector {
 public:
  static constexpr std::size_t kCapacity = N;
  using value_type = T;
  using iterator = T*;
  using const_iterator = const T*;

  constexpr std::size_t size() const noexcept { return size_; }
  static constexpr std::size_t capacity() noexcept { return N; }
  constexpr bool empty() const noexcept { return size_ == 0; }
  constexpr bool full() const noexcept { return size_ == N; }

  Status push_back(const T& v) noexcept {
    if (size_ == N) return Status::kCapacityExceeded;
    data_[size_++] = v;
    return Status::kOk;
  }
  void pop_back() noexcept {
    if (size_ > 0) --size_;
  }
  // Grows with value-initialised elements or shrinks; refuses n > N and leaves the size alone.
  Status resize(std::size_t n) noexcept {
    if (n > N) return Status::kCapacityExceeded;
    for (std::size_t i = size_; i < n; ++i) data_[i] = T{};
    size_ = n;
    return Status::kOk;
  }
  void clear() noexcept { size_ = 0; }

  // Unchecked, like std::vector: the caller guarantees i < size().
  T& operator[](std::size_t i) noexcept { return data_[i]; }
  const T& operator[](std::size_t i) const noexcept { return data_[i]; }
  T& back() noexcept { return data_[size_ - 1]; }
  const T& back() const noexcept { return data_[size_ - 1]; }

  T* data() noexcept { return data_.data(); }
  const T* data() const noexcept { return data_.data(); }
  iterator begin() noexcept { return data_.data(); }
  iterator end() noexcept { return data_.data() + size_; }
  const_iterator begin() const noexcept { return data_.data(); }
  const_iterator end() const noexcept { return data_.data() + size_; }

 private:
  std::array<T, N> data_{};
  std::size_t size_ = 0;
};

}  // namespace ehsa::core
