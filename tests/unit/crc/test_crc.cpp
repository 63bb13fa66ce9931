// Check values from the standard CRC catalogue, and piecewise == whole.
#include "check.hpp"
#include "core/crc.hpp"

namespace {
constexpr std::uint8_t kCheck[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
}

TEST_CASE("crc16_ccitt_false catalogue check value") {
  CHECK_EQ(runbot::core::crc16_ccitt(kCheck, sizeof kCheck), 0x29B1u);
  static_assert(runbot::core::crc16_ccitt(kCheck, 9) == 0x29B1u, "constexpr CRC-16");
}

TEST_CASE("crc32_iso_hdlc catalogue check value") {
  CHECK_EQ(runbot::core::crc32(kCheck, sizeof kCheck), 0xCBF43926u);
  static_assert(runbot::core::crc32(kCheck, 9) == 0xCBF43926u, "constexpr CRC-32");
}

TEST_CASE("crc piecewise equals whole") {
  using namespace runbot::core;
  auto s = crc32_begin();
  s = crc32_update(s, kCheck, 4);
  s = crc32_update(s, kCheck + 4, 5);
  CHECK_EQ(crc32_finish(s), 0xCBF43926u);
  auto c = crc16_ccitt_update(kCrc16Init, kCheck, 3);
  c = crc16_ccitt_update(c, kCheck + 3, 6);
  CHECK_EQ(c, 0x29B1u);
}

TEST_CASE("crc32 seed changes the value and detects a flipped bit") {
  using namespace runbot::core;
  const auto a = crc32_finish(crc32_update(crc32_begin(1u), kCheck, 9));
  const auto b = crc32_finish(crc32_update(crc32_begin(2u), kCheck, 9));
  CHECK_NE(a, b);
  std::uint8_t copy[9];
  for (int i = 0; i < 9; ++i) copy[i] = kCheck[i];
  for (int bit = 0; bit < 72; ++bit) {
    copy[bit / 8] = static_cast<std::uint8_t>(copy[bit / 8] ^ (1u << (bit % 8)));
    CHECK_NE(crc32(copy, 9), 0xCBF43926u);
    copy[bit / 8] = static_cast<std::uint8_t>(copy[bit / 8] ^ (1u << (bit % 8)));
  }
}
