// Deterministic fuzz driver for compilers without libFuzzer (gcc): fixed-seed random
// inputs under AddressSanitizer + UndefinedBehaviorSanitizer, bounded by a count and a
// time budget. Inputs mix raw noise, valid frames of random type and payload (so the CRC
// passes and the dispatcher is reached), and valid frames with a few bytes mutated.
// Usage: fuzz_protocol_random [iterations] [seconds]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "fuzz_protocol_body.hpp"

int main(int argc, char** argv) {
  const long iterations = argc > 1 ? std::atol(argv[1]) : 200000;
  const double budget_s = argc > 2 ? std::atof(argv[2]) : 5.0;
  std::mt19937 gen(20260613u);
  auto rng = [&gen]() { return static_cast<std::uint32_t>(gen()); };
  std::vector<std::uint8_t> input;
  const auto t0 = std::chrono::steady_clock::now();
  long i = 0;
  for (; i < iterations; ++i) {
    if ((i & 1023) == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > budget_s)
      break;
    input.clear();
    const int frames = static_cast<int>(rng() % 4);
    for (int k = 0; k < frames; ++k) {
      const unsigned kind = rng() % 3;
      if (kind == 0) {  // noise
        const std::size_t n = rng() % 300;
        for (std::size_t j = 0; j < n; ++j) input.push_back(static_cast<std::uint8_t>(rng()));
      } else {          // a valid frame, maybe mutated
        std::uint8_t payload[runbot::protocol::kMaxPayload];
        const std::size_t n = (rng() % 4 == 0) ? rng() % (sizeof payload + 1) : rng() % 12;
        for (std::size_t j = 0; j < n; ++j) payload[j] = static_cast<std::uint8_t>(rng() % 4 == 0 ? 0 : rng());
        // Types near the real ones; names by id to reach the parameter handlers.
        const auto type = static_cast<std::uint8_t>(rng() % 8 == 0 ? rng() : 1 + rng() % 16);
        if (type == 3 || type == 4) {
          if (n >= 3) {
            payload[0] = static_cast<std::uint8_t>(rng() % 5);
            payload[1] = static_cast<std::uint8_t>(rng() % 120);
            payload[2] = 0;
          }
        }
        std::uint8_t wire[runbot::protocol::kMaxEncodedFrame];
        const std::size_t w = runbot::protocol::encode_frame(type, static_cast<std::uint8_t>(rng()), payload, n,
                                                             wire, sizeof wire);
        if (kind == 2 && w > 1) {
          const int flips = 1 + static_cast<int>(rng() % 3);
          for (int f = 0; f < flips; ++f) wire[rng() % (w - 1)] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
        }
        input.insert(input.end(), wire, wire + w);
      }
    }
    runbot::fuzz::fuzz_one(input.data(), input.size());
    // And the raw request path with a fully random payload.
    std::uint8_t raw[64];
    const std::size_t rn = rng() % sizeof raw;
    for (std::size_t j = 0; j < rn; ++j) raw[j] = static_cast<std::uint8_t>(rng());
    if (rn > 0) raw[0] = static_cast<std::uint8_t>(1 + rng() % 16);
    runbot::fuzz::fuzz_one(raw, rn);
    // Console-like lines: words from the command set with random arguments.
    static const char* const words[] = {"get ", "set ", "arm", "disarm", "info", "faults", "save ",
                                        "hip.gain ", "hip.theta_es_deg ", "3.2", "-1e", "..5", "\r", "\n"};
    std::string line;
    for (int k = 0, n = static_cast<int>(rng() % 8); k < n; ++k) line += words[rng() % 14];
    runbot::fuzz::fuzz_one(reinterpret_cast<const std::uint8_t*>(line.data()), line.size());
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("fuzz_protocol_random: %ld inputs in %.2f s, no invariant broken\n", i, s);
  return 0;
}
