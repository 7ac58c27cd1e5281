#pragma once
// CRC-32 of IEEE 802.3 (also zlib, PNG, Ethernet): reflected polynomial 0xEDB88320, initial
// value and final xor 0xFFFFFFFF. Check value: crc32("123456789") == 0xCBF43926. Table-driven
// (one 1 KiB table built at compile time), no allocation, usable on target.
#include <array>
#include <cstddef>
#include <cstdint>

namespace ehsa::link {

namespace detail {
constexpr std::array<std::uint32_t, 256> make_crc32_table() noexcept {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    t[i] = c;
  }
  return t;
}
inline constexpr std::array<std::uint32_t, 256> kCrc32Table = make_crc32_table();
}  // namespace detail

constexpr std::uint32_t kCrc32Init = 0xFFFFFFFFu;

// Incremental form: state = crc32_update(state, ...) repeatedly from kCrc32Init, then
// crc32_final(state). crc32() does both for one buffer.
constexpr std::uint32_t crc32_update(std::uint32_t state, const std::uint8_t* data,
                                     std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    state = detail::kCrc32Table[(state ^ data[i]) & 0xFFu] ^ (state >> 8);
  }
  return state;
}
constexpr std::uint32_t crc32_final(std::uint32_t state) noexcept { return state ^ 0xFFFFFFFFu; }
constexpr std::uint32_t crc32(const std::uint8_t* data, std::size_t n) noexcept {
  return crc32_final(crc32_update(kCrc32Init, data, n));
}

}  // namespace ehsa::link
