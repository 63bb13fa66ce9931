// The checked-in golden vectors (tests/target/core_golden/golden_vectors.hpp) still match
// what the host build of the core computes; the target test then proves the Cortex-M4
// build computes the same. If this fails after a deliberate arithmetic change, regenerate
// (see the header's first lines).
#include <cstdio>

#include "check.hpp"
#include "golden_replay.hpp"

TEST_CASE("golden vectors replay bit for bit on the host") {
  const runbot::golden::ReplayReport r = runbot::golden::replay_all();
  std::printf("  %d scenarios, %d vectors, %d mismatches (first: scenario %d tick %d)\n", r.scenarios, r.vectors,
              r.mismatches, r.first_bad_scenario, r.first_bad_tick);
  CHECK_EQ(r.scenarios, 5);
  CHECK_GT(r.vectors, 1000);
  CHECK_EQ(r.mismatches, 0);
}

TEST_CASE("the digest notices a one-LSB change anywhere in the output") {
  runbot::core::TickOutput o{};
  const std::uint32_t base = runbot::golden::tick_output_digest(o);
  o.membrane[27] = 1;
  CHECK_NE(runbot::golden::tick_output_digest(o), base);
  o = runbot::core::TickOutput{};
  o.armed = true;
  CHECK_NE(runbot::golden::tick_output_digest(o), base);
}
