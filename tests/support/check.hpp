// A deliberately tiny test harness (standard library only): TEST_CASE registers a
// function, CHECK* record failures with file:line and keep going, REQUIRE* stop the case.
// The runner prints one line per case and closes with "N passed, N failed".
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace runbot::check {

struct TestCase {
  const char* name;
  void (*fn)();
};

std::vector<TestCase>& registry();
void record_failure(const char* file, int line, const std::string& what);
int failures_in_current_case();

struct Registrar {
  Registrar(const char* name, void (*fn)()) { registry().push_back({name, fn}); }
};

struct RequireFailed {};  // thrown by REQUIRE to abort one case (tests may use exceptions)

template <typename A, typename B>
std::string describe(const char* op, const A& a, const B& b) {
  std::ostringstream s;
  s.precision(10);
  s << "(" << a << ") " << op << " (" << b << ")";
  return s.str();
}

}  // namespace runbot::check

#define RUNBOT_CAT2(a, b) a##b
#define RUNBOT_CAT(a, b) RUNBOT_CAT2(a, b)

#define TEST_CASE(name)                                                           \
  static void RUNBOT_CAT(test_fn_, __LINE__)();                                   \
  static ::runbot::check::Registrar RUNBOT_CAT(test_reg_, __LINE__)(              \
      name, &RUNBOT_CAT(test_fn_, __LINE__));                                     \
  static void RUNBOT_CAT(test_fn_, __LINE__)()

#define CHECK(cond)                                                               \
  do {                                                                            \
    if (!(cond)) ::runbot::check::record_failure(__FILE__, __LINE__, #cond);      \
  } while (0)

#define RUNBOT_CHECK_OP(a, op, b)                                                 \
  do {                                                                            \
    const auto& runbot_a_ = (a);                                                  \
    const auto& runbot_b_ = (b);                                                  \
    if (!(runbot_a_ op runbot_b_))                                                \
      ::runbot::check::record_failure(                                            \
          __FILE__, __LINE__,                                                     \
          std::string(#a " " #op " " #b ": ") +                                   \
              ::runbot::check::describe(#op, runbot_a_, runbot_b_));              \
  } while (0)

#define CHECK_EQ(a, b) RUNBOT_CHECK_OP(a, ==, b)
#define CHECK_NE(a, b) RUNBOT_CHECK_OP(a, !=, b)
#define CHECK_LT(a, b) RUNBOT_CHECK_OP(a, <, b)
#define CHECK_LE(a, b) RUNBOT_CHECK_OP(a, <=, b)
#define CHECK_GT(a, b) RUNBOT_CHECK_OP(a, >, b)
#define CHECK_GE(a, b) RUNBOT_CHECK_OP(a, >=, b)

#define CHECK_NEAR(a, b, tol)                                                     \
  do {                                                                            \
    const double runbot_a_ = static_cast<double>(a);                              \
    const double runbot_b_ = static_cast<double>(b);                              \
    const double runbot_t_ = static_cast<double>(tol);                            \
    if (!(std::fabs(runbot_a_ - runbot_b_) <= runbot_t_))                         \
      ::runbot::check::record_failure(                                            \
          __FILE__, __LINE__,                                                     \
          std::string(#a " ~ " #b ": ") +                                         \
              ::runbot::check::describe("!~", runbot_a_, runbot_b_) +             \
              " tol " + std::to_string(runbot_t_));                               \
  } while (0)

#define REQUIRE(cond)                                                             \
  do {                                                                            \
    if (!(cond)) {                                                                \
      ::runbot::check::record_failure(__FILE__, __LINE__, "REQUIRE " #cond);      \
      throw ::runbot::check::RequireFailed{};                                     \
    }                                                                             \
  } while (0)
