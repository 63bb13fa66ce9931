// No global state: simulations run in parallel threads give exactly the results they give
// one after the other (sweeps run thousands of points this way).
#include <thread>
#include <vector>

#include "check.hpp"
#include "sim/simulation.hpp"

using namespace runbot::sim;

namespace {
SimConfig point(int i) {
  SimConfig c = default_config(Robot::runbot);
  c.duration_s = 4.0;
  c.noise_seed = static_cast<std::uint64_t>(i + 1);
  set_theta_es_hip(c.params, 125.0f + 5.0f * static_cast<float>(i % 3));
  c.controller = i % 2 == 0 ? ControllerKind::fixed_point : ControllerKind::float_reference;
  return c;
}
}  // namespace

TEST_CASE("four threads, four simulations: bit-identical to running them in sequence") {
  constexpr int kRuns = 4;
  std::vector<double> parallel(kRuns), sequential(kRuns);
  std::vector<std::thread> threads;
  for (int i = 0; i < kRuns; ++i)
    threads.emplace_back([i, &parallel]() { parallel[static_cast<std::size_t>(i)] = run_simulation(point(i)).mean_speed_mps; });
  for (std::thread& t : threads) t.join();
  for (int i = 0; i < kRuns; ++i) sequential[static_cast<std::size_t>(i)] = run_simulation(point(i)).mean_speed_mps;
  for (std::size_t i = 0; i < kRuns; ++i) {
    CHECK_EQ(parallel[i], sequential[i]);
    CHECK_GT(sequential[i], 0.3);
  }
}
