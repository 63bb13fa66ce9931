// The fixed-point logistic and Q16.16 helpers against double arithmetic.
#include <cmath>
#include <cstdlib>

#include "check.hpp"
#include "core/fixed_point.hpp"
#include "core/logistic.hpp"
#include "test_support_core.hpp"

using namespace runbot::core;

TEST_CASE("logistic_q16 is within 7e-5 of 1/(1+exp(-x)) over -70..70") {
  double worst = 0.0;
  for (std::int32_t x = -70 * 65536; x <= 70 * 65536; x += 97) {
    const double exact = testing::logistic(static_cast<double>(x) / 65536.0);
    const double got = q_to_double(logistic_q16(x));
    worst = std::fmax(worst, std::fabs(got - exact));
  }
  CHECK_LT(worst, 7e-5);  // 4.7e-5 interpolation + node rounding + truncation
}

TEST_CASE("logistic_q16 hand points: 0 -> 0.5, symmetric, saturates") {
  CHECK_EQ(logistic_q16(0), 32768);
  CHECK_NEAR(q_to_double(logistic_q16(to_q16(2.0))), 0.8807970780, 3e-5);
  CHECK_NEAR(q_to_double(logistic_q16(to_q16(-1.0))), 0.2689414214, 3e-5);
  for (std::int32_t x = 1; x < 20 * 65536; x += 4099) {
    CHECK_LE(std::abs(logistic_q16(x) + logistic_q16(-x) - kQ16One), 1);  // rounding of the halves
  }
  CHECK_EQ(logistic_q16(INT32_MAX), kQ16One);
  CHECK_EQ(logistic_q16(INT32_MIN), 0);
  CHECK_LE(logistic_q16(to_q16(-16.0)), 1);
}

TEST_CASE("logistic_q16 is monotonic") {
  q16_t previous = logistic_q16(-20 * 65536);
  for (std::int32_t x = -20 * 65536; x <= 20 * 65536; x += 13) {
    const q16_t v = logistic_q16(x);
    CHECK_GE(v, previous);
    previous = v;
  }
}

TEST_CASE("q16 helpers round and saturate") {
  CHECK_EQ(q16_mul(to_q16(1.5), to_q16(-2.0)), to_q16(-3.0));
  CHECK_EQ(q16_mul(to_q16(30000.0), to_q16(30000.0)), INT32_MAX);
  CHECK_EQ(q16_mul(to_q16(-30000.0), to_q16(30000.0)), INT32_MIN);
  CHECK_EQ(q16_add_sat(INT32_MAX, 5), INT32_MAX);
  CHECK_EQ(q16_sub_sat(INT32_MIN, 5), INT32_MIN);
  CHECK_EQ(to_q16(1e9), INT32_MAX);
  CHECK_EQ(to_q16(-0.5 / 65536.0 - 1e-12), -1);  // rounds half away from zero
  CHECK_NEAR(q_to_double(to_q16(110.25)), 110.25, 1e-12);
  CHECK_NEAR(to_volts(-2500), -2.5, 1e-12);
}
