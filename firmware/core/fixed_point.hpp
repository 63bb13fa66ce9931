// Integer fixed point for the ISR path: one format for almost everything, Q16.16 in an
// int32 (1.0 = 65536), saturating where a product or sum can leave the int32 range.
// Why Q16.16: the values that really occur are joint angles 0..270 deg, piezo/supply volts
// 0..40 V, membrane potentials about -60..+60, neuron outputs 0..1; all fit with 16 integer
// bits, and 16 fraction bits (1.5e-5) keep the motor voltage within a few mV of a float model.
// Products go through int64 (one SMULL on Cortex-M4, a libgcc call on M0+).
#pragma once

#include <cstdint>

namespace runbot::core {

using q16_t = std::int32_t;  // Q16.16
inline constexpr int kQ16FracBits = 16;
inline constexpr q16_t kQ16One = 1 << kQ16FracBits;

constexpr std::int32_t saturate_i32(std::int64_t v) {
  // "fits" tested as: the low word, sign-extended, gives v back. On Cortex-M4 that is one
  // compare of the high word with (low >> 31) instead of two 64-bit compares.
  const auto low = static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(v)));
  if (low == v) return low;
  return v < 0 ? INT32_MIN : INT32_MAX;
}

// Round-to-nearest arithmetic shift right of an int64 (shift >= 1), saturated to int32.
constexpr std::int32_t shift_round_sat(std::int64_t v, int shift) {
  return saturate_i32((v + (std::int64_t{1} << (shift - 1))) >> shift);
}

// a * b for two Q16.16 values, rounded and saturated.
constexpr q16_t q16_mul(q16_t a, q16_t b) {
  return shift_round_sat(static_cast<std::int64_t>(a) * b, kQ16FracBits);
}

constexpr q16_t q16_add_sat(q16_t a, q16_t b) {
  return saturate_i32(static_cast<std::int64_t>(a) + b);
}

constexpr q16_t q16_sub_sat(q16_t a, q16_t b) {
  return saturate_i32(static_cast<std::int64_t>(a) - b);
}

// Conversions used in the main loop (compile_config) and on the host: float -> fixed with
// rounding and saturation. Never called on the ISR path.
// double, not float: a float's 24-bit mantissa would round Q24 constants visibly.
constexpr std::int32_t double_to_fixed(double v, int frac_bits) {
  const double scaled = v * static_cast<double>(std::int64_t{1} << frac_bits);
  if (!(scaled == scaled)) return 0;  // NaN: the parameter layer already refuses it
  if (scaled >= 2147483647.0) return INT32_MAX;
  if (scaled <= -2147483648.0) return INT32_MIN;
  return static_cast<std::int32_t>(scaled >= 0.0 ? scaled + 0.5 : scaled - 0.5);
}
constexpr q16_t to_q16(double v) { return double_to_fixed(v, kQ16FracBits); }

// ---- host-side readers (telemetry, simulator, tests): fixed point -> double ----
// Not used on the ISR path; inline so the firmware never instantiates them.
constexpr double q_to_double(std::int32_t q, int frac_bits = kQ16FracBits) {
  return static_cast<double>(q) / static_cast<double>(std::int64_t{1} << frac_bits);
}
constexpr double to_volts(std::int32_t millivolts) { return static_cast<double>(millivolts) / 1000.0; }

}  // namespace runbot::core
