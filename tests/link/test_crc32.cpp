// CRC-32 (IEEE 802.3, reflected 0xEDB88320, init/xorout 0xFFFFFFFF) against the catalogue check
// value and an independent bitwise implementation.
#include "ehsa/link/crc32.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "ehsa/core/rng.hpp"

namespace {

using ehsa::link::crc32;

// Bit-at-a-time definition straight from the polynomial, no table: an independent reference.
std::uint32_t crc32_bitwise(const std::uint8_t* p, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

TEST(Crc32Test, GivesTheCatalogueCheckValueFor123456789) {
  const char* s = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(s), std::strlen(s)), 0xCBF43926u);
}

TEST(Crc32Test, OfNothingIsZero) {
  // init 0xFFFFFFFF xor-out 0xFFFFFFFF with no data: 0 by the definition.
  EXPECT_EQ(crc32(nullptr, 0), 0u);
}

TEST(Crc32Test, IsAvailableAtCompileTime) {
  constexpr std::uint8_t k[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  static_assert(crc32(k, sizeof k) == 0xCBF43926u, "constexpr CRC");
  SUCCEED();
}

TEST(Crc32Test, TableMatchesTheBitwiseDefinitionOnRandomBuffers) {
  ehsa::core::Rng rng(2024);
  std::uint8_t buf[300];
  for (int t = 0; t < 200; ++t) {
    const std::size_t n = rng.below(sizeof buf + 1);
    for (std::size_t i = 0; i < n; ++i) buf[i] = static_cast<std::uint8_t>(rng.next_u64());
    ASSERT_EQ(crc32(buf, n), crc32_bitwise(buf, n)) << "length " << n;
  }
}

TEST(Crc32Test, IncrementalUpdateEqualsOneShot) {
  const char* s = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(s);
  std::uint32_t st = ehsa::link::kCrc32Init;
  st = ehsa::link::crc32_update(st, p, 4);
  st = ehsa::link::crc32_update(st, p + 4, 5);
  EXPECT_EQ(ehsa::link::crc32_final(st), 0xCBF43926u);
}

}  // namespace
