// Runner for tests/support/check.hpp. Usage: <test> [substring-filter]
#include "check.hpp"

#include <cstdio>
#include <cstring>
#include <exception>

namespace runbot::check {

std::vector<TestCase>& registry() {
  static std::vector<TestCase> cases;
  return cases;
}

namespace {
int g_case_failures = 0;
}

void record_failure(const char* file, int line, const std::string& what) {
  ++g_case_failures;
  std::fprintf(stderr, "  %s:%d: check failed: %s\n", file, line, what.c_str());
}

int failures_in_current_case() { return g_case_failures; }

}  // namespace runbot::check

int main(int argc, char** argv) {
  using namespace runbot::check;
  const char* filter = argc > 1 ? argv[1] : nullptr;
  int passed = 0;
  int failed = 0;
  for (const TestCase& tc : registry()) {
    if (filter && std::strstr(tc.name, filter) == nullptr) continue;
    g_case_failures = 0;
    try {
      tc.fn();
    } catch (const RequireFailed&) {
      // already recorded
    } catch (const std::exception& e) {
      record_failure(__FILE__, __LINE__, std::string("unexpected exception: ") + e.what());
    }
    if (g_case_failures == 0) {
      ++passed;
      std::printf("PASS %s\n", tc.name);
    } else {
      ++failed;
      std::printf("FAIL %s (%d failed checks)\n", tc.name, g_case_failures);
    }
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  if (passed + failed == 0) {
    std::fprintf(stderr, "no test case matched\n");
    return 2;
  }
  return failed == 0 ? 0 : 1;
}
