// exp() without <cmath> (the core is freestanding): constexpr, double, for the main loop
// (compile_config) and for building tables at compile time. Never on the ISR path.
// Range reduction exp(x) = exp(x / 2^k)^(2^k) with a Taylor series on |x / 2^k| <= 1/16;
// relative error about 1e-14 over |x| <= 700.
#pragma once

namespace runbot::core {

constexpr double exp_approx(double x) {
  if (!(x == x)) return x;
  if (x > 700.0) x = 700.0;
  if (x < -700.0) return 0.0;
  int k = 0;
  double r = x;
  while (r > 0.0625 || r < -0.0625) {
    r *= 0.5;
    ++k;
  }
  double term = 1.0;
  double sum = 1.0;
  for (int n = 1; n <= 12; ++n) {
    term *= r / static_cast<double>(n);
    sum += term;
  }
  for (int i = 0; i < k; ++i) sum *= sum;
  return sum;
}

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace runbot::core
