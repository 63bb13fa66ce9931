// Explicit little-endian field encoding for every message: a bounded writer and reader
// over a byte buffer. No struct punning (layout and padding differ between the M4 and
// the host); a write past the end or a read past the end sets a sticky flag instead.
#pragma once

#include <cstddef>
#include <cstdint>

namespace runbot::protocol {

class WireWriter {
 public:
  WireWriter(std::uint8_t* buf, std::size_t capacity) : buf_(buf), cap_(capacity) {}

  void u8(std::uint8_t v) {
    if (len_ + 1 > cap_) {
      overflow_ = true;
      return;
    }
    buf_[len_++] = v;
  }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    u16(static_cast<std::uint16_t>(v));
    u16(static_cast<std::uint16_t>(v >> 16));
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  // IEEE-754 binary32, as its bit pattern (both ends are IEEE machines).
  void f32(float v) { u32(__builtin_bit_cast(std::uint32_t, v)); }
  // A short string: length byte, then the bytes (no terminator). Truncated to max_len
  // and to what still fits, so a long help text never overflows a reply.
  void str(const char* s, std::size_t max_len = 255) {
    std::size_t n = 0;
    while (s != nullptr && s[n] != '\0' && n < max_len) ++n;
    if (n > 255) n = 255;
    if (len_ + 1 + n > cap_) n = (cap_ > len_ + 1) ? cap_ - len_ - 1 : 0;
    u8(static_cast<std::uint8_t>(n));
    for (std::size_t i = 0; i < n; ++i) u8(static_cast<std::uint8_t>(s[i]));
  }
  void bytes(const std::uint8_t* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) u8(p[i]);
  }

  std::size_t size() const { return len_; }
  std::size_t remaining() const { return cap_ - len_; }
  bool ok() const { return !overflow_; }

 private:
  std::uint8_t* buf_;
  std::size_t cap_;
  std::size_t len_ = 0;
  bool overflow_ = false;
};

class WireReader {
 public:
  WireReader(const std::uint8_t* buf, std::size_t len) : buf_(buf), len_(len) {}

  std::uint8_t u8() {
    if (pos_ + 1 > len_) {
      underflow_ = true;
      return 0;
    }
    return buf_[pos_++];
  }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    const std::uint16_t hi = u8();
    return static_cast<std::uint16_t>(lo | (hi << 8));
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    const std::uint32_t hi = u16();
    return lo | (hi << 16);
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  float f32() { return __builtin_bit_cast(float, u32()); }
  // Reads a length-prefixed string into out (NUL-terminated, truncated to out_cap - 1);
  // returns the length on the wire.
  std::size_t str(char* out, std::size_t out_cap) {
    const std::size_t n = u8();
    if (pos_ + n > len_) {
      underflow_ = true;
      if (out_cap > 0) out[0] = '\0';
      return 0;
    }
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto c = static_cast<char>(buf_[pos_ + i]);
      if (k + 1 < out_cap) out[k++] = c;
    }
    if (out_cap > 0) out[k] = '\0';
    pos_ += n;
    return n;
  }

  std::size_t remaining() const { return len_ - pos_; }
  bool ok() const { return !underflow_; }
  // A request decoded completely: nothing missing and nothing left over.
  bool done() const { return !underflow_ && pos_ == len_; }

 private:
  const std::uint8_t* buf_;
  std::size_t len_;
  std::size_t pos_ = 0;
  bool underflow_ = false;
};

}  // namespace runbot::protocol
