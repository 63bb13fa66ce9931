// CRC checksums shared by the frame codec (firmware/protocol) and the parameter store
// (drivers): one implementation, constexpr tables, no state.
//   crc16_ccitt: CRC-16/CCITT-FALSE  poly 0x1021, init 0xFFFF, no reflection, xorout 0
//                catalogue check value ("123456789") 0x29B1
//   crc32:       CRC-32/ISO-HDLC     poly 0x04C11DB7 reflected (0xEDB88320), init/xorout
//                0xFFFFFFFF, catalogue check value 0xCBF43926
// Both take a running value so a record can be checksummed in pieces, or seeded (the
// parameter store seeds with its format version so an old layout never validates).
#pragma once

#include <cstddef>
#include <cstdint>

namespace runbot::core {

namespace crc_detail {

struct Crc16Table {
  std::uint16_t v[256];
};
struct Crc32Table {
  std::uint32_t v[256];
};

constexpr Crc16Table make_crc16_table() {
  Crc16Table t{};
  for (unsigned i = 0; i < 256; ++i) {
    auto c = static_cast<std::uint16_t>(i << 8);
    for (int b = 0; b < 8; ++b) {
      const unsigned shifted = static_cast<unsigned>(c) << 1;
      c = static_cast<std::uint16_t>((c & 0x8000u) ? (shifted ^ 0x1021u) : shifted);
    }
    t.v[i] = c;
  }
  return t;
}

constexpr Crc32Table make_crc32_table() {
  Crc32Table t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int b = 0; b < 8; ++b) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : (c >> 1);
    t.v[i] = c;
  }
  return t;
}

inline constexpr Crc16Table kCrc16 = make_crc16_table();
inline constexpr Crc32Table kCrc32 = make_crc32_table();

}  // namespace crc_detail

inline constexpr std::uint16_t kCrc16Init = 0xFFFFu;

// Continue a CRC-16/CCITT-FALSE over data (start with kCrc16Init; no final xor).
constexpr std::uint16_t crc16_ccitt_update(std::uint16_t crc, const std::uint8_t* data,
                                           std::size_t len) {
  for (std::size_t i = 0; i < len; ++i) {
    const auto idx = static_cast<std::uint8_t>((crc >> 8) ^ data[i]);
    crc = static_cast<std::uint16_t>((crc << 8) ^ crc_detail::kCrc16.v[idx]);
  }
  return crc;
}

constexpr std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t len) {
  return crc16_ccitt_update(kCrc16Init, data, len);
}

// CRC-32/ISO-HDLC in pieces: state = crc32_begin(); state = crc32_update(state, ...);
// value = crc32_finish(state). crc32_begin(seed) mixes a seed (e.g. a format version) in
// first so records of another version never match.
constexpr std::uint32_t crc32_update(std::uint32_t state, const std::uint8_t* data,
                                     std::size_t len) {
  for (std::size_t i = 0; i < len; ++i) {
    state = (state >> 8) ^ crc_detail::kCrc32.v[(state ^ data[i]) & 0xFFu];
  }
  return state;
}

constexpr std::uint32_t crc32_begin() { return 0xFFFFFFFFu; }

constexpr std::uint32_t crc32_begin(std::uint32_t seed) {
  const std::uint8_t b[4] = {static_cast<std::uint8_t>(seed), static_cast<std::uint8_t>(seed >> 8),
                             static_cast<std::uint8_t>(seed >> 16),
                             static_cast<std::uint8_t>(seed >> 24)};
  return crc32_update(crc32_begin(), b, 4);
}

constexpr std::uint32_t crc32_finish(std::uint32_t state) { return state ^ 0xFFFFFFFFu; }

constexpr std::uint32_t crc32(const std::uint8_t* data, std::size_t len) {
  return crc32_finish(crc32_update(crc32_begin(), data, len));
}

}  // namespace runbot::core
