// The logistic function sigma(x) = 1 / (1 + exp(-x)) in Q16.16, for every sensor neuron
// (eqs.2.3-2.8, 3.1-3.2) and every leaky neuron's output (eqs.2.2, 3.4).
// Table of sigma on [-16, 16] in steps of 1/16 (512 packed entries, 2 KB), linear
// interpolation; |x| >= 16 gives 0 or 1 (sigma(16) = 1 - 1.1e-7). The full range (rather
// than [0, 16] and symmetry) and the packed node+step entries keep the ISR cost at ~10
// instructions a call (~20 calls a tick).
// Error: interpolation <= h^2/8 * max|sigma''| = 4.7e-5, plus node rounding and the
// truncating interpolation: measured max 6.5e-5 (4.3 LSB); with M*G <= 10.35 V that is
// < 0.7 mV at a motor neuron.
// Inputs that occur: slopes 2-4 per degree over 0-200 deg (clamped by the |x| >= 16 branch),
// membrane potentials -60..+60.
#pragma once

#include <cstdint>

#include "core/exp_approx.hpp"
#include "core/fixed_point.hpp"

namespace runbot::core {

namespace logistic_detail {
inline constexpr int kStepShift = 12;  // Q16 step of 1/16 = 4096
inline constexpr int kNodes = 513;     // x = -16 .. +16
inline constexpr std::int32_t kHalfRange = 1 << 20;  // 16 in Q16.16
// Entry i packs the node value sigma(x_i) (low 16 bits) with the step to the next node
// (high 16 bits, >= 0: sigma is increasing), so one load serves the interpolation.
struct Table {
  std::uint32_t v[kNodes - 1];
};
constexpr Table make_table() {
  // node values built from the upper half so that T(-x) = 1 - T(x) node by node
  std::uint32_t node[kNodes] = {};
  for (int i = 0; i <= 256; ++i) {
    const double x = static_cast<double>(i) / 16.0;
    const double r = 65536.0 / (1.0 + exp_approx(-x)) + 0.5;
    const auto v = static_cast<std::uint32_t>(r >= 65535.0 ? 65535.0 : r);
    node[256 + i] = v;
    node[256 - i] = 65536u - v;
  }
  Table t{};
  for (int i = 0; i < kNodes - 1; ++i) t.v[i] = node[i] | ((node[i + 1] - node[i]) << 16);
  return t;
}
inline constexpr Table kTable = make_table();
}  // namespace logistic_detail

constexpr q16_t logistic_q16(q16_t x) {
  using namespace logistic_detail;
  const std::uint32_t shifted = static_cast<std::uint32_t>(x) + static_cast<std::uint32_t>(kHalfRange);
  // |x| >= 16: most sensor neurons most of the time, so this early exit pays for itself
  if (shifted >= 2u * static_cast<std::uint32_t>(kHalfRange)) return x < 0 ? 0 : kQ16One;
  const std::uint32_t e = kTable.v[shifted >> kStepShift];
  const std::uint32_t frac = shifted & ((1u << kStepShift) - 1u);
  // truncating interpolation: < 1 LSB, saves an add per call
  return static_cast<q16_t>((e & 0xFFFFu) + (((e >> 16) * frac) >> kStepShift));
}

}  // namespace runbot::core
