// `runbot replay`: the core controller over a recorded sensor trace (engine in
// host_tools/reference/replay.cpp).
#include <cstdio>
#include <string>

#include "command.hpp"
#include "reference/replay.hpp"

namespace runbot::cli {

namespace {
void replay_usage(std::FILE* out) {
  std::fprintf(out,
               "usage: runbot replay --in sensors.csv --out out.csv [--network runbot|early]\n"
               "                     [--actuation direct|muscle] [--set NAME=VALUE]...\n"
               "\n"
               "Runs the firmware's controller (fixed point, armed) over a sensor trace, one row per\n"
               "control tick, and writes the motor-neuron outputs and joint voltages per tick.\n"
               "\n"
               "input columns (header row, by name; others ignored):\n"
               "  time_s                                   (or time)\n"
               "  hip_left_deg, knee_left_deg, hip_right_deg, knee_right_deg\n"
               "                                           (or <joint>_adc: raw 12-bit counts)\n"
               "  piezo_left_v, piezo_right_v              (or piezo_<foot>_adc)\n"
               "  supply_v | supply_adc, boom_count        optional\n"
               "output columns: time_s, <joint>_deg, <joint>_u_e, <joint>_u_f, <joint>_v,\n"
               "  rho_a_left, rho_a_right, rho_g_left, rho_g_right, fault_bits\n"
               "\n"
               "  --out -      write to stdout\n"
               "  --set N=V    any parameter of 'runbot params' (applied in order, disarmed)\n"
               "exit status: 0 ok, 1 a --set refused (range/type/rule), 2 usage, 3 file problem\n");
}
}  // namespace

int cmd_replay(const GlobalOptions&, const Args& args) {
  reference::ReplayOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "runbot replay: %s needs a value\n", a.c_str());
        return false;
      }
      into = args[++i];
      return true;
    };
    if (a == "-h" || a == "--help") {
      replay_usage(stdout);
      return kExitOk;
    } else if (a == "--in") {
      if (!value(o.in_path)) return kExitUsage;
    } else if (a == "--out") {
      if (!value(o.out_path)) return kExitUsage;
    } else if (a == "--network") {
      if (!value(o.network)) return kExitUsage;
    } else if (a == "--actuation") {
      if (!value(o.actuation)) return kExitUsage;
    } else if (a == "--set") {
      std::string kv;
      if (!value(kv)) return kExitUsage;
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::fprintf(stderr, "runbot replay: --set wants NAME=VALUE, not '%s'\n", kv.c_str());
        return kExitUsage;
      }
      o.sets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else {
      std::fprintf(stderr, "runbot replay: unknown argument '%s' (see runbot replay --help)\n", a.c_str());
      return kExitUsage;
    }
  }
  if (o.in_path.empty() || o.out_path.empty()) {
    std::fprintf(stderr, "runbot replay: --in and --out are required\n");
    replay_usage(stderr);
    return kExitUsage;
  }
  const reference::ReplayResult r = reference::run_replay(o);
  switch (r.status) {
    case reference::ReplayStatus::ok:
      if (!r.message.empty()) std::fprintf(stderr, "runbot replay: %s\n", r.message.c_str());
      std::fprintf(stderr, "runbot replay: %ld ticks\n", r.ticks);
      return kExitOk;
    case reference::ReplayStatus::usage:
      std::fprintf(stderr, "runbot replay: %s\n", r.message.c_str());
      return kExitUsage;
    case reference::ReplayStatus::io:
      std::fprintf(stderr, "runbot replay: %s\n", r.message.c_str());
      return kExitIo;
    case reference::ReplayStatus::refused:
      std::fprintf(stderr, "runbot replay: %s\n", r.message.c_str());
      return kExitFailure;
  }
  return kExitFailure;
}

}  // namespace runbot::cli
