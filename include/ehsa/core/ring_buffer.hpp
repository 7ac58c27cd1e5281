#pragma once
// Fixed-capacity ring buffer: storage inline, never allocates. push() overwrites the oldest
// element when full. Index 0 is the oldest element, size()-1 the newest.
#include <array>
#include <cstddef>

namespace ehsa::core {

template <typename T, std::size_t N>
class RingBuffer {
  static_assert(N > 0, "RingBuffer needs a capacity of at least one");

 public:
  static constexpr std::size_t kCapacity = N;

  constexpr std::size_t size() const noexcept { return size_; }
  static constexpr std::size_t capacity() noexcept { return N; }
  constexpr bool empty() const noexcept { return size_ == 0; }
  constexpr bool full() const noexcept { return size_ == N; }

  void push(const T& v) noexcept {
    data_[head_] = v;
    head_ = (head_ + 1 == N) ? 0 : head_ + 1;
    if (size_ < N) ++size_;
  }
  void clear() noexcept {
    head_ = 0;
    size_ = 0;
  }

  // i = 0 is the oldest element; the caller guarantees i < size().
  const T& operator[](std::size_t i) const noexcept { return data_[physical(i)]; }
  T& operator[](std::size_t i) noexcept { return data_[physical(i)]; }
  const T& newest() const noexcept { return (*this)[size_ - 1]; }
  const T& oldest() const noexcept { return (*this)[0]; }

 private:
  std::size_t physical(std::size_t i) const noexcept {
    // head_ is where the next element goes; the oldest sits size_ places before it.
    std::size_t start = (head_ + N - size_) % N;
    std::size_t p = start + i;
    return p >= N ? p - N : p;
  }

  std::array<T, N> data_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace ehsa::core
